#pragma once
// The engine's frame: its shadow map, depth pre-pass and surface pass, then volshadow's
// passes through way (a) (plan(), scheduled by HostGraph) or way (b) (record()), then a copy
// of the three radiance images for the read-back. Two frames are in flight: a frame slot is
// waited for only when a later frame comes back to it.

#include <memory>
#include <vector>

#include "frame_inputs.hpp"
#include "frame_slot.hpp"
#include "options.hpp"
#include "raster_passes.hpp"
#include "volshadow/volumetrics.hpp"
#include "vulkan_device.hpp"

namespace host {

/// RGBA floats, rows top to bottom.
struct FramePixels {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> surface;
    std::vector<float> scatter;
    std::vector<float> transmittance;
};

class FrameLoop {
public:
    FrameLoop(VulkanDevice& device, const Scene& scene, const Options& options);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    /// Runs options.frames frames through `way` (Plan or Record). Every frame but the last
    /// but one turns the camera a little, so that a slot that read another's inputs would
    /// show; that frame, with the scene's own camera, is still in flight while the last is
    /// updated and recorded, and its pixels are returned.
    FramePixels run(Way way);

private:
    void recordFrame(FrameSlot& slot, uint32_t index, const FrameCamera& camera, Way way);

    static constexpr uint32_t kFramesInFlight = 2;
    VulkanDevice& device_;
    const Scene& scene_;
    const Options& options_;
    ShadowViews shadow_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    std::unique_ptr<RasterPasses> raster_;
    std::vector<std::unique_ptr<FrameSlot>> slots_;
    std::unique_ptr<volshadow::Volumetrics> volumetrics_;
};

}  // namespace host
