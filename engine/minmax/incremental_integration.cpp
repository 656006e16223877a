#include "minmax/incremental_integration.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "core/parallel_for.hpp"
#include "minmax/epipolar_setup.hpp"
#include "minmax/fallback_march.hpp"
#include "minmax/incremental_slice.hpp"
#include "minmax/minmax_emulator.hpp"
#include "minmax/scattering_tables.hpp"
#include "reference/camera_rays.hpp"
#include "reference/light_model.hpp"

namespace vs::minmax {

namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double cpuMsSince(std::clock_t start) {
    return 1000.0 * double(std::clock() - start) / CLOCKS_PER_SEC;
}

/// CPU time of the calling thread, in nanoseconds.
int64_t threadCpuNs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

/// Fallback pixels per task: a few hundred microseconds of work each, so that the tasks
/// spread evenly over the threads.
constexpr size_t kMarchedPerTask = 16;

constexpr int32_t kMarched = -1;

/// Where each pixel goes: a slice (its row of S) or the fallback march.
struct PixelPlan {
    std::vector<int32_t> row;      ///< per pixel: the row of S, or kMarched
    std::vector<SliceRay> ray;     ///< per pixel (traversed pixels only)
    std::vector<double> distance;  ///< per pixel: where the ray ends
};

PixelPlan planPixels(const scene::Scene& scene, uint32_t width, uint32_t height,
                     const reference::SurfaceDistance& distances, const EpipolarSetup& setup,
                     const ScatteringTables* tables, const MinmaxSettings& settings,
                     uint32_t threads) {
    const size_t pixels = size_t{width} * height;
    PixelPlan plan;
    plan.row.assign(pixels, kMarched);
    plan.ray.resize(pixels);
    plan.distance.resize(pixels);
    const EpipolarFrame<float> f = setup.frameFloat();
    const scene::Camera& camera = scene.camera;
    parallelFor(height, threads, [&](size_t rowIndex) {
        const auto y = static_cast<uint32_t>(rowIndex);
        for (uint32_t x = 0; x < width; ++x) {
            const size_t pixel = size_t{y} * width + x;
            const glm::dvec3 v = reference::cameraRayDirection(camera, width, height, x, y);
            const std::optional<double> hit = distances(x, y, camera.position, v);
            const double far = reference::farPlaneDistance(camera, v);
            const double d = hit ? *hit : far;  // as renderMinmaxCpu
            plan.distance[pixel] = d;
            const glm::vec3 vf(v);
            if (rayMarched(setup, tables, settings, vf, float(far))) {
                continue;
            }
            const PixelCoordinates<float> p = pixelCoordinates(f, vf, float(d));
            plan.row[pixel] = static_cast<int32_t>(nearestRow(f, p.row));
            plan.ray[pixel] = SliceRay{static_cast<uint32_t>(pixel), p.beta, p.sinBeta, p.cosBeta,
                                       f.columnMap.coordinate(p.end)};
        }
    });
    return plan;
}

/// The traversed rays grouped by slice (pixel order kept within each) and the fallback
/// pixels, in pixel order.
struct SliceGroups {
    std::vector<size_t> begin;  ///< slices + 1: slice r's rays are rays[begin[r], begin[r + 1])
    std::vector<SliceRay> rays;
    std::vector<uint32_t> marched;
};

SliceGroups groupBySlice(const PixelPlan& plan, uint32_t slices) {
    SliceGroups g;
    g.begin.assign(size_t{slices} + 1, 0);
    for (size_t p = 0; p < plan.row.size(); ++p) {
        if (plan.row[p] == kMarched) {
            g.marched.push_back(static_cast<uint32_t>(p));
        } else {
            ++g.begin[size_t(plan.row[p]) + 1];
        }
    }
    for (uint32_t r = 0; r < slices; ++r) {
        g.begin[r + 1] += g.begin[r];
    }
    g.rays.resize(g.begin.back());
    std::vector<size_t> cursor(g.begin.begin(), g.begin.end() - 1);
    for (size_t p = 0; p < plan.row.size(); ++p) {
        if (plan.row[p] != kMarched) {
            g.rays[cursor[size_t(plan.row[p])]++] = plan.ray[p];
        }
    }
    return g;
}

}  // namespace

