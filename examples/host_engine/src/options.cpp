#include "options.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>

#include "check.hpp"

namespace host {

const char* const kUsage =
    "usage: host_engine SCENE.gltf [--out DIR] [--size WxH] [--shadow-size N]\n"
    "                   [--method raymarch|minmax] [--steps N] [--frames N]\n"
    "                   [--way plan|record|both] [--validate] [--device NAME]\n"
    "Defaults as volshadow render's: 512x384, shadow map 1024, raymarch with 256 steps; 4\n"
    "frames per way, two in flight.\n"
    "Draws SCENE with the engine's own depth pre-pass, shadow map and surface pass, adds\n"
    "volshadow's volumetric passes through a host frame graph (plan) and/or record(), and\n"
    "writes DIR/<way>-scatter.exr, <way>-transmittance.exr and <way>-composite.png.\n"
    "--validate (or VOLSHADOW_VALIDATE=1): validation layer with synchronization validation;\n"
    "any message it reports makes the run fail.\n";

namespace {

uint32_t number(const std::string& flag, const std::string& text, uint32_t low, uint32_t high) {
    uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value < low || value > high) {
        fail(flag + " " + text + ": expected a whole number in [" + std::to_string(low) + ", " +
             std::to_string(high) + "]");
    }
    return value;
}

}  // namespace

Options parseOptions(int argc, char** argv, bool& help) {
    Options o;
    o.settings.method = volshadow::Method::Raymarch;
    o.settings.raymarch.steps = 256;
    help = false;
    const char* env = std::getenv("VOLSHADOW_VALIDATE");
    o.validate = env != nullptr && env[0] != '\0' && std::strcmp(env, "0") != 0;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                fail(arg + ": needs a value");
            }
            return argv[++i];
        };
        if (arg == "--help" || arg == "-h") {
            help = true;
            return o;
        } else if (arg == "--out") {
            o.outputDir = value();
        } else if (arg == "--size") {
            const std::string size = value();
            const size_t x = size.find('x');
            if (x == std::string::npos) {
                fail("--size " + size + ": expected WIDTHxHEIGHT, e.g. 128x96");
            }
            o.width = number("--size", size.substr(0, x), 1, 4096);
            o.height = number("--size", size.substr(x + 1), 1, 4096);
        } else if (arg == "--shadow-size") {
            o.shadowSize = number(arg, value(), 16, 4096);
        } else if (arg == "--steps") {
            o.settings.raymarch.steps = number(arg, value(), 1, 16384);
        } else if (arg == "--frames") {
            o.frames = number(arg, value(), 2, 1000);
        } else if (arg == "--method") {
            const std::string method = value();
            if (method != "raymarch" && method != "minmax") {
                fail("--method " + method + ": expected raymarch or minmax");
            }
            o.settings.method =
                method == "minmax" ? volshadow::Method::Minmax : volshadow::Method::Raymarch;
        } else if (arg == "--way") {
            const std::string way = value();
            if (way != "plan" && way != "record" && way != "both") {
                fail("--way " + way + ": expected plan, record or both");
            }
            o.way = way == "plan" ? Way::Plan : way == "record" ? Way::Record : Way::Both;
        } else if (arg == "--validate") {
            o.validate = true;
        } else if (arg == "--device") {
            o.device = value();
        } else if (!arg.empty() && arg[0] == '-') {
            fail(arg + ": unknown option");
        } else if (o.scene.empty()) {
            o.scene = arg;
        } else {
            fail(arg + ": a second scene (one is drawn per run)");
        }
    }
    if (o.scene.empty()) {
        fail("no scene given");
    }
    return o;
}

}  // namespace host
