#pragma once
// The C++ side of the Minmax uniform block: its fields are defined once, for GLSL and C++, in
// shaders/minmax/minmax_uniforms.glsl.h; below, every field's offset is checked against
// std140 (a vec3 on 16 bytes, a vec2 on 8), so the struct is the block byte for byte.

#include <cstddef>

#include <glm/glm.hpp>

#include "../../../shaders/minmax/minmax_uniforms.glsl.h"

namespace vs::passes {

struct MinmaxUniforms {
#define VS_FLOAT(name) float name = 0.0f;
#define VS_VEC2(name) glm::vec2 name{0.0f};
#define VS_VEC3(name) glm::vec3 name{0.0f};
    VS_MINMAX_UNIFORMS
#undef VS_FLOAT
#undef VS_VEC2
#undef VS_VEC3
};

// std140 places each field at the next multiple of its alignment; C++ packs these types
// at 4 bytes, so the two agree exactly when every field already sits on its alignment.
#define VS_FLOAT(name) \
    static_assert(offsetof(MinmaxUniforms, name) % 4 == 0, #name ": std140 float alignment");
#define VS_VEC2(name)                                      \
    static_assert(offsetof(MinmaxUniforms, name) % 8 == 0, \
                  #name ": a vec2 must start on 8 bytes (std140); reorder or pad the block");
#define VS_VEC3(name)                                       \
    static_assert(offsetof(MinmaxUniforms, name) % 16 == 0, \
                  #name ": a vec3 must start on 16 bytes (std140); reorder or pad the block");
VS_MINMAX_UNIFORMS
#undef VS_FLOAT
#undef VS_VEC2
#undef VS_VEC3
static_assert(sizeof(MinmaxUniforms) % 16 == 0, "the block's rows are 16 bytes");

}  // namespace vs::passes