IncrementalImages renderIncrementalCpu(const scene::Scene& scene, uint32_t width, uint32_t height,
                                       const reference::SurfaceDistance& distances,
                                       const ShadowMapView& shadowMap,
                                       const MinmaxSettings& settings, uint32_t threads,
                                       IncrementalStats* stats) {
    const Clock::time_point start = Clock::now();
    const std::clock_t cpuStart = std::clock();
    validateMinmaxSettings(settings);
    if (threads == 0 || threads > kMaxCpuThreads) {
        failField("threads", threads, "must be between 1 and {}", kMaxCpuThreads);
    }
    if (width == 0 || height == 0) {
        fail("renderIncrementalCpu: empty image {}x{}", width, height);
    }
    if (!distances) {
        fail("renderIncrementalCpu: no surface distance callback (use noSurfaces())");
    }
    checkShadowMap(scene, shadowMap);
    IncrementalStats local;
    local.pixels = size_t{width} * height;
    local.threads = threads;
    IncrementalImages out{FloatImage::make(width, height, {"R", "G", "B"}),
                          FloatImage::make(width, height, {"R", "G", "B"}, 1.0f)};
    const scene::Medium medium = scene.medium.value_or(scene::Medium{});
    const bool dark = !scene.medium || medium.sigmaS == glm::dvec3(0.0) ||
                      scene.light.intensity == glm::dvec3(0.0);

    const EpipolarSetup setup = makeEpipolarSetup(scene, width, height, settings);
    std::optional<ScatteringTables> tables;
    if (!setup.directional && !dark) {
        tables = makeScatteringTables(scene, setup, settings);
        local.terms = tables->terms;
        local.residual = tables->maxResidual;
    }
    local.setupMs = msSince(start);
    const ScatteringTables* tablesOrNull = tables ? &*tables : nullptr;
    const PixelPlan plan =
        planPixels(scene, width, height, distances, setup, tablesOrNull, settings, threads);
    for (size_t p = 0; p < local.pixels; ++p) {
        const glm::dvec3 t = glm::exp(-medium.sigmaT() * plan.distance[p]);
        for (int c = 0; c < 3; ++c) {
            out.transmittance.data[p * 3 + size_t(c)] = static_cast<float>(t[c]);
        }
    }
    if (dark) {
        local.totalMs = msSince(start);
        local.cpuMs = cpuMsSince(cpuStart);
        if (stats) {
            *stats = local;
        }
        return out;
    }

    SliceGroups groups = groupBySlice(plan, setup.slices);
    local.marchedPixels = groups.marched.size();

    const reference::LightModel light(scene);
    std::optional<FallbackMarch> march;  // copies the shadow map: only when a pixel needs it
    if (!groups.marched.empty()) {
        march.emplace(scene, shadowMap);
    }
    const SliceFrame frame{scene, setup, tablesOrNull, shadowMap, light};
    std::atomic<size_t> slicesUsed{0}, columnsUsed{0}, removals{0};
    std::atomic<int64_t> fallbackNs{0};
    // The fallback pixels first: they cost the most per task.
    const std::vector<uint32_t>& marched = groups.marched;
    const size_t marchTasks = (marched.size() + kMarchedPerTask - 1) / kMarchedPerTask;
    parallelFor(marchTasks + setup.slices, threads, [&](size_t task) {
        if (task < marchTasks) {
            const int64_t taskStart = threadCpuNs();
            const size_t end = std::min(marched.size(), (task + 1) * kMarchedPerTask);
            for (size_t i = task * kMarchedPerTask; i < end; ++i) {
                const uint32_t p = marched[i];
                const glm::dvec3 v = reference::cameraRayDirection(scene.camera, width, height,
                                                                   p % width, p / width);
                storeRgb(out.scatter.data, p,
                         march->scatter(scene.camera.position, v, plan.distance[p]));
            }
            fallbackNs += threadCpuNs() - taskStart;
            return;
        }
        const auto row = static_cast<uint32_t>(task - marchTasks);
        const std::span<SliceRay> sliceRays(groups.rays.data() + groups.begin[row],
                                            groups.begin[row + 1] - groups.begin[row]);
        if (sliceRays.empty()) {
            return;
        }
        const SliceCounts counts = integrateSlice(frame, row, sliceRays, out.scatter.data);
        ++slicesUsed;
        columnsUsed += counts.columns;
        removals += counts.removals;
    });
    local.slices = slicesUsed;
    local.columns = columnsUsed;
    local.removals = removals;
    local.fallbackCpuMs = double(fallbackNs) * 1e-6;
    local.totalMs = msSince(start);
    local.cpuMs = cpuMsSince(cpuStart);
    if (stats) {
        *stats = local;
    }
    return out;
}

}  // namespace vs::minmax
