#include "options.hpp"

#include <charconv>
#include <map>

#include <fmt/format.h>

#include "core/error.hpp"
#include "default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_completion.hpp"

namespace vs::cli {

namespace {

void addVector(CLI::App& command, const std::string& flag, std::vector<double>& target,
               const std::string& help) {
    command.add_option(flag, target, help)->expected(3)->delimiter(',')->type_name("X,Y,Z");
}

std::optional<glm::dvec3> vec3(const std::vector<double>& values) {
    if (values.empty()) {
        return std::nullopt;
    }
    return glm::dvec3(values[0], values[1], values[2]);
}

uint32_t parseSide(const std::string& text, const std::string& whole) {
    uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
        fail("--size {}: expected WIDTHxHEIGHT, e.g. 512x384", whole);
    }
    return value;
}

// The API field each flag sets, for errors that the engine words in API terms.
std::map<std::string, std::string>& flagsByField() {
    static std::map<std::string, std::string> flags;
    return flags;
}

/// --quality's help: each preset and what it sets for each method.
std::string qualityHelp() {
    std::string help =
        "draft | balanced | high: settings picked on the measured accuracy-vs-time fronts of "
        "the shipped scenes, about 5%, 1% and 0.3% error (docs/accuracy-vs-time.md has what each "
        "measured); a flag given explicitly wins over the preset.";
    for (const render::Quality quality : render::kQualities) {
        help += fmt::format("\n  {}:", render::toString(quality));
        for (const render::Method method :
             {render::Method::Minmax, render::Method::Raymarch, render::Method::Incremental,
              render::Method::Reference}) {
            help += fmt::format(" {} {};", render::toString(method),
                                render::describeQuality(render::qualitySettings(method, quality)));
        }
    }
    return help;
}

/// The flags a preset sets, for their help: their default comes from --quality.
const char* const kFromQuality = " (default: the --quality preset's)";

}  // namespace

std::string flagFor(const std::string& flag, const std::string& field,
                    const std::string& otherField) {
    flagsByField()[field] = flag;
    if (!otherField.empty()) {
        flagsByField()[otherField] = flag;
    }
    return flag;
}

std::string inFlagTerms(const vs::Error& error) {
    const auto flag = flagsByField().find(error.field());
    if (error.field().empty() || flag == flagsByField().end()) {
        return error.what();
    }
    return fmt::format("{} {}: {}", flag->second, error.value(), error.problem());
}

