#pragma once
// The entry point that adds volumetric in-scattering to a frame graph: a host engine hands
// in its camera's surface distances and the light's shadow map, and gets the in-scattered
// radiance L(v) per pixel back as a graph image. Only the passes the inputs call for are
// added (see docs/architecture.md, "Simulate only what the scene calls for").

#include <cstdint>
#include <optional>

#include "fg/frame_graph.hpp"
#include "passes/minmax/minmax_passes.hpp"
#include "passes/pass_resources.hpp"

namespace vs::effect {

struct VolumetricsInputs {
    uint32_t width = 0;
    uint32_t height = 0;
    fg::PassForm form = fg::PassForm::Fragment;  ///< the ray march's, and min-max's default
    /// Min-max: each logical pass's form (passes/minmax/minmax_forms.hpp); unset: `form`.
    std::optional<passes::MinmaxForms> minmaxForms;
    /// Min-max: receives the handles of the intermediates (tests read them back).
    passes::MinmaxIntermediates* minmaxIntermediates = nullptr;
    fg::ImageHandle surfaceDistance;  ///< R32F eye-to-surface distance, 0 = no surface
    fg::ImageHandle shadowMap;        ///< invalid when nothing casts shadows
    /// The min-max method's state, prepared for this frame (passes::MinmaxState::prepare);
    /// null: brute-force ray marching.
    const passes::MinmaxState* minmax = nullptr;
    /// Min-max: nothing casts a shadow into the visible volume (effect_detection.hpp), so
    /// each ray is lit over its whole length: one pass. Needs no shadow map.
    bool unshadowed = false;
    /// Min-max: the epipole march even when no pixel needs it (the unculled graph).
    bool alwaysEpipolePass = false;
};

/// Adds the scattering passes; returns the in-scattered radiance (RGBA32F). Writes into
/// `target` when it is valid.
fg::ImageHandle addVolumetrics(fg::FrameGraph& graph, const passes::PassResources& resources,
                               const VolumetricsInputs& inputs, fg::ImageHandle target = {});

}  // namespace vs::effect
