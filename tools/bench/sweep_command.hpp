#pragma once
// `volshadow-bench sweep [SCENE...]`: the command line of the sweep (sweep.hpp).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace vs::bench {

struct SweepCommand {
    CLI::App* command = nullptr;
    /// Runs the parsed command; `commandLine` is recorded in the JSON. Returns the exit code.
    std::function<int(const std::string& commandLine)> run;
};

SweepCommand addSweepCommand(CLI::App& app);

}  // namespace vs::bench
