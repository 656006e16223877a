#pragma once
// Command-line options shared by `render` and `graph`: the scene, the render settings and the
// scene overrides for sweeps.

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.hpp"
#include "render/quality.hpp"
#include "render/render_settings.hpp"
#include "scene/overrides.hpp"
#include "scene/scene.hpp"
#include "vk/context.hpp"

namespace vs::cli {

struct CommonOptions {
    std::string scenePath;  ///< empty: the built-in default scene
    std::string size = "512x384";
    /// The product's method by default; the brute force is --method raymarch.
    std::string method = "minmax";
    std::string quality = render::toString(render::kDefaultQuality);
    std::string path = "fragment";
    std::vector<std::string> passForms;  ///< --pass-form NAME=FORM, repeatable
    std::string aov = "final";
    std::string referenceVisibility = "shadow-map";
    render::RenderSettings settings;
    vk::ContextOptions context;

    std::vector<double> sigmaS, sigmaA, lightPosition, lightDirection, lightIntensity,
        cameraPosition, cameraTarget;
    std::optional<double> g, spotInner, spotOuter, yfov, znear, zfar;
    bool noMedium = false;
    bool noEffectCulling = false;  ///< --no-effect-culling: RenderSettings::cullEffects false
    std::string drawBatching = "material";  ///< --draw-batching material|node
    std::string depthPrepass = "on";        ///< --depth-prepass on|off
    std::string light;                      ///< --light point|spot|directional; empty: none
    std::optional<uint32_t> lightIndex;     ///< --light-index
    /// The command the flags were added to: resolveSettings asks it which flags were given,
    /// since a flag given explicitly wins over the --quality preset.
    CLI::App* command = nullptr;
};

/// Registers that `flag` sets the API field `field` (and `otherField`) and returns `flag`.
std::string flagFor(const std::string& flag, const std::string& field,
                    const std::string& otherField = "");

/// The error's message with the API field it names replaced by the flag that sets it.
std::string inFlagTerms(const vs::Error& error);

/// Adds the shared flags to `command`, documented for --help.
void addCommonOptions(CLI::App& command, CommonOptions& options);

/// Turns the parsed strings into settings: the --quality preset of the method (what
/// render/quality.hpp sets), then every flag given explicitly. Throws vs::Error naming the flag.
render::RenderSettings resolveSettings(CommonOptions& options);

/// Loads the scene (or the built-in one), settles its camera (framed for the image `settings`
/// gives) and light (scene/scene_completion.hpp), printing what was decided to stderr, and
/// applies the overrides.
scene::Scene loadSceneWithOverrides(const CommonOptions& options,
                                    const render::RenderSettings& settings);

}  // namespace vs::cli
