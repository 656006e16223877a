#pragma once
// Helpers shared by the frame graph tests: a backend that records every call, fake Vulkan
// handles, compact barrier strings and comparison against stored expectations.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "fg/detail/names.hpp"
#include "fg/frame_graph.hpp"

namespace vs::fg::test {

/// A non-null Vulkan handle that is only ever compared and printed.
template <typename Handle>
Handle fakeHandle(uintptr_t value) {
    return reinterpret_cast<Handle>(value);
}

template <typename Handle>
std::string handleText(Handle handle) {
    return fmt::format("{:#x}", reinterpret_cast<uintptr_t>(handle));
}

/// An imported image with fake handles 0x1000+n (image) and 0x2000+n (view).
inline PhysicalImage fakeImage(uint32_t n, const ImageDesc& desc) {
    return {fakeHandle<VkImage>(0x1000 + n), fakeHandle<VkImageView>(0x2000 + n), desc};
}

inline constexpr uintptr_t kFakeCommandBuffer = 0xc0ffee;

/// `"name" OLD -> NEW  stages:access -> stages:access`, as the text dump prints a barrier.
inline std::string barrierString(const FrameGraph& graph, const ImageBarrier& b) {
    using namespace detail;
    return fmt::format("\"{}\" {} -> {}  {}:{} -> {}:{}", graph.imageName(b.resource),
                       layoutName(b.src.layout), layoutName(b.dst.layout), stageNames(b.src.stage),
                       accessNames(b.src.access), stageNames(b.dst.stage),
                       accessNames(b.dst.access));
}

inline std::vector<std::string> barrierStrings(const FrameGraph& graph,
                                               const std::vector<ImageBarrier>& barriers) {
    std::vector<std::string> out;
    for (const ImageBarrier& b : barriers) {
        out.push_back(barrierString(graph, b));
    }
    return out;
}

/// Records every call as one string; transient slot s gets image 0x100+s, view 0x200+s.
class RecordingBackend final : public Backend {
public:
    explicit RecordingBackend(const FrameGraph& graph) : graph_(graph) {}

    std::vector<std::string> calls;

    PhysicalImage transient(uint32_t slot, const ImageDesc& desc,
                            VkImageUsageFlags usage) override {
        calls.push_back(fmt::format("transient slot {}: {} usage {}", slot, detail::descText(desc),
                                    detail::usageNames(usage)));
        return {fakeHandle<VkImage>(0x100 + slot), fakeHandle<VkImageView>(0x200 + slot), desc};
    }
    VkCommandBuffer commandBuffer() override {
        return fakeHandle<VkCommandBuffer>(kFakeCommandBuffer);
    }
    void barriers(std::span<const ImageBarrier> barriers,
                  std::span<const PhysicalImage* const> images) override {
        std::string call = "barriers";
        for (size_t i = 0; i < barriers.size(); ++i) {
            call += fmt::format(" [{} on {}]", barrierString(graph_, barriers[i]),
                                i < images.size() ? handleText(images[i]->image) : "missing");
        }
        calls.push_back(call);
    }
    void beginPass(const std::string& name, PassForm form) override {
        calls.push_back(fmt::format("begin {} \"{}\"", toString(form), name));
    }
    void beginRendering(std::span<const Attachment> attachments,
                        std::span<const PhysicalImage* const> images) override {
        std::string call = "begin rendering";
        for (size_t i = 0; i < attachments.size(); ++i) {
            const Attachment& a = attachments[i];
            call += a.depth ? " depth=" : fmt::format(" color{}=", a.slot);
            call += i < images.size() ? handleText(images[i]->view) : "missing";
            call += fmt::format("({})", detail::loadOpName(a.load));
            if (a.level != 0 || a.layer != 0) {
                call += fmt::format("@level{}/layer{}", a.level, a.layer);
            }
        }
        calls.push_back(call);
    }
    void endRendering() override { calls.push_back("end rendering"); }
    void endPass(const std::string& name) override {
        calls.push_back(fmt::format("end \"{}\"", name));
    }

private:
    const FrameGraph& graph_;
};

/// `text` contains `part`; the failure shows both.
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "expected to find\n  " << part << "\nin\n  " << text;
}

/// The message compile() throws, or "compiled" when it does not throw.
inline std::string compileError(FrameGraph& graph) {
    try {
        graph.compile();
    } catch (const Error& error) {
        return error.what();
    }
    return "compiled";
}

/// A line diff (longest common subsequence), `-` expected, `+` actual.
inline std::string lineDiff(const std::string& expected, const std::string& actual) {
    auto split = [](const std::string& text) {
        std::vector<std::string> lines;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            lines.push_back(line);
        }
        return lines;
    };
    const std::vector<std::string> a = split(expected);
    const std::vector<std::string> b = split(actual);
    std::vector<std::vector<size_t>> lcs(a.size() + 1, std::vector<size_t>(b.size() + 1, 0));
    for (size_t i = a.size(); i-- > 0;) {
        for (size_t j = b.size(); j-- > 0;) {
            lcs[i][j] =
                a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
        }
    }
    std::string out;
    size_t i = 0;
    size_t j = 0;
    while (i < a.size() || j < b.size()) {
        if (i < a.size() && j < b.size() && a[i] == b[j]) {
            out += "  " + a[i++] + "\n";
            ++j;
        } else if (i < a.size() && (j == b.size() || lcs[i + 1][j] >= lcs[i][j + 1])) {
            out += "- " + a[i++] + "\n";
        } else {
            out += "+ " + b[j++] + "\n";
        }
    }
    return out;
}

/// Compares `actual` with tests/unit/expected/<name>; with VOLSHADOW_BLESS=1 rewrites the
/// file instead.
inline void expectMatchesFile(const std::string& actual, const std::string& name) {
    const std::string path = std::string(VOLSHADOW_TEST_DIR) + "/unit/expected/" + name;
    const char* bless = std::getenv("VOLSHADOW_BLESS");
    if (bless != nullptr && std::string(bless) == "1") {
        std::ofstream(path, std::ios::binary) << actual;
        return;
    }
    std::ifstream in(path, std::ios::binary);
    ASSERT_TRUE(in.good()) << "missing expectation " << path
                           << " (run with VOLSHADOW_BLESS=1 to write it)";
    const std::string expected((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
    EXPECT_TRUE(expected == actual)
        << name << " differs from " << path << " (- expected, + actual; if the change is "
        << "intended, rerun with VOLSHADOW_BLESS=1 and review the file):\n"
        << lineDiff(expected, actual);
}

}  // namespace vs::fg::test
