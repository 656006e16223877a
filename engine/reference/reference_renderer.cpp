#include "reference/reference_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "core/error.hpp"
#include "core/parallel_for.hpp"
#include "reference/camera_rays.hpp"

namespace vs::reference {

ReferenceImages renderReference(const scene::Scene& scene, uint32_t width, uint32_t height,
                                const SurfaceDistance& distances, const Visibility& visibility,
                                const IntegratorOptions& options, const ProgressFn& progress) {
    if (width == 0 || height == 0) {
        fail("renderReference: empty image {}x{}", width, height);
    }
    if (!distances) {
        fail("renderReference: no surface distance callback (use noSurfaces())");
    }
    const RayIntegrator integrator(scene, options);
    const scene::Camera& camera = scene.camera;
    ReferenceImages images{FloatImage::make(width, height, {"R", "G", "B"}),
                           FloatImage::make(width, height, {"R", "G", "B"}),
                           FloatImage::make(width, height, {"R", "G", "B"}),
                           FloatImage::make(width, height, {"Z"})};

    std::mutex mutex;  // guards doneRows and the progress callback
    uint32_t doneRows = 0;

    const auto store = [](FloatImage& image, uint32_t x, uint32_t y, const glm::dvec3& v) {
        for (uint32_t c = 0; c < 3; ++c) {
            image.at(x, y, c) = static_cast<float>(v[static_cast<int>(c)]);
        }
    };
    parallelFor(height, options.threads, [&](size_t row) {
        const auto y = static_cast<uint32_t>(row);
        for (uint32_t x = 0; x < width; ++x) {
            const glm::dvec3 dir = cameraRayDirection(camera, width, height, x, y);
            const double far = farPlaneDistance(camera, dir);
            const std::optional<double> hit = distances(x, y, camera.position, dir);
            if (hit && std::isnan(*hit)) {
                fail("renderReference: surface distance of pixel ({}, {}) is NaN", x, y);
            }
            // A surface beyond the far plane would have been clipped on the GPU.
            const double d = hit ? std::clamp(*hit, 0.0, far) : far;
            const RayIntegral ray = integrator.integrate(camera.position, dir, d, visibility);
            store(images.scatter, x, y, ray.scatter);
            store(images.transmittance, x, y, ray.transmittance);
            store(images.errorEstimate, x, y, ray.errorEstimate);
            images.distance.at(x, y, 0) = static_cast<float>(d);
        }
        const std::lock_guard lock(mutex);
        ++doneRows;
        if (progress) {
            progress(doneRows, height);
        }
    });
    return images;
}

}  // namespace vs::reference