void addCommonOptions(CLI::App& command, CommonOptions& o) {
    o.command = &command;
    command.add_option("scene", o.scenePath,
                       "glTF 2.0 scene (.gltf or .glb); default: the built-in colonnade scene");
    command.add_option(flagFor("--size", "size"), o.size, "output size WIDTHxHEIGHT")
        ->capture_default_str();
    command
        .add_option("--method", o.method,
                    "minmax (the 1D min-max mipmap method) | raymarch (brute force) | reference "
                    "(CPU) | incremental (incremental integration on the CPU, on min-max's "
                    "rectified map and tables)")
        ->check(CLI::IsMember({"raymarch", "reference", "minmax", "incremental"}))
        ->capture_default_str();
    command.add_option("--quality", o.quality, qualityHelp())
        ->check(CLI::IsMember({"draft", "balanced", "high"}))
        ->capture_default_str();
    command.add_option(flagFor("--steps", "steps"), o.settings.steps,
                       "ray-march steps per camera ray" + std::string(kFromQuality));
    command.add_option(
        flagFor("--shadow-size", "shadowSize"), o.settings.shadowSize,
        "shadow map side in texels (each cube face for a point light)" + std::string(kFromQuality));
    command
        .add_option("--path", o.path,
                    "form of every scattering pass: fragment (the DX9 profile) | compute")
        ->check(CLI::IsMember({"fragment", "compute"}))
        ->capture_default_str();
    command.add_option("--pass-form", o.passForms,
                       "NAME=fragment|compute, repeatable: overrides --path for one pass; NAME "
                       "is raymarch, or a min-max pass: rectify, tree, prefix, scatter, "
                       "epipole, unshadowed (engine/passes/minmax/README.md)");
    command.add_flag("--no-effect-culling", o.noEffectCulling,
                     "build every pass the scene's geometry, light and medium could need, "
                     "not only those of the effects this frame has (no shadow in view: no "
                     "shadow map and one min-max pass; sigma_s 0: no scattering pass), to "
                     "compare with; docs/architecture.md");
    command
        .add_option("--draw-batching", o.drawBatching,
                    "how the camera pass draws the scene: material (one draw per material, "
                    "descriptors pushed when the material changes) or node (one draw and one "
                    "push per glTF primitive, as loaded), to compare; docs/results.md, "
                    "\"Geometry passes on a real model\"")
        ->check(CLI::IsMember({"material", "node"}))
        ->capture_default_str();
    command
        .add_option("--depth-prepass", o.depthPrepass,
                    "on: the camera pass shades only each pixel's nearest surface, after a "
                    "depth-only pre-pass (\"camera depth\"); off: it shades every fragment "
                    "that passes the depth test as it is drawn, to compare")
        ->check(CLI::IsMember({"on", "off"}))
        ->capture_default_str();
    command.add_flag("--depth-only-passes", o.settings.depthOnlyPasses,
                     "also run bare depth-only passes of the geometry from the camera "
                     "(\"depth-only camera\") and from the light (\"depth-only light\"), which "
                     "--timings reports: what the camera and shadow-map passes cost over "
                     "rasterising alone (tools/bench/geometry_passes.py)");
    command
        .add_option("--aov", o.aov,
                    "what to write: final (surface * transmittance + scattering), scatter "
                    "(in-scattered radiance alone) or transmittance (exp(-sigma_t d))")
        ->check(CLI::IsMember({"final", "scatter", "transmittance"}))
        ->capture_default_str();
    command
        .add_option(flagFor("--tolerance", "referenceTolerance"), o.settings.referenceTolerance,
                    "relative tolerance per ray of --method reference")
        ->capture_default_str();
    command
        .add_option("--reference-visibility", o.referenceVisibility,
                    "what --method reference tests visibility and ray ends against: "
                    "shadow-map (the GPU's shadow map and camera distances, isolating the "
                    "integration error) or exact (ray-triangle geometry, independent of "
                    "every GPU pass)")
        ->check(CLI::IsMember({"shadow-map", "exact"}))
        ->capture_default_str();
    const std::string mm = "Min-max and incremental methods (--method minmax, incremental)";
    minmax::MinmaxSettings& m = o.settings.minmax;
    command
        .add_option(flagFor("--slices", "minmax.slices"), m.slices,
                    "rows of the rectified shadow map (epipolar slices), <= 4096" +
                        std::string(kFromQuality))
        ->group(mm);
    command
        .add_option(flagFor("--columns", "minmax.columns"), m.columns,
                    "light-angle columns of the rectified map, <= 4095; a directional light's "
                    "too unless --directional-columns is given" +
                        std::string(kFromQuality))
        ->group(mm);
    command
        .add_option(flagFor("--directional-columns", "minmax.directionalColumns"),
                    m.directionalColumns,
                    "columns for a directional light, <= 4095; 0 = --columns (default: the "
                    "--quality preset's, 4 times its columns, unless --columns is given)")
        ->group(mm);
    command
        .add_option(flagFor("--terms", "minmax.terms"), m.terms,
                    "SVD terms N of the scattering tables; 0 = choose from --error-target (the "
                    "balanced and high presets: 0, at most 8; given, at most 16)" +
                        std::string(kFromQuality))
        ->group(mm);
    command
        .add_option(flagFor("--error-target", "minmax.errorTarget"), m.errorTarget,
                    "with --terms 0: the smallest N whose relative SVD residual is below this "
                    "(default: the --quality preset's, 1e-4 at balanced and high; 1e-3 at "
                    "draft)")
        ->group(mm);
    command
        .add_option(flagFor("--svd-grid", "minmax.gridBeta", "minmax.gridGamma"), m.gridBeta,
                    "SVD sampling grid side (beta x gamma); 0 = from |g|: 64 up to 0.5, 128 up "
                    "to 0.8, 256 above" +
                        std::string(kFromQuality))
        ->group(mm)
        ->each([&m](const std::string&) { m.gridGamma = m.gridBeta; });
    command
        .add_option(flagFor("--epipole-angle", "minmax.epipoleAngle"), m.epipoleAngle,
                    "radians: pixels this close to the epipole or anti-epipole are ray-marched" +
                        std::string(kFromQuality))
        ->group(mm);
    command
        .add_option(flagFor("--outer-column-ratio", "minmax.outerColumnRatio"), m.outerColumnRatio,
                    "columns that only rays leaving the scene's bounds reach are this many times "
                    "wider than those inside, 1..64 (1: equal columns)")
        ->capture_default_str()
        ->group(mm);
    command
        .add_option(flagFor("--min-ray-span", "minmax.minRaySpan"), m.minRaySpan,
                    "pixels whose far-plane end is below this fraction of the column range are "
                    "ray-marched")
        ->capture_default_str()
        ->group(mm);
    command
        .add_option(flagFor("--tail-cells", "minmax.tailCells"), m.tailCells,
                    "point and spot lights: pixels whose far-plane end is within this many SVD "
                    "grid cells of pi - beta are ray-marched (0: none)")
        ->capture_default_str()
        ->group(mm);
    command
        .add_option(flagFor("--max-iterations", "minmax.maxIterations"), m.maxIterations,
                    "traversal steps per pixel; a pixel that reaches it is finished by a march "
                    "and counted")
        ->capture_default_str()
        ->group(mm);
    command
        .add_option(flagFor("--sample-spacing", "minmax.sampleSpacing"), m.sampleSpacing,
                    "epipolar sampling: walk at samples this many pixels apart along each slice "
                    "and interpolate between them where the surface distance is continuous, "
                    "1..64; 0: a walk per pixel (default: the --quality preset's, 8 at draft, "
                    "4 at balanced, 0 at high)")
        ->group(mm);
    command
        .add_option(flagFor("--sample-depth-tolerance", "minmax.sampleDepthTolerance"),
                    m.sampleDepthTolerance,
                    "epipolar sampling: a pixel takes the samples' value when their ray lengths "
                    "are within this fraction of its own, [0, 1)")
        ->capture_default_str()
        ->group(mm);
    command
        .add_option(flagFor("--threads", "threads"), o.settings.threads,
                    "CPU threads of --method incremental (slices are shared among them; the "
                    "image does not depend on the count), 1..256")
        ->capture_default_str()
        ->group(mm);
    command.add_option("--device", o.context.device,
                       "Vulkan device by index or name substring (default lavapipe; also "
                       "VOLSHADOW_DEVICE)");
    command.add_flag("--validate", o.context.validate,
                     "enable the validation layer with synchronization validation (also "
                     "VOLSHADOW_VALIDATE=1)");

    CLI::App* overrides = &command;
    const std::string group = "Scene overrides";
    auto grouped = [&](CLI::Option* option) { option->group(group); };
    addVector(*overrides, "--sigma-s", o.sigmaS, "medium scattering coefficient per unit, R,G,B");
    addVector(*overrides, "--sigma-a", o.sigmaA, "medium absorption coefficient per unit, R,G,B");
    grouped(command.add_option("--g", o.g, "Henyey-Greenstein g, |g| < 1 (> 0: forward)"));
    grouped(command.add_flag("--no-medium", o.noMedium, "remove the scene's medium"));
    addVector(*overrides, "--light-position", o.lightPosition, "light position (point, spot)");
    addVector(*overrides, "--light-direction", o.lightDirection,
              "direction the light travels (spot, directional)");
    addVector(*overrides, "--light-intensity", o.lightIntensity,
              "I0 (point, spot) or irradiance E (directional), R,G,B");
    grouped(command.add_option("--spot-inner", o.spotInner, "spot inner cone angle, radians"));
    grouped(command.add_option("--spot-outer", o.spotOuter, "spot outer cone angle, radians"));
    addVector(*overrides, "--camera-position", o.cameraPosition, "camera position");
    addVector(*overrides, "--camera-target", o.cameraTarget, "point the camera looks at");
    grouped(command.add_option("--yfov", o.yfov, "vertical field of view, radians"));
    grouped(command.add_option("--znear", o.znear, "camera near plane"));
    grouped(
        command.add_option("--zfar", o.zfar, "camera far plane (rays without a surface end here)"));
    const std::string light = "Light (for files without one, or with several)";
    command
        .add_option("--light", o.light,
                    "add a light in place of the file's (a file without one needs it), placed "
                    "from the bounds: above, to the right of and in front of them, 3 bounding "
                    "radii from their centre and aimed at it; a spot cone covers the bounding "
                    "sphere; I0 grows with the distance squared, so the lit model looks the "
                    "same at any scale. --light-position / --light-direction place it, "
                    "--light-intensity sets it")
        ->check(CLI::IsMember({"point", "spot", "directional"}))
        ->group(light);
    command
        .add_option("--light-index", o.lightIndex,
                    "which of the file's lights to use, in node traversal order (default 0; "
                    "a file with several says which was used)")
        ->group(light);
    for (const char* name : {"--sigma-s", "--sigma-a", "--light-position", "--light-direction",
                             "--light-intensity", "--camera-position", "--camera-target"}) {
        command.get_option(name)->group(group);
    }
}

