#include "effect/volumetrics.hpp"

#include "passes/raymarch/raymarch_pass.hpp"

namespace vs::effect {

fg::ImageHandle addVolumetrics(fg::FrameGraph& graph, const passes::PassResources& resources,
                               const VolumetricsInputs& inputs, fg::ImageHandle target) {
    if (inputs.minmax != nullptr) {
        return passes::addMinmaxPasses(
            graph, resources, *inputs.minmax,
            {.width = inputs.width,
             .height = inputs.height,
             .surfaceDistance = inputs.surfaceDistance,
             .shadowMap = inputs.shadowMap,
             .unshadowed = inputs.unshadowed,
             .alwaysEpipolePass = inputs.alwaysEpipolePass,
             .forms = inputs.minmaxForms.value_or(passes::MinmaxForms::all(inputs.form)),
             .intermediates = inputs.minmaxIntermediates},
            target);
    }
    return passes::addRaymarchPass(graph, resources, inputs.width, inputs.height, inputs.form,
                                   inputs.surfaceDistance, inputs.shadowMap, target);
}

}  // namespace vs::effect
