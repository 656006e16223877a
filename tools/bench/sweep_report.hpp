#pragma once
// A sweep's results as CSV (one row a point: the columns tools/plots/pareto.py reads) and as
// JSON (the same points with every pass's GPU ms, and how the run was made).

#include <string>

#include "report.hpp"
#include "sweep.hpp"

namespace vs::bench {

struct SweepRunInfo {
    RunInfo run;  ///< device, command line, load, CPUs (its BenchConfig is not used)
    SweepConfig config;
    std::map<std::string, std::string> knobs;  ///< describeKnobs
};

/// Header line, then a line per point.
std::string sweepCsv(const SweepResult& result);

std::string sweepJson(const SweepRunInfo& info, const SweepResult& result);

}  // namespace vs::bench
