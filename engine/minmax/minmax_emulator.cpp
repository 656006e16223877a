#include "minmax/minmax_emulator.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "minmax/directional.hpp"
#include "minmax/traversal_cpu.hpp"
#include "reference/camera_rays.hpp"
#include "reference/ray_integrator.hpp"
#include "reference/visibility.hpp"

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

bool rayMarched(const MinmaxFrame& frame, const MinmaxSettings& settings, const glm::vec3& v,
                float farDistance) {
    const PixelCoordinates<float> p = pixelCoordinates(frame.setup.frameFloat(), v, farDistance);
    const float angle = float(settings.epipoleAngle);
    const float span = float(settings.minRaySpan * frame.setup.columnMax);
    const bool tail =
        frame.tables && tailMarched(*frame.tables, settings, float(frame.setup.lightDistance),
                                    p.sinBeta, p.cosBeta, p.end, farDistance);
    return p.beta < angle || float(kPiD) - p.beta < angle || p.end < span || tail;
}

glm::vec3 minmaxPixel(const scene::Scene& scene, const MinmaxFrame& frame,
                      const MinmaxSettings& settings, const glm::vec3& v, float d,
                      TraversalResult* result) {
    const EpipolarFrame<float> f = frame.setup.frameFloat();
    const PixelCoordinates<float> p = pixelCoordinates(f, v, d);
    const float row = nearestRow(f, p.row);
    const auto rowIndex = static_cast<uint32_t>(row);
    const float xEnd = p.end / f.columnWidth;
    const scene::Medium medium = scene.medium.value_or(scene::Medium{});
    glm::vec3 sum(0.0f);
    TraversalResult walk;
    if (frame.setup.directional) {
        // sigma_s rho(beta) E; cos(theta) = v . l = cos(beta).
        const glm::vec3 scale = glm::vec3(medium.sigmaS * scene.light.intensity) *
                                henyeyGreensteinFloat(float(medium.g), p.cosBeta);
        const glm::vec3 sigmaT(medium.sigmaT());
        const float toDistance = f.columnWidth / p.sinBeta;  // column coordinate -> s
        walk = traverseRow(frame.tree, frame.rectified, rowIndex, p.beta, xEnd,
                           settings.maxIterations, settings.fallbackSteps, [&](float a, float b) {
                               sum += directionalRun(scale, sigmaT, a * toDistance, b * toDistance);
                           });
    } else {
        const ScatteringTables& tables = *frame.tables;
        const float bc = betaCoordinate(tables, p.beta);
        std::array<glm::vec3, kMaxTerms> b{};
        for (uint32_t i = 0; i < tables.terms; ++i) {
            b[i] = lookupB(tables, i, bc);
        }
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

    // The near-epipole march: the reference integrator against the same map.
    reference::IntegratorOptions options;
    options.relativeTolerance = 1e-4;
    const reference::ShadowMapVisibility visibility(
        *shadowMap.projection, shadowMap.size,
        std::vector<float>(shadowMap.texels.begin(), shadowMap.texels.end()));
    const reference::RayIntegrator integrator(scene, options);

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
                value = glm::vec3(
                    integrator.integrate(scene.camera.position, v, d, visibility).scatter);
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
