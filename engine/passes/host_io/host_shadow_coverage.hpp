#pragma once
// Which layers of a host's six-layer (point light) shadow map can supply texels of each of
// volshadow's cube faces. The resample (shaders/host/host_shadow.frag.glsl) draws a face once
// per host layer and keeps, per texel, the first layer whose frustum holds the texel's ray;
// a layer whose frustum misses every texel ray of the face need not be drawn. For a host
// whose layers are volshadow's faces, each face needs its own layer alone: 6 draws, not 36.

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "passes/host_io/host_params.hpp"
#include "scene/light_projection.hpp"

namespace vs::passes {

/// Bit k set: host layer k may hold the first covering frustum of some texel centre of
/// `face` (a map of `size` texels a side, rays from `origin`). Conservative: a layer that
/// covers a texel is never left out; one that only grazes the face may be kept.
uint32_t hostLayersMeetingFace(const HostShadowParams& host, uint32_t layers,
                               const scene::CubeFaceAxes& face, const glm::dvec3& origin,
                               uint32_t size);

/// hostLayersMeetingFace for each of the six faces.
std::array<uint32_t, 6> hostLayersOfEachFace(const HostShadowParams& host, uint32_t layers,
                                             const glm::dvec3& origin, uint32_t size);

}  // namespace vs::passes
