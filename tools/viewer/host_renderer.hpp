#pragma once
// The viewer as a host engine: it renders its own shadow map and camera view with volshadow's
// geometry passes, hands the surface distances and the shadow map to volshadow::Volumetrics
// (the per-frame path of docs/integration.md), schedules volshadow's planned passes in its
// own frame graph, composites and shows the chosen AOV, and draws the overlay on top.
//
// Only what changed is redone: the shadow map is rendered when the light's placement or the
// map size changed (and volshadow's copy of it resampled only then, through
// ShadowMapInput::contentVersion); the graph of a frame slot is rebuilt only when the shape of
// the frame changed (a setting, the size, the shadow map being redrawn), and otherwise run
// again with the slot's new constants.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fg/frame_graph.hpp"
#include "image/float_image.hpp"
#include "scene/scene.hpp"
#include "viewer/view_state.hpp"
#include "vk/gpu_timer.hpp"

namespace vs::vk {
class Context;
}

namespace vs::viewer {

/// The image a frame's picture goes to (a swapchain image, or an offscreen one) and its state
/// before and after the frame.
struct FrameTarget {
    fg::PhysicalImage image;
    fg::Access initial;
    fg::Access final;
};

struct FrameExtras {
    /// Draws the overlay into the target (in COLOR_ATTACHMENT_OPTIMAL); empty: no overlay.
    std::function<void(VkCommandBuffer, const fg::PhysicalImage& target)> overlay;
    /// Copies the picture (as shown, overlay included) and the linear AOV back (pixels()).
    bool readBack = false;
};

/// What a frame redid and what its CPU side cost.
struct FrameReport {
    std::vector<std::string> passes;  ///< the passes that ran, in order
    Changes changes;                  ///< against the frame before
    bool shadowRendered = false;      ///< the viewer's shadow map was rendered
    bool shadowResampled = false;     ///< volshadow resampled it into the slot's copy
    bool tablesRecomputed = false;    ///< volshadow recomputed the SVD tables
    bool tablesUploaded = false;      ///< and copied them into the slot's images
    bool graphRebuilt = false;        ///< the slot's frame graph was built and compiled anew
    uint32_t svdTerms = 0;
    double svdResidual = 0.0;
    double updateMs = 0.0;  ///< Volumetrics::update
    double graphMs = 0.0;   ///< plan(), binding, the graph's build (when rebuilt) and record
};

/// A frame read back (FrameExtras::readBack): display codes as shown, and the linear AOV.
struct FramePixels {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgb;  ///< sRGB codes, row 0 at the top
    FloatImage linear;         ///< the AOV's linear values (the final radiance for "final")
};

class HostRenderer {
public:
    HostRenderer(vk::Context& context, const scene::Scene& scene, uint32_t framesInFlight);
    ~HostRenderer();
    HostRenderer(const HostRenderer&) = delete;
    HostRenderer& operator=(const HostRenderer&) = delete;

    /// Records the frame of `state` for frame slot `slot` into `cmd`, sized as the target.
    /// The GPU must be done with the slot's previous frame. Throws vs::Error for settings
    /// volshadow refuses (naming the field).
    FrameReport record(VkCommandBuffer cmd, uint32_t slot, const ViewState& state,
                       const FrameTarget& target, const FrameExtras& extras);

    /// After the slot's frame has completed: the GPU time of each of its passes.
    std::vector<vk::PassTime> passTimes(uint32_t slot) const;
    /// After the slot's frame has completed, when it was read back.
    FramePixels pixels(uint32_t slot) const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace vs::viewer
