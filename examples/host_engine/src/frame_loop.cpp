#include "frame_loop.hpp"

#include <cstring>

#include <glm/gtc/packing.hpp>

#include "barriers.hpp"
#include "check.hpp"

namespace host {

namespace {

using volshadow::ImageState;

constexpr VkPipelineStageFlags2 kShaderStages =
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkPipelineStageFlags2 kDepthTests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
constexpr VkAccessFlags2 kDepthAccess =
    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;

// The states the engine's images go through in a frame.
constexpr ImageState kSampledLastFrame{kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                       VK_IMAGE_LAYOUT_UNDEFINED};
constexpr ImageState kDepthWrite{kDepthTests, kDepthAccess,
                                 VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL};
// volshadow's hand-over (volshadow/inputs.hpp): in the layout FrameInputs names, the writes
// visible to fragment and compute shader reads. The camera's depth is read by the surface
// pass's depth test at the same time.
constexpr ImageState kShadowHandedOver{kShaderStages, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
constexpr ImageState kDepthHandedOver{
    kShaderStages | kDepthTests,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
    VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
constexpr ImageState kCopiedLastFrame{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                      VK_IMAGE_LAYOUT_UNDEFINED};
constexpr ImageState kColorWrite{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                 VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                 VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
// What volshadow leaves its outputs in: OutputDesc::finalLayout, written by the colour
// attachment stage.
constexpr ImageState kVolshadowWrote{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                     VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
constexpr ImageState kCopySource{VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT,
                                 VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL};

void copyToBuffer(VkCommandBuffer cmd, const Image& image, const Buffer& buffer) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.info().width, image.info().height, 1};
    vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           buffer.handle(), 1, &region);
}

std::vector<float> unpackHalves(const Buffer& buffer) {
    std::vector<float> out(buffer.bytes() / 2);
    const auto* halves = static_cast<const uint16_t*>(buffer.mapped());
    for (size_t i = 0; i < out.size(); ++i) {
        out[i] = glm::unpackHalf1x16(halves[i]);
    }
    return out;
}

std::vector<float> floats(const Buffer& buffer) {
    std::vector<float> out(buffer.bytes() / sizeof(float));
    std::memcpy(out.data(), buffer.mapped(), buffer.bytes());
    return out;
}

}  // namespace

FrameLoop::FrameLoop(VulkanDevice& device, const Scene& scene, const Options& options)
    : device_(device), scene_(scene), options_(options), shadow_(shadowViews(scene)) {
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = device.queueFamily();
    HOST_VK(vkCreateCommandPool(device.device(), &pool, nullptr, &pool_));
    raster_ = std::make_unique<RasterPasses>(device.device(), device.physicalDevice(), scene,
                                             kFramesInFlight);
    const Lighting lighting = lightingOf(scene, shadow_);
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        slots_.push_back(std::make_unique<FrameSlot>(device.device(), device.physicalDevice(),
                                                     pool_, options.width, options.height,
                                                     options.shadowSize, shadow_.layers));
        std::memcpy(slots_[i]->lighting.mapped(), &lighting, sizeof(Lighting));
    }
    volumetrics_ = volshadow::Volumetrics::create(
        {.device = device.hostDevice(), .framesInFlight = kFramesInFlight});
}

FrameLoop::~FrameLoop() {
    vkDeviceWaitIdle(device_.device());
    volumetrics_.reset();
    slots_.clear();
    raster_.reset();
    vkDestroyCommandPool(device_.device(), pool_, nullptr);
}

FramePixels FrameLoop::run(Way way) {
    const double aspect = double(options_.width) / double(options_.height);
    const uint32_t shown = options_.frames - 2;
    for (uint32_t frame = 0; frame < options_.frames; ++frame) {
        const uint32_t index = frame % kFramesInFlight;
        FrameSlot& slot = *slots_[index];
        slot.wait();  // the slot's previous frame; the other slot's may still run
        const double yaw = 0.05 * (double(frame) - double(shown));
        const FrameCamera camera = frameCamera(scene_, aspect, yaw);
        volumetrics_->update(index,
                             frameInputs(scene_, camera, shadow_, options_.width, options_.height,
                                         options_.shadowSize, options_.settings));
        recordFrame(slot, index, camera, way);
        VkCommandBufferSubmitInfo commands{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
        commands.commandBuffer = slot.commands;
        VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
        submit.commandBufferInfoCount = 1;
        submit.pCommandBufferInfos = &commands;
        HOST_VK(vkResetFences(device_.device(), 1, &slot.done));
        HOST_VK(vkQueueSubmit2(device_.queue(), 1, &submit, slot.done));
    }
    for (const std::unique_ptr<FrameSlot>& slot : slots_) {
        slot->wait();
    }
    const FrameSlot& slot = *slots_[shown % kFramesInFlight];
    return {options_.width, options_.height, unpackHalves(slot.surfacePixels),
            floats(slot.scatterPixels), floats(slot.transmittancePixels)};
}

void FrameLoop::recordFrame(FrameSlot& slot, uint32_t index, const FrameCamera& camera, Way way) {
    VkCommandBuffer cmd = slot.commands;
    HOST_VK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HOST_VK(vkBeginCommandBuffer(cmd, &begin));

    // The engine's own passes.
    const glm::mat4 viewProjection(camera.projection * camera.view);
    imageBarrier(cmd, slot.shadowMap.handle(), kShadowFormat, kSampledLastFrame, kDepthWrite);
    raster_->recordShadowMap(cmd, slot.shadowMap, shadow_);
    imageBarrier(cmd, slot.depth.handle(), kCameraDepthFormat, kSampledLastFrame, kDepthWrite);
    raster_->recordDepthPrepass(cmd, slot.depth, viewProjection);
    imageBarrier(cmd, slot.shadowMap.handle(), kShadowFormat, kDepthWrite, kShadowHandedOver);
    imageBarrier(cmd, slot.depth.handle(), kCameraDepthFormat, kDepthWrite, kDepthHandedOver);
    imageBarrier(cmd, slot.surface.handle(), kSurfaceFormat, kCopiedLastFrame, kColorWrite);
    const VkDescriptorSet set =
        raster_->surfaceSet(index, slot.lighting, slot.shadowMap.arrayView());
    raster_->recordSurface(cmd, slot.surface, slot.depth, set, viewProjection);

    // volshadow's passes, reading the depth and shadow map as handed over above and writing
    // the scatter and transmittance images (their earlier content is discarded).
    if (way == Way::Record) {
        volumetrics_->record(cmd, index,
                             {.depth = slot.depth.binding(),
                              .shadowMap = slot.shadowMap.binding(),
                              .scatter = slot.scatter.binding(),
                              .transmittance = slot.transmittance.binding()});
    } else {
        slot.graph.record(cmd, volumetrics_->plan(index),
                          {{"host-depth", slot.depth.binding()},
                           {"host-shadow-map", slot.shadowMap.binding()},
                           {"host-scatter", slot.scatter.binding()},
                           {"host-transmittance", slot.transmittance.binding()}});
    }

    // The read-back.
    imageBarrier(cmd, slot.surface.handle(), kSurfaceFormat, kColorWrite, kCopySource);
    imageBarrier(cmd, slot.scatter.handle(), kVolumetricsFormat, kVolshadowWrote, kCopySource);
    imageBarrier(cmd, slot.transmittance.handle(), kVolumetricsFormat, kVolshadowWrote,
                 kCopySource);
    copyToBuffer(cmd, slot.surface, slot.surfacePixels);
    copyToBuffer(cmd, slot.scatter, slot.scatterPixels);
    copyToBuffer(cmd, slot.transmittance, slot.transmittancePixels);
    // A fence makes device writes available to the device only: this makes them the host's.
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dependency);
    HOST_VK(vkEndCommandBuffer(cmd));
}

}  // namespace host
