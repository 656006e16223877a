#include "sweep_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace vs::bench {

namespace {

using render::Method;
using render::RenderSettings;

/// How a knob's values are written and checked.
enum class Kind { Count, Angle, Path };

Kind kindOf(const std::string& name) {
    if (name.ends_with("epipole-angle")) {
        return Kind::Angle;
    }
    return name.ends_with("path") ? Kind::Path : Kind::Count;
}

/// Paths are stored as numbers: 0 fragment, 1 compute.
constexpr double kFragment = 0.0;
constexpr double kCompute = 1.0;

fg::PassForm pathOf(double value) {
    return value == kCompute ? fg::PassForm::Compute : fg::PassForm::Fragment;
}

std::string formatValue(Kind kind, double value) {
    if (kind == Kind::Path) {
        return value == kCompute ? "compute" : "fragment";
    }
    return fmt::format("{}", value);
}

double parseValue(const std::string& knob, Kind kind, const std::string& text) {
    if (kind == Kind::Path) {
        if (text == "fragment" || text == "compute") {
            return text == "compute" ? kCompute : kFragment;
        }
        fail("--knob {}: {}: a path is fragment or compute", knob, text);
    }
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) {
        fail("--knob {}: {}: not a number", knob, text);
    }
    if (kind == Kind::Count && (value < 0.0 || value != std::floor(value) || value > 1e6)) {
        fail("--knob {}: {}: must be a whole number", knob, text);
    }
    return value;
}

/// The settings of the defaults with one knob's value set (the knob named without its
/// "grid." or "incremental." prefix).
void setKnob(RenderSettings& s, const std::string& knob, double value) {
    const auto count = static_cast<uint32_t>(value);
    minmax::MinmaxSettings& m = s.minmax;
    if (knob == "slices") {
        m.slices = count;
    } else if (knob == "columns") {
        m.columns = count;
        m.directionalColumns = 0;  // the knob is every light's count
    } else if (knob == "terms") {
        m.terms = count;
    } else if (knob == "svd-grid") {
        m.gridBeta = count;
        m.gridGamma = count;
    } else if (knob == "epipole-angle") {
        m.epipoleAngle = value;
    } else if (knob == "sample-spacing") {
        m.sampleSpacing = value;
    } else if (knob == "shadow-size") {
        s.shadowSize = count;
    } else if (knob == "steps") {
        s.steps = count;
    } else if (knob == "path") {
        s.path = pathOf(value);
    } else {
        fail("internal: knob {} sets nothing", knob);
    }
}

/// "grid.minmax-shadow-size" -> "shadow-size": the setting a list varies.
std::string baseName(const std::string& name) {
    const size_t dot = name.find('.');
    std::string base = dot == std::string::npos ? name : name.substr(dot + 1);
    for (const char* method : {"minmax-", "raymarch-"}) {
        if (base.starts_with(method)) {
            base = base.substr(std::string(method).size());
        }
    }
    return base;
}

/// The fields that tell two points apart (everything a sweep varies).
std::string keyOf(const SweepPoint& p) {
    const RenderSettings& s = p.settings;
    const minmax::MinmaxSettings& m = s.minmax;
    return fmt::format("{} {} {} {} {} {} {} {} {} {} {} {}", render::toString(p.method),
                       static_cast<int>(s.path), s.shadowSize, s.steps, m.slices, m.columns,
                       m.directionalColumns, m.terms, m.gridBeta, m.gridGamma, m.epipoleAngle,
                       m.sampleSpacing);
}

class Planner {
public:
    Planner(const SweepKnobs& knobs, const SceneTraits& traits) : knobs_(knobs), traits_(traits) {}

    bool wants(Method method) const {
        return std::find(knobs_.methods.begin(), knobs_.methods.end(), method) !=
               knobs_.methods.end();
    }

    /// Whether varying `knob` can change anything on this scene.
    bool matters(const std::string& knob) const {
        if (knob == "terms" || knob == "svd-grid") {
            return traits_.hasSvdTables;
        }
        if (knob == "sample-spacing") {
            return traits_.hasShadowMap;  // without shadows one pass sums each ray: no walk
        }
        return knob != "shadow-size" || traits_.hasShadowMap;
    }

    void add(Method method, const std::string& label, const RenderSettings& settings,
             const std::string& knob, double value) {
        SweepPoint point{method, label, settings};
        point.settings.method = method;
        try {
            render::validateSettings(point.settings);
        } catch (const vs::Error& e) {
            fail("--knob {}={}: {}", knob, formatValue(kindOf(knob), value), e.what());
        }
        const std::string key = keyOf(point);
        for (SweepPoint& existing : points_) {
            if (keyOf(existing) == key) {
                if (existing.knobs.find(label) == std::string::npos) {
                    existing.knobs += "+" + label;
                }
                return;
            }
        }
        points_.push_back(std::move(point));
    }

