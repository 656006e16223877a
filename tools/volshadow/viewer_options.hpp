#pragma once
// The flags `volshadow view` and `volshadow render --script` share: the scene and its
// overrides (CommonOptions), turned into what the viewer runs.

#include <string>

#include "options.hpp"
#include "viewer/run_options.hpp"

namespace vs::cli {

/// Loads the scene, settles the starting view (a scene without a medium gets the viewer's
/// default fog, unless --no-medium), reads the script. Throws vs::Error naming the flag.
viewer::RunOptions viewerRunOptions(CommonOptions& common, const std::string& script,
                                    const std::string& framesOut, const std::string& timings,
                                    const std::string& command);

}  // namespace vs::cli