render::RenderSettings resolveSettings(CommonOptions& o) {
    render::RenderSettings s = o.settings;
    const size_t x = o.size.find('x');
    if (x == std::string::npos) {
        fail("--size {}: expected WIDTHxHEIGHT, e.g. 512x384", o.size);
    }
    s.width = parseSide(o.size.substr(0, x), o.size);
    s.height = parseSide(o.size.substr(x + 1), o.size);
    s.method = o.method == "reference"     ? render::Method::Reference
               : o.method == "minmax"      ? render::Method::Minmax
               : o.method == "incremental" ? render::Method::Incremental
                                           : render::Method::Raymarch;
    s.path = o.path == "compute" ? fg::PassForm::Compute : fg::PassForm::Fragment;
    for (const std::string& entry : o.passForms) {
        const size_t equals = entry.find('=');
        const std::string form = equals == std::string::npos ? "" : entry.substr(equals + 1);
        if (form != "fragment" && form != "compute") {
            fail("--pass-form {}: expected NAME=fragment or NAME=compute", entry);
        }
        s.passForms[entry.substr(0, equals)] =
            form == "compute" ? fg::PassForm::Compute : fg::PassForm::Fragment;
    }
    s.aov = o.aov == "scatter"         ? render::Aov::Scatter
            : o.aov == "transmittance" ? render::Aov::Transmittance
                                       : render::Aov::Final;
    s.referenceExact = o.referenceVisibility == "exact";
    s.cullEffects = !o.noEffectCulling;
    s.geometry.batching = o.drawBatching == "node" ? passes::DrawBatching::PerNode
                                                   : passes::DrawBatching::PerMaterial;
    s.geometry.depthPrepass = o.depthPrepass == "on";
    // The preset fills what the command line left alone.
    render::QualitySettings preset =
        render::qualitySettings(s.method, *render::qualityNamed(o.quality));
    const auto given = [&o](const char* flag) {
        return o.command != nullptr && o.command->get_option(flag)->count() > 0;
    };
    for (auto [flag, field] :
         {std::pair{"--shadow-size", &preset.shadowSize}, std::pair{"--steps", &preset.steps},
          std::pair{"--slices", &preset.slices}, std::pair{"--columns", &preset.columns},
          std::pair{"--terms", &preset.terms}, std::pair{"--svd-grid", &preset.svdGrid},
          std::pair{"--directional-columns", &preset.directionalColumns}}) {
        if (given(flag)) {
            field->reset();
        }
    }
    // --terms takes the terms over from the preset's rule (its cap and target too).
    if (given("--terms")) {
        preset.termsCap.reset();
        preset.errorTarget.reset();
    }
    // --columns alone sets every light's columns: a directional light's follow it.
    if (given("--columns") && !given("--directional-columns")) {
        preset.directionalColumns = 0;
    }
    for (auto [flag, field] : {std::pair{"--error-target", &preset.errorTarget},
                               std::pair{"--epipole-angle", &preset.epipoleAngle},
                               std::pair{"--sample-spacing", &preset.sampleSpacing}}) {
        if (given(flag)) {
            field->reset();
        }
    }
    render::applyQuality(s, preset);
    const std::string applied = render::describeQuality(preset);
    fmt::print(stderr, "volshadow: --quality {} ({}): {}\n", o.quality, render::toString(s.method),
               applied.empty() ? "every setting it has was given on the command line" : applied);
    render::validateSettings(s);
    return s;
}

