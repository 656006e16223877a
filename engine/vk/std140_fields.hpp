#pragma once
// The C++ side of a block's field list (shaders/common/fields.glsl). A uniform or
// push-constant block that C++ fills is defined once, in a *.glsl.h header that the GLSL and
// the C++ include, as a list macro of its fields:
//
//     #define VS_TONE_PARAMS(FIELD, ARRAY) FIELD(vec2, size) FIELD(float, exposure)
//
// GLSL expands it with VS_FIELD and VS_FIELD_ARRAY into the block's members; C++ with
// VS_STD140_FIELDS into the struct's members and a static_assert per field:
//
//     struct ToneParams {
//         VS_STD140_FIELDS(VS_TONE_PARAMS)
//     };
//
// The C++ types pack on 4 bytes, and std140 (and std430, the same for the types below: no
// arrays of scalars or vec2) places each field at the next multiple of its alignment, so the
// struct is the block byte for byte exactly when every field already sits on its alignment;
// the checks fail, naming the field, for one std140 would move. An array's elements must be
// a multiple of 16 bytes (std140's array stride).

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <glm/glm.hpp>

// The GLSL types a field list may use, as C++ types, and their std140 base alignment.
#define VS_STD140_TYPE_float float
#define VS_STD140_TYPE_int int32_t
#define VS_STD140_TYPE_uint uint32_t
#define VS_STD140_TYPE_vec2 glm::vec2
#define VS_STD140_TYPE_vec3 glm::vec3
#define VS_STD140_TYPE_vec4 glm::vec4
#define VS_STD140_TYPE_ivec4 glm::ivec4
#define VS_STD140_TYPE_uvec4 glm::uvec4
#define VS_STD140_TYPE_mat4 glm::mat4
#define VS_STD140_ALIGN_float 4
#define VS_STD140_ALIGN_int 4
#define VS_STD140_ALIGN_uint 4
#define VS_STD140_ALIGN_vec2 8
#define VS_STD140_ALIGN_vec3 16
#define VS_STD140_ALIGN_vec4 16
#define VS_STD140_ALIGN_ivec4 16
#define VS_STD140_ALIGN_uvec4 16
#define VS_STD140_ALIGN_mat4 16

#define VS_STD140_MEMBER(type, name) VS_STD140_TYPE_##type name{};
#define VS_STD140_MEMBER_ARRAY(type, name, count) VS_STD140_TYPE_##type name[count]{};

// Inside a member function the class is complete, so offsetof can name it by decltype.
#define VS_STD140_SELF std::remove_cvref_t<decltype(*this)>
#define VS_STD140_CHECK(type, name)                                             \
    static_assert(offsetof(VS_STD140_SELF, name) % VS_STD140_ALIGN_##type == 0, \
                  #name ": std140 would move this " #type                       \
                        " to the next multiple of its alignment; reorder or pad the fields");
#define VS_STD140_CHECK_ARRAY(type, name, count)                                                   \
    static_assert(                                                                                 \
        offsetof(VS_STD140_SELF, name) % 16 == 0 && sizeof(VS_STD140_TYPE_##type) % 16 == 0, #name \
        ": a std140 array starts on 16 bytes and its stride is a multiple "                        \
        "of 16; use vec4 or mat4 elements");

/// The members of the block `LIST` (a field list), and the check of each one's offset.
#define VS_STD140_FIELDS(LIST)                                                          \
    LIST(VS_STD140_MEMBER, VS_STD140_MEMBER_ARRAY)                                      \
    /** Never called: holds the checks (the class is complete in a member function). */ \
    void std140LayoutChecks() const {                                                   \
        LIST(VS_STD140_CHECK, VS_STD140_CHECK_ARRAY)                                    \
    }
