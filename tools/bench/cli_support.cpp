#include "cli_support.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <string_view>

#include "core/error.hpp"

namespace vs::bench {

namespace {

uint32_t parseSide(std::string_view text, const std::string& flag, const std::string& whole) {
    uint32_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size() || value == 0) {
        fail("{} {}: expected WIDTHxHEIGHT, e.g. 512x512", flag, whole);
    }
    return value;
}

}  // namespace

std::string shippedSceneList() {
    std::string out;
    for (const char* name : kShippedScenes) {
        out += (out.empty() ? "" : ", ") + std::string(name);
    }
    return out;
}

bool isShippedScene(const std::string& name) {
    return std::find(kShippedScenes.begin(), kShippedScenes.end(), name) != kShippedScenes.end();
}

Size parseSize(const std::string& text, const std::string& flag) {
    const size_t x = text.find('x');
    if (x == std::string::npos) {
        fail("{} {}: expected WIDTHxHEIGHT, e.g. 512x512", flag, text);
    }
    const std::string_view view = text;
    return {parseSide(view.substr(0, x), flag, text), parseSide(view.substr(x + 1), flag, text)};
}

double loadAverage() {
    std::ifstream file("/proc/loadavg");
    double load = -1.0;
    return file >> load ? load : -1.0;
}

std::string commandLine(int argc, char** argv) {
    std::string out;
    for (int i = 0; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool quote = arg.empty() || arg.find_first_of(" \t'\"$") != std::string::npos;
        out += (i > 0 ? " " : "") + (quote ? "'" + arg + "'" : arg);
    }
    return out;
}

}  // namespace vs::bench
