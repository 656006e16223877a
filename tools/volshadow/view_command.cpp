// `volshadow view`: the interactive viewer (tools/viewer), on the per-frame path a host
// engine uses.

#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "viewer/swapchain.hpp"
#include "viewer_options.hpp"

namespace vs::cli {

namespace {

struct ViewOptions {
    CommonOptions common;
    std::string presentMode = "fifo";
    std::string script;
    std::string framesOut;
    std::string timings;
    std::string saveDir = ".";
};

}  // namespace

RunFn addViewCommand(CLI::App& app) {
    auto o = std::make_shared<ViewOptions>();
    o->common.method = "minmax";
    o->common.size = "1024x768";
    CLI::App* command = app.add_subcommand(
        "view",
        "open a window on a scene: fly around, move the light, tune the medium, switch "
        "method, path and AOV, and watch the frame times (keys: README.md, Using the viewer)");
    addCommonOptions(*command, o->common);
    command
        ->add_option("--present-mode", o->presentMode,
                     "swapchain presentation: fifo (vsync, always there), mailbox, immediate, "
                     "fifo-relaxed")
        ->check(CLI::IsMember({"fifo", "mailbox", "immediate", "fifo-relaxed"}))
        ->capture_default_str();
    command->add_option("--script", o->script,
                        "play a camera/light path (JSON: key frames and a frame count; "
                        "tools/viewer/script.hpp) and exit");
    command->add_option("--frames-out", o->framesOut,
                        "write every frame into this folder as frame_NNNN.exr (linear) and "
                        ".png (as shown, overlay included)");
    command->add_option("--timings", o->timings,
                        "write per-frame CPU and GPU ms and the passes that ran as JSON");
    command->add_option("--save-dir", o->saveDir, "where F12 writes the frame")
        ->capture_default_str();
    return [o] {
        viewer::RunOptions run =
            viewerRunOptions(o->common, o->script, o->framesOut, o->timings, "view");
        run.presentMode = *viewer::presentModeNamed(o->presentMode);
        run.saveDir = o->saveDir;
        return viewer::runWindowed(run);
    };
}

}  // namespace vs::cli
