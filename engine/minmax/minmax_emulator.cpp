#include "minmax/minmax_emulator.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "minmax/directional.hpp"
#include "minmax/fallback_march.hpp"
#include "minmax/traversal_cpu.hpp"
#include "reference/camera_rays.hpp"

namespace vs::minmax {

MinmaxFrame prepareMinmaxFrame(const scene::Scene& scene, uint32_t width, uint32_t height,
                               const ShadowMapView& shadowMap, const MinmaxSettings& settings) {
    MinmaxFrame frame;
    frame.setup = makeEpipolarSetup(scene, width, height, settings);
    const bool spot = scene.light.type == scene::LightType::Spot;
    if (!frame.setup.directional) {
        frame.tables = makeScatteringTables(scene, frame.setup, settings);
    }
    frame.rectified = rectifyShadowMap(scene, frame.setup, shadowMap, spot);
    frame.tree = buildMinmaxTree(frame.rectified);
    if (spot) {
        frame.textured = makeTexturedPrefix(*frame.tables, frame.rectified.t, frame.setup.slices);
    }
    return frame;
}

bool rayMarched(const EpipolarSetup& setup, const ScatteringTables* tables,
                const MinmaxSettings& settings, const glm::vec3& v, float farDistance) {
    const PixelCoordinates<float> p = pixelCoordinates(setup.frameFloat(), v, farDistance);
    const float angle = float(settings.epipoleAngle);
    const float span = float(settings.minRaySpan * setup.columnMax);
    const bool tail = tables && tailMarched(*tables, settings, float(setup.lightDistance),
                                            p.sinBeta, p.cosBeta, p.end, farDistance);
    return p.beta < angle || float(kPiD) - p.beta < angle || p.end < span || tail;
}

bool rayMarched(const MinmaxFrame& frame, const MinmaxSettings& settings, const glm::vec3& v,
                float farDistance) {
    return rayMarched(frame.setup, frame.tables ? &*frame.tables : nullptr, settings, v,
                      farDistance);
}

glm::vec3 minmaxPixel(const scene::Scene& scene, const MinmaxFrame& frame,
                      const MinmaxSettings& settings, const glm::vec3& v, float d,
                      TraversalResult* result) {
    const EpipolarFrame<float> f = frame.setup.frameFloat();
    const PixelCoordinates<float> p = pixelCoordinates(f, v, d);
    const float row = nearestRow(f, p.row);
    const auto rowIndex = static_cast<uint32_t>(row);
    const float xEnd = f.columnMap.coordinate(p.end);
    glm::vec3 sum(0.0f);
    TraversalResult walk;
    if (frame.setup.directional) {
        const DirectionalRay ray = directionalRay(scene, f.columnMap, p.sinBeta, p.cosBeta);
        walk =
            traverseRow(frame.tree, frame.rectified, rowIndex, p.beta, xEnd, settings.maxIterations,
                        settings.fallbackSteps, [&](float a, float b) { sum += ray.run(a, b); });
    } else {
        const ScatteringTables& tables = *frame.tables;
        const std::array<glm::vec3, kMaxTerms> b = lookupBTerms(tables, p.beta);
        const TexturedPrefix* textured = frame.textured ? &*frame.textured : nullptr;
        walk = traverseRow(frame.tree, frame.rectified, rowIndex, p.beta, xEnd,
                           settings.maxIterations, settings.fallbackSteps, [&](float a, float e) {
                               for (uint32_t i = 0; i < tables.terms; ++i) {
                                   const glm::vec3 delta =
                                       textured ? lookupP(*textured, i, rowIndex, e) -
                                                      lookupP(*textured, i, rowIndex, a)
                                                : lookupP(tables, i, e) - lookupP(tables, i, a);
                                   sum += b[i] * delta;
                               }
                           });
        sum /= f.lightDistance * p.sinBeta;  // the 1 / (D sin beta) factored out of the SVD
    }
    if (result) {
        *result = walk;
    }
    return sum;
}

FloatImage renderMinmaxCpu(const scene::Scene& scene, uint32_t width, uint32_t height,
                           const reference::SurfaceDistance& distances,
                           const ShadowMapView& shadowMap, const MinmaxSettings& settings,
                           MinmaxStats* stats) {
    FloatImage image = FloatImage::make(width, height, {"R", "G", "B"});
    MinmaxStats local;
    local.pixels = size_t{width} * height;
    const bool dark = !scene.medium || scene.medium->sigmaS == glm::dvec3(0.0) ||
                      scene.light.intensity == glm::dvec3(0.0);
    if (dark) {
        if (stats) {
            *stats = local;
        }
        return image;
    }
    const MinmaxFrame frame = prepareMinmaxFrame(scene, width, height, shadowMap, settings);
    if (frame.tables) {
        local.terms = frame.tables->terms;
        local.residual = frame.tables->maxResidual;
    }

    const FallbackMarch march(scene, shadowMap);

    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const glm::dvec3 v = reference::cameraRayDirection(scene.camera, width, height, x, y);
            const std::optional<double> hit = distances(x, y, scene.camera.position, v);
            const double d = hit ? *hit : reference::farPlaneDistance(scene.camera, v);
            const glm::vec3 vf(v);
            glm::vec3 value(0.0f);
            const auto farDistance = float(reference::farPlaneDistance(scene.camera, v));
            if (rayMarched(frame, settings, vf, farDistance)) {
                ++local.epipolePixels;
                value = march.scatter(scene.camera.position, v, d);
            } else {
                TraversalResult walk;
                value = minmaxPixel(scene, frame, settings, vf, float(d), &walk);
                local.iterations += walk.iterations;
                local.boundHits += walk.boundHit ? 1 : 0;
            }
            for (uint32_t c = 0; c < 3; ++c) {
                image.at(x, y, c) = value[c];
            }
        }
    }
    if (stats) {
        *stats = local;
    }
    return image;
}

}  // namespace vs::minmax