    /// One point per value of the list `name`, every other setting at its default.
    void oneAtATime(Method method, const std::string& name) {
        const std::string knob = baseName(name);
        if (!matters(knob)) {
            return;
        }
        for (const double value : knobs_.values(name)) {
            RenderSettings s;
            setKnob(s, knob, value);
            add(method, knob, s, name, value);
        }
    }

    /// Every combination of the lists `names`, the other settings at their defaults.
    void grid(Method method, const std::vector<std::string>& names) {
        std::vector<std::string> used;
        for (const std::string& name : names) {
            if (matters(baseName(name))) {
                used.push_back(name);
            }
        }
        std::vector<size_t> index(used.size(), 0);
        while (true) {
            RenderSettings s;
            for (size_t k = 0; k < used.size(); ++k) {
                setKnob(s, baseName(used[k]), knobs_.values(used[k])[index[k]]);
            }
            add(method, "grid", s, used.empty() ? "grid" : used.front(),
                used.empty() ? 0.0 : knobs_.values(used.front())[index[0]]);
            size_t k = 0;
            while (k < used.size() && ++index[k] == knobs_.values(used[k]).size()) {
                index[k++] = 0;
            }
            if (k == used.size()) {
                return;
            }
        }
    }

    void presets(Method method) {
        for (const render::Quality quality : render::kQualities) {
            RenderSettings s;
            render::applyQuality(s, render::qualitySettings(method, quality));
            add(method, fmt::format("preset:{}", render::toString(quality)), s, "preset", 0.0);
        }
    }

    std::vector<SweepPoint> take() { return std::move(points_); }

private:
    const SweepKnobs& knobs_;
    SceneTraits traits_;
    std::vector<SweepPoint> points_;
};

KnobList list(const std::string& name, const std::string& help, std::vector<double> values) {
    return {name, help, std::move(values)};
}

}  // namespace

const std::vector<double>& SweepKnobs::values(const std::string& name) const {
    for (const KnobList& l : lists) {
        if (l.name == name) {
            return l.values;
        }
    }
    fail("internal: no knob list {}", name);
}

void SweepKnobs::set(const std::string& assignment) {
    const size_t equals = assignment.find('=');
    const std::string name = assignment.substr(0, equals);
    auto found =
        std::find_if(lists.begin(), lists.end(), [&](const KnobList& l) { return l.name == name; });
    if (found == lists.end()) {
        std::string names;
        for (const KnobList& l : lists) {
            names += (names.empty() ? "" : ", ") + l.name;
        }
        fail("--knob {}: unknown knob '{}' (knobs: {})", assignment, name, names);
    }
    if (equals == std::string::npos || equals + 1 == assignment.size()) {
        fail("--knob {}: expected {}=V1,V2,...", assignment, name);
    }
    std::vector<double> values;
    size_t start = equals + 1;
    while (start <= assignment.size()) {
        size_t comma = assignment.find(',', start);
        comma = comma == std::string::npos ? assignment.size() : comma;
        values.push_back(parseValue(name, kindOf(name), assignment.substr(start, comma - start)));
        start = comma + 1;
    }
    found->values = std::move(values);
}

