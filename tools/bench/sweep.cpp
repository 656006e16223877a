#include "sweep.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "render/renderer.hpp"

namespace vs::bench {

namespace {

using Clock = std::chrono::steady_clock;
using render::Method;

/// The references of one scene at the error size, made when first needed: one per shadow size
/// (the same-map error) and one with exact visibility.
class References {
public:
    References(render::Renderer& renderer, const SweepConfig& config, const std::string& name,
               SweepResult& result, const LogFn& log)
        : renderer_(renderer), config_(config), name_(name), result_(result), log_(log) {}

    const FloatImage& sameMap(uint32_t shadowSize) {
        if (const auto found = sameMap_.find(shadowSize); found != sameMap_.end()) {
            return found->second;
        }
        render::RenderSettings s = base();
        s.shadowSize = shadowSize;
        const Clock::time_point start = Clock::now();
        const FloatImage& image = sameMap_.emplace(shadowSize, render(s)).first->second;
        result_.referenceSeconds[shadowSize] = secondsSince(start);
        log_(fmt::format("{}: reference on the {} map in {:.1f} s", name_, shadowSize,
                         result_.referenceSeconds[shadowSize]));
        return image;
    }

    const FloatImage& exact() {
        if (!exact_) {
            render::RenderSettings s = base();
            s.referenceExact = true;
            const Clock::time_point start = Clock::now();
            exact_ = render(s);
            result_.exactReferenceSeconds = secondsSince(start);
            log_(fmt::format("{}: reference with exact visibility in {:.1f} s", name_,
                             result_.exactReferenceSeconds));
        }
        return *exact_;
    }

private:
    render::RenderSettings base() const {
        render::RenderSettings s;
        s.width = config_.errorSize.width;
        s.height = config_.errorSize.height;
        s.aov = render::Aov::Scatter;
        s.method = Method::Reference;
        s.threads = config_.cpuThreads;
        return s;
    }

    FloatImage render(const render::RenderSettings& s) {
        FloatImage image = renderer_.render(s).image;
        double sum = 0.0;
        for (const float v : image.data) {
            sum += v;
        }
        if (!(sum > 0.0)) {
            fail(
                "{}: the CPU reference is black: nothing scatters into the camera, so there is "
                "no error to measure",
                name_);
        }
        return image;
    }

