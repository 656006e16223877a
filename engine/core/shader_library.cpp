#include "core/shader_library.hpp"

#include "core/error.hpp"

namespace vs {

const ShaderBinary& engineShader(std::string_view name) {
    for (const ShaderBinary& binary : engineShaders()) {
        if (binary.name == name) {
            return binary;
        }
    }
    fail("no shader '{}' was built into this binary (looked under shaders/ at build time)", name);
}

}  // namespace vs
