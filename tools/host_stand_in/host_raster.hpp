#pragma once
// A stand-in for a host engine's own raster passes, for the host-API tests and the orbit
// benchmark (tools/bench/host_orbit):
// depth-only rendering of a scene's triangles through any view-projection, into any depth
// format, in standard or reversed depth.

#include <memory>
#include <span>

#include <glm/glm.hpp>

#include "passes/gpu_scene.hpp"
#include "vk/context.hpp"
#include "vk/image.hpp"

namespace vs::host_stand_in {

/// Rasterises `scene`'s triangles into a new depth image of `format`, one layer per matrix
/// (world -> Vulkan clip), cleared to the far end (1, or 0 when `reversed`), and leaves it in
/// SHADER_READ_ONLY_OPTIMAL, visible to fragment and compute shader reads.
std::unique_ptr<vk::Image> rasterDepth(vk::Context& context, const passes::GpuScene& scene,
                                       std::span<const glm::mat4> viewProjections, uint32_t width,
                                       uint32_t height, VkFormat format, bool reversed);

/// The access the images above are left in.
vk::Access hostDepthReadable();

}  // namespace vs::host_stand_in
