// vk/shader_reflection: the descriptor bindings and workgroup sizes pipelines take from the
// SPIR-V instead of C++ tables. Every engine shader reflects; the two forms of each min-max
// pass and of the ray march declare the same resources under the same names and numbers (the
// compute form adds its storage image), which is what lets a pass write either form's
// descriptors by name; compute shaders have a workgroup size; a malformed module is refused.

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "core/shader_library.hpp"
#include "vk/shader_reflection.hpp"

namespace vs::test {
namespace {

const vk::ReflectedBinding* named(const vk::ShaderReflection& r, std::string_view name) {
    for (const vk::ReflectedBinding& b : r.bindings) {
        if (b.name == name) {
            return &b;
        }
    }
    return nullptr;
}

TEST(ShaderReflection, EveryEngineShaderReflectsNamedSetZeroBindings) {
    size_t compute = 0;
    for (const ShaderBinary& shader : engineShaders()) {
        SCOPED_TRACE(std::string(shader.name));
        const vk::ShaderReflection& r = vk::reflectEngineShader(shader.name);
        std::set<uint32_t> numbers;
        for (const vk::ReflectedBinding& b : r.bindings) {
            EXPECT_EQ(b.set, 0u) << b.name;
            // An anonymous block (`uniform HostShadow { ... };`) is named by its type.
            EXPECT_FALSE(b.name.empty() && b.typeName.empty())
                << "binding " << b.binding << " has no name";
            EXPECT_TRUE(numbers.insert(b.binding).second) << "binding " << b.binding << " twice";
        }
        if (shader.stage == ShaderStage::Compute) {
            ++compute;
            EXPECT_GT(r.localSize[0] * r.localSize[1] * r.localSize[2], 0u);
        } else {
            EXPECT_EQ(r.localSize[0], 0u);
        }
    }
    EXPECT_GT(compute, 20u) << "the compute forms of the min-max passes";
}

TEST(ShaderReflection, BothFormsOfAPassDeclareTheSameResources) {
    size_t pairs = 0;
    for (const ShaderBinary& shader : engineShaders()) {
        const std::string name(shader.name);
        if (shader.stage != ShaderStage::Compute ||
            !(name.starts_with("minmax/") || name.starts_with("raymarch/"))) {
            continue;
        }
        const std::string fragmentName = name.substr(0, name.size() - 4) + "frag";
        const auto has = [&](const std::string& n) {
            for (const ShaderBinary& s : engineShaders()) {
                if (s.name == n) {
                    return true;
                }
            }
            return false;
        };
        if (!has(fragmentName)) {
            continue;  // minmax_tree.comp, prefix_sums.comp: several fragment passes each
        }
        SCOPED_TRACE(name);
        ++pairs;
        const vk::ShaderReflection& comp = vk::reflectEngineShader(name);
        const vk::ShaderReflection& frag = vk::reflectEngineShader(fragmentName);
        for (const vk::ReflectedBinding& f : frag.bindings) {
            const vk::ReflectedBinding* c = named(comp, f.name);
            ASSERT_NE(c, nullptr) << f.name << " is only in the fragment form";
            EXPECT_EQ(c->binding, f.binding) << f.name;
            EXPECT_EQ(c->type, f.type) << f.name;
        }
        for (const vk::ReflectedBinding& c : comp.bindings) {
            if (named(frag, c.name) == nullptr) {
                EXPECT_EQ(c.type, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE)
                    << c.name << ": the compute form adds only its storage images";
            }
        }
        EXPECT_NE(named(frag, "frame"), nullptr);
        const vk::ReflectedBinding* frame = named(comp, "frame");
        ASSERT_NE(frame, nullptr);
        EXPECT_EQ(frame->type, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
        EXPECT_EQ(frame->typeName, "Frame");
    }
    EXPECT_GE(pairs, 17u) << "rectify (5), scatter (6), epipole (4) and the ray march (4)";
}

TEST(ShaderReflection, AMalformedModuleIsRefusedByName) {
    const std::vector<uint32_t> words{0x07230203u, 0x00010600u, 0u};
    try {
        (void)vk::reflectShader("broken/test.comp", words);
        FAIL() << "a truncated module reflected";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("broken/test.comp"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace vs::test
