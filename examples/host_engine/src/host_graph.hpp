#pragma once
// Way (a): the engine's own frame graph in a few lines. It takes volshadow's passes as plain
// descriptions (volshadow::FramePlan), allocates the intermediates they declare, places a
// barrier before each use from the state the resource was last left in, and records the
// passes in the plan's order.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "gpu_memory.hpp"
#include "volshadow/frame_plan.hpp"

namespace host {

class HostGraph {
public:
    HostGraph(VkDevice device, VkPhysicalDevice physical) : device_(device), physical_(physical) {}

    /// Records `plan` into `cmd`. `hostImages` binds the plan's inputs and outputs by their
    /// resource names ("host-depth", "host-shadow-map", "host-scatter", ...). Intermediates
    /// are kept from one call to the next while the plan declares the same ones; the GPU
    /// must be done with the previous frame recorded through this graph.
    void record(VkCommandBuffer cmd, const volshadow::FramePlan& plan,
                const std::map<std::string, volshadow::ImageBinding>& hostImages);

private:
    const Image& intermediate(size_t index, const volshadow::ResourceDescription& r);

    VkDevice device_;
    VkPhysicalDevice physical_;
    std::vector<std::unique_ptr<Image>> intermediates_;  ///< by resource index
};

}  // namespace host
