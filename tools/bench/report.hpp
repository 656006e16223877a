#pragma once
// The benchmark's results as a markdown report (what docs/results.md quotes) and as JSON.

#include <string>
#include <vector>

#include "bench.hpp"

namespace vs::bench {

struct RunInfo {
    std::string device;   ///< VkPhysicalDeviceProperties::deviceName
    std::string command;  ///< the command line, as typed
    /// 1-minute load average at the start and end of the run (negative: unknown). Lavapipe
    /// shares the CPUs with whatever else runs, so a busy machine slows every pass.
    double loadAtStart = -1.0;
    double loadAtEnd = -1.0;
    unsigned cpus = 0;
    BenchConfig config;
};

/// The summary table, then the min-max time of every pass per scene.
std::string markdownReport(const RunInfo& info, const std::vector<SceneResult>& results);

/// The same data, every trial of the step search and both methods' passes included.
std::string jsonReport(const RunInfo& info, const std::vector<SceneResult>& results);

}  // namespace vs::bench
