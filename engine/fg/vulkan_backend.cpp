#include "fg/vulkan_backend.hpp"

#include <chrono>

#include "core/error.hpp"
#include "vk/context.hpp"

namespace vs::fg {

vk::Image& TransientPool::get(uint32_t slot, const ImageDesc& desc, VkImageUsageFlags usage) {
    std::unique_ptr<vk::Image>& image = images_[slot];
    if (!image || !(image->desc() == desc) || (image->usage() & usage) != usage) {
        image = std::make_unique<vk::Image>(context_, desc, usage);
    }
    return *image;
}

PhysicalImage VulkanBackend::transient(uint32_t slot, const ImageDesc& desc,
                                       VkImageUsageFlags usage) {
    return pool_.get(slot, desc, usage).physical();
}

void VulkanBackend::barriers(std::span<const ImageBarrier> barriers,
                             std::span<const PhysicalImage* const> images) {
    if (barriers.empty()) {
        return;
    }
    std::vector<VkImageMemoryBarrier2> list;
    list.reserve(barriers.size());
    for (size_t i = 0; i < barriers.size(); ++i) {
        const ImageBarrier& b = barriers[i];
        VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        barrier.srcStageMask = b.src.stage;
        barrier.srcAccessMask = b.src.access;
        barrier.dstStageMask = b.dst.stage;
        barrier.dstAccessMask = b.dst.access;
        barrier.oldLayout = b.src.layout;
        barrier.newLayout = b.dst.layout;
        barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        barrier.image = images[i]->image;
        barrier.subresourceRange = {vk::aspectOf(images[i]->desc.format), 0,
                                    VK_REMAINING_MIP_LEVELS, 0, VK_REMAINING_ARRAY_LAYERS};
        list.push_back(barrier);
    }
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = static_cast<uint32_t>(list.size());
    dependency.pImageMemoryBarriers = list.data();
    vkCmdPipelineBarrier2(cmd_, &dependency);
}

void VulkanBackend::beginPass(const std::string& name, PassForm form) {
    if (timer_ != nullptr) {
        // A lone dispatch or copy between timestamps reads near zero on lavapipe without a barrier.
        timer_->begin(cmd_, name, form != PassForm::Fragment);
    }
}

void VulkanBackend::beginRendering(std::span<const Attachment> attachments,
                                   std::span<const PhysicalImage* const> images) {
    std::vector<VkRenderingAttachmentInfo> colors;
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    bool hasDepth = false;
    VkExtent2D extent{0, 0};
    for (size_t i = 0; i < attachments.size(); ++i) {
        const Attachment& a = attachments[i];
        VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        info.imageView = images[i]->subresourceView(a.level, a.layer);
        info.imageLayout = a.depth ? VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL
                                   : VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        info.loadOp = a.load == LoadOp::Clear  ? VK_ATTACHMENT_LOAD_OP_CLEAR
                      : a.load == LoadOp::Load ? VK_ATTACHMENT_LOAD_OP_LOAD
                                               : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
        info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        info.clearValue = a.clear;
        extent = {std::max(1u, images[i]->desc.width >> a.level),
                  std::max(1u, images[i]->desc.height >> a.level)};
        if (a.depth) {
            depth = info;
            hasDepth = true;
        } else {
            if (colors.size() <= a.slot) {
                colors.resize(a.slot + 1, VkRenderingAttachmentInfo{
                                              VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO});
            }
            colors[a.slot] = info;
        }
    }
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = static_cast<uint32_t>(colors.size());
    rendering.pColorAttachments = colors.data();
    rendering.pDepthAttachment = hasDepth ? &depth : nullptr;
    vkCmdBeginRendering(cmd_, &rendering);

    const VkViewport viewport{
        0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height),
        0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd_, 0, 1, &viewport);
    vkCmdSetScissor(cmd_, 0, 1, &scissor);
}

void VulkanBackend::endRendering() {
    vkCmdEndRendering(cmd_);
}

void VulkanBackend::endPass(const std::string& name) {
    if (timer_ != nullptr) {
        timer_->end(cmd_);
    }
    if (cut_ != nullptr) {
        // The pass's barriers and commands alone; the time includes one submission's cost.
        const auto start = std::chrono::steady_clock::now();
        cmd_ = (*cut_)(cmd_);
        wallTimes_->push_back({name, std::chrono::duration<double, std::milli>(
                                         std::chrono::steady_clock::now() - start)
                                         .count()});
    }
}

std::vector<vk::PassTime> runGraph(vk::Context& context, FrameGraph& graph, TransientPool& pool,
                                   PassClock clock) {
    if (clock == PassClock::Wall) {
        std::vector<vk::PassTime> times;
        context.submitAndWaitInParts([&](VkCommandBuffer cmd, const vk::Context::CutFn& cut) {
            VulkanBackend backend(cmd, pool, cut, times);
            graph.execute(backend);
        });
        return times;
    }
    vk::GpuTimer timer(context);
    context.submitAndWait([&](VkCommandBuffer cmd) {
        timer.reset(cmd);
        VulkanBackend backend(cmd, pool, &timer);
        graph.execute(backend);
    });
    return timer.results();
}

}  // namespace vs::fg
