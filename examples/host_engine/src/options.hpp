#pragma once
// The command line of host_engine: the flags it shares with `volshadow render` take the same
// values and defaults, so that one command line describes both pictures.

#include <cstdint>
#include <string>

#include "volshadow/settings.hpp"

namespace host {

enum class Way { Plan, Record, Both };

struct Options {
    std::string scene;
    std::string outputDir = ".";
    uint32_t width = 512;
    uint32_t height = 384;
    uint32_t shadowSize = 1024;
    uint32_t frames = 4;  ///< per way, two frame slots in flight
    Way way = Way::Both;
    bool validate = false;
    std::string device;
    volshadow::Settings settings;  ///< --method (raymarch by default), --steps
};

/// Throws host::Failure naming the flag and the problem; `help` is set for --help.
Options parseOptions(int argc, char** argv, bool& help);

extern const char* const kUsage;

}  // namespace host