scene::Scene loadSceneWithOverrides(const CommonOptions& o, const render::RenderSettings& s) {
    scene::SceneFile file =
        o.scenePath.empty() ? scene::loadSceneFileFromMemory(defaultSceneBytes(), kDefaultSceneName,
                                                             std::filesystem::current_path())
                            : scene::loadSceneFile(o.scenePath);
    scene::CompletionOptions completion;
    completion.aspect = static_cast<double>(s.width) / static_cast<double>(s.height);
    if (!o.light.empty()) {
        completion.addLight = scene::lightTypeNamed(o.light);
    }
    completion.placement = {vec3(o.lightPosition), vec3(o.lightDirection), vec3(o.lightIntensity)};
    completion.lightIndex = o.lightIndex;
    scene::CompletedScene completed = scene::completeScene(std::move(file), completion);
    for (const std::string& note : completed.notes) {
        fmt::print(stderr, "volshadow: {}\n", note);
    }
    scene::Scene& scene = completed.scene;
    scene::SceneOverrides overrides;
    overrides.sigmaS = vec3(o.sigmaS);
    overrides.sigmaA = vec3(o.sigmaA);
    overrides.g = o.g;
    overrides.noMedium = o.noMedium;
    overrides.lightPosition = vec3(o.lightPosition);
    overrides.lightDirection = vec3(o.lightDirection);
    overrides.lightIntensity = vec3(o.lightIntensity);
    overrides.spotInner = o.spotInner;
    overrides.spotOuter = o.spotOuter;
    overrides.cameraPosition = vec3(o.cameraPosition);
    overrides.cameraTarget = vec3(o.cameraTarget);
    overrides.yfov = o.yfov;
    overrides.znear = o.znear;
    overrides.zfar = o.zfar;
    scene::applyOverrides(scene, overrides);
    return scene;
}

}  // namespace vs::cli
