#pragma once
// What `volshadow-bench sweep` measures on a scene: the points (a method and its settings),
// each knob varied alone around the defaults, then jointly on a coarse grid. The knob lists
// are named ("slices", "grid.steps", ...) so that `--knob NAME=LIST` can replace any of them.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "render/quality.hpp"
#include "render/render_settings.hpp"

namespace vs::bench {

/// One knob list: its name for --knob, what it sets, and its values as typed.
struct KnobList {
    std::string name;
    std::string help;
    std::vector<double> values;
};

/// Every knob list of a sweep, by name, in the order --help shows them.
struct SweepKnobs {
    std::vector<KnobList> lists;
    bool grid = true;  ///< the joint grids too, not only one knob at a time
    /// Add a point per quality preset and method (render/quality.hpp), knob "preset:NAME".
    bool presets = true;
    /// Only the presets' points: none of the lists (to measure changed presets alone).
    bool presetsOnly = false;
    std::vector<render::Method> methods{render::Method::Minmax, render::Method::Raymarch,
                                        render::Method::Incremental};

    /// The values of the list `name` (which must exist).
    const std::vector<double>& values(const std::string& name) const;
    /// Replaces a list from "NAME=V1,V2,..."; throws vs::Error naming the knob or the value.
    void set(const std::string& assignment);
};

/// The default lists, sized so the five shipped scenes take about half an hour on lavapipe
/// with 2 cores (docs/accuracy-vs-time.md); `dense` adds values between and beyond them.
SweepKnobs defaultKnobs(bool dense);

/// One measured point: a method and its settings (image size and AOV are the sweep's).
struct SweepPoint {
    render::Method method = render::Method::Minmax;
    /// Which lists produced it: "default", a knob name ("slices"), "grid" or "preset:NAME",
    /// joined with '+' when several produce the same settings (the point is measured once).
    std::string knobs;
    render::RenderSettings settings;
};

/// What a scene makes irrelevant: the SVD knobs of a directional light (it has no tables),
/// the shadow-map knob of a scene without geometry (it has no map).
struct SceneTraits {
    bool hasSvdTables = true;
    bool hasShadowMap = true;
};

/// The points of a sweep, defaults first, duplicates merged. Every point's settings pass
/// render::validateSettings; a value that does not throws vs::Error naming its knob.
std::vector<SweepPoint> planSweep(const SweepKnobs& knobs, const SceneTraits& traits);

/// The knob names and their value lists as "name=v1,v2", for the JSON's record of the run.
std::map<std::string, std::string> describeKnobs(const SweepKnobs& knobs);

}  // namespace vs::bench
