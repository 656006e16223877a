#pragma once
// The public API's float arrays as GLM types, and the checks every host matrix passes.

#include <string>

#include <glm/glm.hpp>

#include "volshadow/types.hpp"

namespace vs::api {

glm::dmat4 toGlm(const volshadow::Mat4& m);
glm::dvec3 toGlm(const volshadow::Vec3& v);

/// Throws vs::Error "<field> = ...: must be finite" when an element is not finite.
void requireFinite(const volshadow::Mat4& m, const std::string& field);

/// Row `r` of the upper 3x3 of `m` (the rows of a rotation are the frame's axes).
glm::dvec3 row3(const glm::dmat4& m, int r);

}  // namespace vs::api