    render::Renderer& renderer_;
    const SweepConfig& config_;
    const std::string& name_;
    SweepResult& result_;
    const LogFn& log_;
    std::map<uint32_t, FloatImage> sameMap_;
    std::optional<FloatImage> exact_;
};

std::string describe(const SweepPoint& p) {
    const render::RenderSettings& s = p.settings;
    const minmax::MinmaxSettings& m = s.minmax;
    if (p.method == Method::Raymarch) {
        return fmt::format("raymarch {} steps, {} path, {} map", s.steps,
                           s.path == fg::PassForm::Compute ? "compute" : "fragment", s.shadowSize);
    }
    return fmt::format("{} {}x{}{} terms {} grid {} angle {} spacing {} map {}",
                       render::toString(p.method), m.slices, m.columns,
                       m.directionalColumns == 0
                           ? std::string()
                           : fmt::format(" (directional {})", m.directionalColumns),
                       m.terms, m.gridBeta, m.epipoleAngle, m.sampleSpacing, s.shadowSize);
}

/// The error and the timing of one point into `row`.
void measurePoint(render::Renderer& renderer, References& references, const SweepConfig& config,
                  const SceneTraits& traits, SweepRow& row) {
    render::RenderSettings s = row.point.settings;
    s.threads = config.cpuThreads;
    s.width = config.errorSize.width;
    s.height = config.errorSize.height;
    s.aov = render::Aov::Scatter;
    // A scene without geometry has no shadow map: every shadow size is the same reference.
    const FloatImage& sameMap = references.sameMap(
        traits.hasShadowMap ? s.shadowSize : render::RenderSettings{}.shadowSize);
    const FloatImage image = renderer.render(s).image;
    row.errorSameMap = relativeError(image, sameMap);
    row.errorExact = relativeError(image, references.exact());

    // The timed frames render the final image, as measureScene's do.
    s.width = config.timingSize.width;
    s.height = config.timingSize.height;
    s.aov = render::Aov::Final;
    // Each pass alone on the wall clock, as the bench's (BenchConfig::passClock): lavapipe's
    // timestamps miss most of a masked fragment pass.
    s.passClock = fg::PassClock::Wall;
    const render::FrameResult timed = renderer.render(s, config.frames);
    row.gpu = summarise(timed.passes);
    row.frameMs = row.gpu.frameMs;
    row.scatterMs = row.gpu.scatterMs;
    if (timed.incremental) {
        row.scatterMs = timed.incremental->totalMs;
        row.frameMs += timed.incremental->totalMs;
        row.cpuMs = timed.incremental->cpuMs;
        row.svdTerms = timed.incremental->terms;
    }
    if (timed.minmax) {
        row.minmax = *timed.minmax;
        row.minmax.status.clear();
        row.svdTerms = timed.minmax->terms;
    }
}

}  // namespace

SceneTraits traitsOf(const scene::Scene& scene) {
    return {.hasSvdTables = scene.light.type != scene::LightType::Directional,
            .hasShadowMap = scene.hasGeometry()};
}

SweepResult sweepScene(vk::Context& context, const scene::Scene& scene, const std::string& name,
                       const std::vector<SweepPoint>& points, const SweepConfig& config,
                       const LogFn& log) {
    if (!scene.medium) {
        fail("{}: the scene has no medium, so there is no scattering to measure", name);
    }
    const Clock::time_point sceneStart = Clock::now();
    SweepResult result;
    result.name = name;
    result.light = scene::toString(scene.light.type);
    result.traits = traitsOf(scene);
    // As in measureScene: a Renderer keeps its last min-max frame's state, so min-max gets
    // its own and the ray march and the CPU methods share the other.
    render::Renderer marcher(context, scene);
    render::Renderer minmaxRenderer(context, scene);
    References references(marcher, config, name, result, log);
    // Outside the points' refusals below: a black reference ends the scene's sweep.
    (void)references.sameMap(render::RenderSettings{}.shadowSize);
    (void)references.exact();
    // One untimed frame per method at the timing size before its first point: a first run's
    // single warm-up frame did not absorb it all (the first point of each method, the
    // defaults, came out 1.3-2x slower than the same work measured later in the run).
    for (const Method method : {Method::Minmax, Method::Raymarch, Method::Incremental}) {
        for (const SweepPoint& point : points) {
            if (point.method == method) {
                render::RenderSettings s = point.settings;
                s.threads = config.cpuThreads;
                s.width = config.timingSize.width;
                s.height = config.timingSize.height;
                try {
                    (void)(method == Method::Minmax ? minmaxRenderer : marcher).render(s, 1);
                } catch (const vs::Error&) {
                    // Refused: the point itself will say so.
                }
                break;
            }
        }
    }

    for (size_t i = 0; i < points.size(); ++i) {
        const SweepPoint& point = points[i];
        const Clock::time_point start = Clock::now();
        render::Renderer& renderer = point.method == Method::Minmax ? minmaxRenderer : marcher;
        SweepRow row;
        row.point = point;

        try {
            measurePoint(renderer, references, config, result.traits, row);
        } catch (const vs::Error& e) {
            // A setting valid in general that this scene's light cannot take (a coloured
            // spot's per-row tables above the DX9 texture height): recorded, not fatal.
            log(fmt::format("{}: [{}/{}] {} ({}): refused: {}", name, i + 1, points.size(),
                            describe(point), point.knobs, e.what()));
            result.refused.push_back({point, e.what()});
            continue;
        }
        row.seconds = secondsSince(start);
        log(fmt::format(
            "{}: [{}/{}] {} ({}): error {:.3g}% (exact {:.3g}%), frame {:.1f} ms, "
            "scatter {:.1f} ms ({:.1f} s)",
            name, i + 1, points.size(), describe(point), point.knobs, 100.0 * row.errorSameMap,
            100.0 * row.errorExact, row.frameMs, row.scatterMs, row.seconds));
        if (!std::isfinite(row.errorSameMap)) {
            fail("{}: {}: NaN or infinite samples in the image", name, describe(point));
        }
        result.rows.push_back(std::move(row));
    }
    result.seconds = secondsSince(sceneStart);
    return result;
}

}  // namespace vs::bench
