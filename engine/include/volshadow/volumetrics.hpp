#pragma once
// volshadow's volumetric shadows as a host engine adopts them: create once on the host's
// device, then each frame update what changed and either hand the passes to the host's frame
// graph (plan) or record them into the host's command buffer (record). docs/integration.md.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan_core.h>

#include "volshadow/device.hpp"
#include "volshadow/frame_plan.hpp"
#include "volshadow/inputs.hpp"

namespace volshadow {

struct VolumetricsCreateInfo {
    HostDevice device;
    /// Frames the host keeps in flight. Each frame slot has its own constants, tables and
    /// intermediates, so slot i may be updated while the GPU still runs slot j != i.
    uint32_t framesInFlight = 2;
};

/// The images of one frame for record(): the host's inputs in the layouts they are in, and
/// its outputs. See docs/integration.md for the barriers to place before and after.
struct FrameImages {
    ImageBinding depth;
    ImageBinding shadowMap;      ///< when FrameInputs::shadowMap.present
    ImageBinding scatter;        ///< OutputMode::Images
    ImageBinding transmittance;  ///< OutputMode::Images
    ImageBinding color;          ///< OutputMode::CompositeIntoColor
};

/// What the last update() of a slot decided and cost.
struct FrameReport {
    std::vector<std::string> passes;  ///< the passes of the frame, in order
    uint32_t svdTerms = 0;            ///< min-max, point and spot lights
    double svdResidual = 0.0;         ///< largest relative residual of the SVD tables
    /// The SVD tables were computed: no earlier frame (of any slot, among the few kept) had
    /// exactly their inputs (the light's distance and the beta range seen from the camera,
    /// the medium, the light's intensity, the settings).
    bool tablesRecomputed = false;
    /// The frame copies the tables into the slot's images (a transfer pass in its graph):
    /// they changed since the slot's last recorded frame.
    bool tablesUploaded = false;
    /// The host's shadow map was resampled into the slot's copy (ShadowMapInput::contentVersion).
    bool shadowMapResampled = false;
    double updateCpuMs = 0.0;  ///< CPU time of update()
};

class Volumetrics {
public:
    /// Checks the host's device (throws volshadow::Error naming a missing extension or
    /// feature) and creates what lives across frames. Creates no instance, device or queue.
    static std::unique_ptr<Volumetrics> create(const VolumetricsCreateInfo& info);
    virtual ~Volumetrics() = default;

    /// The CPU share of frame slot `slot` (0 .. framesInFlight - 1): validates `inputs`
    /// (throws volshadow::Error naming the field), and redoes only what depends on what
    /// changed since that slot last ran. The GPU must be done with the slot's previous frame.
    virtual void update(uint32_t slot, const FrameInputs& inputs) = 0;

    /// Way (a): the passes of the slot's frame as descriptions, after update().
    virtual FramePlan plan(uint32_t slot) const = 0;

    /// Way (b): records the slot's frame into `commandBuffer` with the barriers between its
    /// own passes and its intermediates, reading and writing the host's `images`.
    virtual void record(VkCommandBuffer commandBuffer, uint32_t slot,
                        const FrameImages& images) = 0;

    virtual FrameReport report(uint32_t slot) const = 0;
};

}  // namespace volshadow
