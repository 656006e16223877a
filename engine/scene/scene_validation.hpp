#pragma once
// The rules a scene must satisfy, in one place for the glTF loader, the command-line overrides
// and validateScene, so that one rule is worded the same wherever it fires. Each rule returns
// the problem in words (without the field name, which the caller knows), or nothing.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace vs::scene {

using Problem = std::optional<std::string>;

Problem finiteProblem(double value);             ///< "must be finite"
Problem positionProblem(const glm::dvec3& p);    ///< every component finite
Problem directionProblem(const glm::dvec3& d);   ///< finite and non-zero
Problem yfovProblem(double yfov);                ///< 0 < yfov < pi
Problem znearProblem(double znear);              ///< 0 < znear, finite
Problem zfarProblem(double znear, double zfar);  ///< znear < zfar, finite
Problem phaseGProblem(double g);                 ///< |g| < 1
/// Every channel finite and >= 0; `what` names the quantity in the message ("sigmaS").
Problem nonNegativeProblem(const glm::dvec3& v, std::string_view what);
Problem spotConeProblem(double inner, double outer);  ///< 0 <= inner < outer <= pi/2

/// Formats a vector the way messages and command-line flags write it: "x,y,z".
std::string formatVec3(const glm::dvec3& v);

/// Throws vs::Error "<source>: <field> = <value>: <problem>" for the first broken rule.
void validateCamera(const Camera& camera, std::string_view source);
void validateLight(const Light& light, std::size_t textureCount, std::string_view source);
void validateMedium(const Medium& medium, std::string_view source);

/// Checks the whole scene: camera, light, medium, textures, materials, vertices, indices and
/// draws (indices in range, material indices valid, every number finite).
void validateScene(const Scene& scene);

}  // namespace vs::scene
