#pragma once
// The frame graph's Vulkan backend: transient images come from a pool that survives between
// frames, barriers become vkCmdPipelineBarrier2, fragment passes get
// dynamic rendering with a full-target viewport, and every pass is timed.

#include <map>
#include <memory>
#include <vector>

#include "fg/frame_graph.hpp"
#include "vk/context.hpp"
#include "vk/gpu_timer.hpp"
#include "vk/image.hpp"

namespace vs::fg {

/// Physical images for transient slots, kept across frames while their description holds.
class TransientPool {
public:
    explicit TransientPool(vk::Context& context) : context_(context) {}
    vk::Image& get(uint32_t slot, const ImageDesc& desc, VkImageUsageFlags usage);

private:
    vk::Context& context_;
    std::map<uint32_t, std::unique_ptr<vk::Image>> images_;
};

class VulkanBackend final : public Backend {
public:
    VulkanBackend(VkCommandBuffer cmd, TransientPool& pool, vk::GpuTimer* timer)
        : cmd_(cmd), pool_(pool), timer_(timer) {}
    /// Times each pass by the wall clock (PassClock::Wall): `cut` submits it and waits.
    VulkanBackend(VkCommandBuffer cmd, TransientPool& pool, const vk::Context::CutFn& cut,
                  std::vector<vk::PassTime>& wallTimes)
        : cmd_(cmd), pool_(pool), timer_(nullptr), cut_(&cut), wallTimes_(&wallTimes) {}

    PhysicalImage transient(uint32_t slot, const ImageDesc& desc, VkImageUsageFlags usage) override;
    VkCommandBuffer commandBuffer() override { return cmd_; }
    void barriers(std::span<const ImageBarrier> barriers,
                  std::span<const PhysicalImage* const> images) override;
    void beginPass(const std::string& name, PassForm form) override;
    void beginRendering(std::span<const Attachment> attachments,
                        std::span<const PhysicalImage* const> images) override;
    void endRendering() override;
    void endPass(const std::string& name) override;

private:
    VkCommandBuffer cmd_;
    TransientPool& pool_;
    vk::GpuTimer* timer_;
    const vk::Context::CutFn* cut_ = nullptr;
    std::vector<vk::PassTime>* wallTimes_ = nullptr;
};

/// Compiles nothing: executes an already compiled `graph`, waits for it and returns the
/// per-pass times by `clock` (Gpu: one command buffer; Wall: one a pass).
std::vector<vk::PassTime> runGraph(vk::Context& context, FrameGraph& graph, TransientPool& pool,
                                   PassClock clock = PassClock::Gpu);

}  // namespace vs::fg
