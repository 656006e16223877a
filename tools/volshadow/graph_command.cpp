// `volshadow graph`: prints the frame graph `volshadow render` would run with the same flags.

#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "options.hpp"
#include "render/renderer.hpp"

namespace vs::cli {

namespace {

struct GraphOptions {
    CommonOptions common;
    bool dot = false;
};

}  // namespace

RunFn addGraphCommand(CLI::App& app) {
    auto options = std::make_shared<GraphOptions>();
    CLI::App* command = app.add_subcommand(
        "graph", "print the compiled frame graph of a render: passes, culled passes, barriers");
    addCommonOptions(*command, options->common);
    command->add_flag("--dot", options->dot, "print Graphviz DOT instead of text");
    return [options] {
        const render::RenderSettings settings = resolveSettings(options->common);
        const scene::Scene scene = loadSceneWithOverrides(options->common, settings);
        vk::Context context(options->common.context);
        render::Renderer renderer(context, scene);
        fmt::print("{}", renderer.describeGraph(settings, options->dot));
        return kExitOk;
    };
}

}  // namespace vs::cli
