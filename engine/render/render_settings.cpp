#include "render/render_settings.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "minmax/incremental_integration.hpp"

namespace vs::render {

const char* toString(Method method) {
    switch (method) {
        case Method::Raymarch:
            return "raymarch";
        case Method::Reference:
            return "reference";
        case Method::Minmax:
            return "minmax";
        case Method::Incremental:
            return "incremental";
    }
    return "?";
}

bool runsOnCpu(Method method) {
    return method == Method::Reference || method == Method::Incremental;
}

uint32_t defaultCpuThreads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

const char* toString(Aov aov) {
    switch (aov) {
        case Aov::Final:
            return "final";
        case Aov::Scatter:
            return "scatter";
        case Aov::Transmittance:
            return "transmittance";
    }
    return "?";
}

fg::PassForm raymarchForm(const RenderSettings& settings) {
    return passes::passFormsOf(settings.path, settings.passForms, "passForms").raymarch;
}

passes::MinmaxForms minmaxForms(const RenderSettings& settings) {
    return passes::passFormsOf(settings.path, settings.passForms, "passForms").minmax;
}

void validateSettings(const RenderSettings& s) {
    (void)passes::passFormsOf(s.path, s.passForms, "passForms");
    if (s.width == 0 || s.height == 0 || s.width > dx9::kMaxImageSide ||
        s.height > dx9::kMaxImageSide) {
        failField("size", fmt::format("{}x{}", s.width, s.height),
                  "each side must be between 1 and {}", dx9::kMaxImageSide);
    }
    if (s.steps == 0 || s.steps > 16384) {
        failField("steps", s.steps, "must be between 1 and 16384");
    }
    if (s.shadowSize < 16 || s.shadowSize > dx9::kMaxImageSide) {
        failField("shadowSize", s.shadowSize, "must be between 16 and {}", dx9::kMaxImageSide);
    }
    if (!(s.referenceTolerance > 0.0 && s.referenceTolerance < 1.0)) {
        failField("referenceTolerance", s.referenceTolerance, "must be in (0, 1)");
    }
    if (!(s.exposure >= 0.0f) || std::isinf(s.exposure)) {
        failField("exposure", s.exposure, "must be finite and >= 0");
    }
    if (s.method == Method::Minmax || s.method == Method::Incremental) {
        minmax::validateMinmaxSettings(s.minmax);
    }
    if (s.threads == 0 || s.threads > minmax::kMaxCpuThreads) {
        failField("threads", s.threads, "must be between 1 and {}", minmax::kMaxCpuThreads);
    }
}

}  // namespace vs::render
