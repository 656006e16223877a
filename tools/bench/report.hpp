#pragma once
// The benchmark's results as a markdown report (what docs/results.md quotes) and as JSON.

#include <string>
#include <vector>

#include "bench.hpp"

namespace vs::bench {

struct RunInfo {
    std::string device;   ///< VkPhysicalDeviceProperties::deviceName
    std::string command;  ///< the command line, as typed
    BenchConfig config;
};

/// The summary table, then the min-max time of every pass per scene.
std::string markdownReport(const RunInfo& info, const std::vector<SceneResult>& results);

/// The same data, every trial of the step search and both methods' passes included.
std::string jsonReport(const RunInfo& info, const std::vector<SceneResult>& results);

}  // namespace vs::bench
