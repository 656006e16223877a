#include "render/reference_frame.hpp"

#include "reference/geometric_visibility.hpp"
#include "reference/reference_renderer.hpp"
#include "reference/surface_distance.hpp"
#include "reference/visibility.hpp"

namespace vs::render {

reference::SurfaceDistance readBackSurfaces(const ReferenceInputs& in) {
    // The camera pass writes 0 where a ray meets no surface; the reference reads negative
    // values as "none" (0 would be a surface at the eye).
    FloatImage distances = FloatImage::make(in.settings.width, in.settings.height, {"Z"});
    for (size_t i = 0; i < distances.data.size(); ++i) {
        const float d = in.surfaceDistance.at(i);
        distances.data[i] = d > 0.0f ? d : -1.0f;
    }
    return reference::surfacesFromDistanceMap(std::move(distances), in.scene.camera);
}

FloatImage composeAov(const ReferenceInputs& in, FloatImage scatter, FloatImage transmittance) {
    switch (in.settings.aov) {
        case Aov::Scatter:
            return scatter;
        case Aov::Transmittance:
            return transmittance;
        case Aov::Final:
            break;
    }
    FloatImage out = std::move(scatter);
    for (size_t p = 0; p < size_t(in.settings.width) * in.settings.height; ++p) {
        for (size_t c = 0; c < 3; ++c) {
            const float surface = in.surfaceRadiance.empty() ? 0.0f : in.surfaceRadiance[p * 4 + c];
            out.data[p * 3 + c] += surface * transmittance.data[p * 3 + c];
        }
    }
    return out;
}

FloatImage renderReferenceFrame(const ReferenceInputs& in, const ProgressFn& progress,
                                double* relativeErrorEstimate) {
    const uint32_t w = in.settings.width;
    const uint32_t h = in.settings.height;
    reference::SurfaceDistance surfaces = readBackSurfaces(in);

    std::unique_ptr<reference::Visibility> visibility;
    if (in.settings.referenceExact) {
        // Independent of every GPU pass: exact first hits and exact shadows.
        auto bvh = std::make_shared<const reference::TriangleBvh>(
            reference::TriangleBvh::fromScene(in.scene));
        surfaces = reference::surfacesFromGeometry(bvh, in.scene.camera);
        visibility = std::make_unique<reference::GeometricVisibility>(in.scene.light, bvh);
    } else if (in.shadowMap.empty()) {
        visibility = std::make_unique<reference::AlwaysLit>();
    } else {
        visibility = std::make_unique<reference::ShadowMapVisibility>(
            in.projection, in.settings.shadowSize, in.shadowMap);
    }
    reference::IntegratorOptions options;
    options.relativeTolerance = in.settings.referenceTolerance;
    reference::ReferenceImages images = reference::renderReference(
        in.scene, w, h, surfaces, *visibility, options, [&progress](uint32_t done, uint32_t total) {
            if (progress) {
                progress(done, total);
            }
        });

    if (relativeErrorEstimate != nullptr) {
        double estimate = 0.0;
        double scatter = 0.0;
        for (size_t i = 0; i < images.scatter.data.size(); ++i) {
            estimate += images.errorEstimate.data[i];
            scatter += images.scatter.data[i];
        }
        *relativeErrorEstimate = scatter > 0.0 ? estimate / scatter : 0.0;
    }
    return composeAov(in, std::move(images.scatter), std::move(images.transmittance));
}

}  // namespace vs::render
