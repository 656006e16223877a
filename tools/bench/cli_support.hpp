#pragma once
// What volshadow-bench's two commands (the equal-error bench and the sweep) share on the
// command line: the shipped scenes, image sizes, the run's conditions.

#include <array>
#include <string>

#include "bench.hpp"

namespace vs::bench {

inline constexpr int kExitOk = 0;
inline constexpr int kExitError = 1;
inline constexpr int kExitUsage = 2;

/// The shipped scenes (scenes/), in the order the reports list them.
inline constexpr std::array<const char*, 5> kShippedScenes = {"colonnade", "window_room",
                                                              "projector", "canopy", "unshadowed"};

/// "colonnade, window_room, ..." for messages.
std::string shippedSceneList();

/// Whether `name` ("colonnade") is a shipped scene.
bool isShippedScene(const std::string& name);

/// WIDTHxHEIGHT; throws vs::Error naming `flag`.
Size parseSize(const std::string& text, const std::string& flag);

/// The 1-minute load average from /proc/loadavg, or -1 where there is none.
double loadAverage();

/// The command line as typed, quoted where a shell would need it.
std::string commandLine(int argc, char** argv);

}  // namespace vs::bench
