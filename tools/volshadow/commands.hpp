#pragma once
// The subcommands of the volshadow binary. Each registers its flags on the app and returns
// the function that runs it once the command line has been parsed.

#include <functional>

#include <CLI/CLI.hpp>

namespace vs::cli {

using RunFn = std::function<int()>;

RunFn addRenderCommand(CLI::App& app);
RunFn addGraphCommand(CLI::App& app);
RunFn addShadersCommand(CLI::App& app);
RunFn addCompareCommand(CLI::App& app);
RunFn addViewCommand(CLI::App& app);

/// Exit codes, documented in --help and docs/cli.md.
inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;  ///< bad input file or value, or a rendering failure
inline constexpr int kExitUsage = 2;  ///< the command line itself is malformed

}  // namespace vs::cli
