#pragma once
// Runs a compiled frame graph on a Vulkan device: transient images come from a pool that
// survives between frames, barriers become vkCmdPipelineBarrier2, fragment passes get
// dynamic rendering with a full-target viewport, and every pass is timed.

#include <map>
#include <memory>
#include <vector>

#include "fg/frame_graph.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/image.hpp"

namespace vs::vk {

class Context;

/// Physical images for transient slots, kept across frames while their description holds.
class TransientPool {
public:
    explicit TransientPool(Context& context) : context_(context) {}
    Image& get(uint32_t slot, const fg::ImageDesc& desc, VkImageUsageFlags usage);

private:
    Context& context_;
    std::map<uint32_t, std::unique_ptr<Image>> images_;
};

class GraphBackend final : public fg::Backend {
public:
    GraphBackend(VkCommandBuffer cmd, TransientPool& pool, GpuTimer* timer)
        : cmd_(cmd), pool_(pool), timer_(timer) {}

    fg::PhysicalImage transient(uint32_t slot, const fg::ImageDesc& desc,
                                VkImageUsageFlags usage) override;
    VkCommandBuffer commandBuffer() override { return cmd_; }
    void barriers(std::span<const fg::ImageBarrier> barriers,
                  std::span<const fg::PhysicalImage* const> images) override;
    void beginPass(const std::string& name, fg::PassForm form) override;
    void beginRendering(std::span<const fg::Attachment> attachments,
                        std::span<const fg::PhysicalImage* const> images) override;
    void endRendering() override;
    void endPass(const std::string& name) override;

private:
    VkCommandBuffer cmd_;
    TransientPool& pool_;
    GpuTimer* timer_;
};

/// Compiles nothing: executes an already compiled `graph` in one command buffer, waits for it
/// and returns the per-pass GPU times.
std::vector<PassTime> runGraph(Context& context, fg::FrameGraph& graph, TransientPool& pool);

}  // namespace vs::vk
