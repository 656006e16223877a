#include "viewer_options.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "core/error.hpp"

namespace vs::cli {

viewer::RunOptions viewerRunOptions(CommonOptions& common, const std::string& script,
                                    const std::string& framesOut, const std::string& timings,
                                    const std::string& command) {
    if (common.method != "raymarch" && common.method != "minmax") {
        fail("--method {}: {} runs the GPU methods, raymarch and minmax", common.method, command);
    }
    if (common.aov != "final") {
        fail(
            "--aov {}: {} shows the AOVs on screen (V, or a script's \"aov\"), and writes the "
            "final image",
            common.aov, command);
    }
    if (!timings.empty() && std::filesystem::path(timings).extension() != ".json") {
        fail("--timings {}: the timings file must end in .json", timings);
    }
    const render::RenderSettings settings = resolveSettings(common);
    viewer::RunOptions o;
    o.scene = loadSceneWithOverrides(common, settings);
    o.width = settings.width;
    o.height = settings.height;
    o.context = common.context;
    o.framesOut = framesOut;
    o.timings = timings;
    if (!script.empty()) {
        o.script = viewer::Script::load(script);
    }
    viewer::ViewState& s = o.start;
    s.camera = o.scene.camera;
    s.light = o.scene.light;
    s.medium = o.scene.medium;
    if (!s.medium && !common.noMedium) {
        s.medium = viewer::defaultFog(o.scene);
        const scene::Medium& m = *s.medium;
        fmt::print(stderr,
                   "volshadow: {}: no medium: {} starts with a fog of sigma_s {:.4g} and "
                   "sigma_a {:.4g} (g {}), scaled to the bounds; --sigma-s and --sigma-a set "
                   "another, --no-medium none\n",
                   o.scene.source, command, m.sigmaS.x, m.sigmaA.x, m.g);
    }
    s.settings.method =
        common.method == "minmax" ? volshadow::Method::Minmax : volshadow::Method::Raymarch;
    s.settings.path = settings.path;
    s.settings.raymarch.steps = settings.steps;
    s.settings.minmax = settings.minmax;
    s.shadowSize = settings.shadowSize;
    return o;
}

}  // namespace vs::cli