SweepKnobs defaultKnobs(bool dense) {
    SweepKnobs k;
    auto pick = [dense](std::vector<double> coarse, std::vector<double> fine) {
        return dense ? fine : coarse;
    };
    // Measured on lavapipe with 2 cores at a load of ~5 (other builds): a 512x512 min-max
    // point costs 1-2 s on colonnade and 6-13 s on projector (warm-up and 3 frames, plus the
    // 128x128 error image), a ray-march point about 0.02 (colonnade) to 0.035 (projector)
    // seconds per step. These lists keep the five shipped scenes near half an hour.
    k.lists = {
        list("slices", "min-max rectified rows, alone",
             pick({128, 256, 512, 2048}, {64, 128, 256, 512, 768, 1536, 2048, 4096})),
        list("columns", "min-max rectified columns, alone",
             pick({128, 256, 512, 2048, 4095}, {64, 128, 256, 512, 768, 1536, 2048, 4095})),
        list("terms", "min-max SVD terms, alone", pick({1, 2, 3, 6}, {1, 2, 3, 5, 6, 8, 12})),
        list("svd-grid", "min-max SVD grid side, alone (0: from |g|)",
             pick({32, 128, 256}, {16, 32, 64, 128, 256, 512})),
        list("epipole-angle", "min-max near-epipole march angle in radians, alone",
             pick({0.005, 0.08}, {0.0025, 0.005, 0.01, 0.04, 0.08, 0.16})),
        // Epipolar sampling's error depends on the image's size: its points need
        // --error-size at the timed size to be fair (docs/results.md, "Epipolar sampling").
        list("sample-spacing",
             "min-max epipolar sampling, pixels between samples along a slice, alone (0: a "
             "walk per pixel)",
             pick({2, 4, 8}, {1, 2, 3, 4, 6, 8, 12, 16})),
        list("shadow-size", "shadow-map side, alone (min-max and ray march)",
             pick({512, 2048}, {256, 512, 2048, 4096})),
        list("steps", "ray-march steps, alone",
             pick({16, 32, 64, 128, 256, 512, 1024, 2048},
                  {8, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1024, 1536, 2048, 3072,
                   4096})),
        list("path", "ray-march pass form, alone: fragment, compute", {kFragment, kCompute}),
        list("grid.slices", "min-max joint grid: slices",
             pick({256, 1024, 2048}, {256, 512, 1024, 2048})),
        list("grid.columns", "min-max joint grid: columns",
             pick({256, 1024, 2048}, {256, 512, 1024, 2048})),
        list("grid.terms", "min-max joint grid: SVD terms", pick({2, 4}, {2, 3, 4, 6})),
        list("grid.minmax-shadow-size", "min-max joint grid: shadow-map side",
             pick({1024}, {1024, 2048})),
        list("grid.steps", "ray-march joint grid: steps",
             pick({64, 256, 1024, 2048}, {32, 64, 128, 256, 512, 1024, 2048, 4096})),
        list("grid.raymarch-shadow-size", "ray-march joint grid: shadow-map side",
             pick({1024, 2048}, {512, 1024, 2048})),
        list("grid.path", "ray-march joint grid: pass form",
             pick({kFragment}, {kFragment, kCompute})),
        list("incremental.slices", "incremental integration: slices, alone",
             pick({256, 1024}, {256, 512, 1024, 2048})),
        list("incremental.columns", "incremental integration: columns, alone",
             pick({256, 1024}, {256, 512, 1024, 2048})),
        list("incremental.terms", "incremental integration: SVD terms, alone",
             pick({2, 4}, {1, 2, 3, 4, 6})),
    };
    return k;
}

std::vector<SweepPoint> planSweep(const SweepKnobs& knobs, const SceneTraits& traits) {
    Planner planner(knobs, traits);
    if (knobs.presetsOnly) {
        for (const Method method : knobs.methods) {
            planner.presets(method);
        }
        return planner.take();
    }
    for (const Method method : {Method::Minmax, Method::Raymarch, Method::Incremental}) {
        if (planner.wants(method)) {
            planner.add(method, "default", RenderSettings{}, "default", 0.0);
        }
    }
    if (planner.wants(Method::Minmax)) {
        for (const char* name : {"slices", "columns", "terms", "svd-grid", "epipole-angle",
                                 "sample-spacing", "shadow-size"}) {
            planner.oneAtATime(Method::Minmax, name);
        }
        if (knobs.grid) {
            planner.grid(Method::Minmax,
                         {"grid.slices", "grid.columns", "grid.terms", "grid.minmax-shadow-size"});
        }
    }
    if (planner.wants(Method::Raymarch)) {
        for (const char* name : {"steps", "shadow-size", "path"}) {
            planner.oneAtATime(Method::Raymarch, name);
        }
        if (knobs.grid) {
            planner.grid(Method::Raymarch,
                         {"grid.steps", "grid.raymarch-shadow-size", "grid.path"});
        }
    }
    if (planner.wants(Method::Incremental)) {
        for (const char* name :
             {"incremental.slices", "incremental.columns", "incremental.terms"}) {
            planner.oneAtATime(Method::Incremental, name);
        }
    }
    if (knobs.presets) {
        for (const Method method : knobs.methods) {
            planner.presets(method);
        }
    }
    return planner.take();
}

std::map<std::string, std::string> describeKnobs(const SweepKnobs& knobs) {
    std::map<std::string, std::string> out;
    for (const KnobList& l : knobs.lists) {
        std::string values;
        for (const double v : l.values) {
            values += (values.empty() ? "" : ",") + formatValue(kindOf(l.name), v);
        }
        out[l.name] = values;
    }
    return out;
}

}  // namespace vs::bench
