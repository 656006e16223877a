// volshadow: volumetric shadows in participating media with 1D min-max mipmaps.

#include <fmt/format.h>

#include "commands.hpp"
#include "core/error.hpp"
#include "options.hpp"

int main(int argc, char** argv) {
    CLI::App app{
        "volshadow: real-time volumetric shadows (light shafts) in participating media.\n"
        "Exit codes: 0 success; 1 bad input (scene file, value, output path) or a rendering "
        "failure; 2 malformed command line."};
    app.require_subcommand(1);
    app.footer(
        "Exit codes: 0 success; 1 bad input or rendering failure (no output file is "
        "left behind); 2 malformed command line.");
    const vs::cli::RunFn render = vs::cli::addRenderCommand(app);
    const vs::cli::RunFn graph = vs::cli::addGraphCommand(app);
    const vs::cli::RunFn shaders = vs::cli::addShadersCommand(app);
    const vs::cli::RunFn compare = vs::cli::addCompareCommand(app);
    const vs::cli::RunFn view = vs::cli::addViewCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? vs::cli::kExitOk : vs::cli::kExitUsage;
    }
    try {
        if (app.got_subcommand("render")) {
            return render();
        }
        if (app.got_subcommand("graph")) {
            return graph();
        }
        if (app.got_subcommand("compare")) {
            return compare();
        }
        if (app.got_subcommand("view")) {
            return view();
        }
        return shaders();
    } catch (const vs::Error& e) {
        fmt::print(stderr, "volshadow: error: {}\n", vs::cli::inFlagTerms(e));
        return vs::cli::kExitError;
    } catch (const std::exception& e) {
        fmt::print(stderr, "volshadow: unexpected error: {}\n", e.what());
        return vs::cli::kExitError;
    }
}
