#include "viewer/script.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace vs::viewer {

namespace {

using nlohmann::json;

// Most frames a script may ask for: a long video at 60 fps is a few thousand.
constexpr uint32_t kMaxFrames = 100000;
constexpr uint32_t kMaxSide = 4096;

struct NumberField {
    const char* group;  ///< "camera", "light", "medium"
    const char* name;   ///< "position"
    size_t count;       ///< 3 for a vector, 1 for a number
};
constexpr NumberField kNumberFields[] = {
    {"camera", "position", 3},  {"camera", "target", 3},    {"camera", "yfov", 1},
    {"light", "position", 3},   {"light", "direction", 3},  {"light", "intensity", 3},
    {"light", "spot_inner", 1}, {"light", "spot_outer", 1}, {"medium", "sigma_s", 3},
    {"medium", "sigma_a", 3},   {"medium", "g", 1},
};

const std::set<std::string> kWordFields{"method", "path", "aov"};

std::optional<glm::dvec3> vec3(const std::optional<std::vector<double>>& v) {
    if (!v) {
        return std::nullopt;
    }
    return glm::dvec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<double> scalar(const std::optional<std::vector<double>>& v) {
    if (!v) {
        return std::nullopt;
    }
    return (*v)[0];
}

}  // namespace

Script Script::load(const std::string& path) {
    std::ifstream in(path);
    if (!in) {
        fail("--script {}: cannot read the file", path);
    }
    std::stringstream text;
    text << in.rdbuf();
    return parse(text.str(), path);
}

Script Script::parse(const std::string& text, const std::string& source) {
    Script script;
    script.source_ = source;
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        fail("{}: not JSON: {}", source, e.what());
    }
    const auto bad = [&source](const std::string& field, const std::string& problem) {
        fail("{}: {}: {}", source, field, problem);
    };
    if (!root.is_object()) {
        bad("(top level)", "must be an object with \"frames\" and \"keys\"");
    }
    for (const auto& [name, value] : root.items()) {
        if (name != "frames" && name != "keys") {
            bad(name, "unknown field (a script has \"frames\" and \"keys\")");
        }
    }
    if (!root.contains("frames") || !root["frames"].is_number_unsigned() ||
        root["frames"].get<uint64_t>() < 1 || root["frames"].get<uint64_t>() > kMaxFrames) {
        bad("frames", fmt::format("must be a whole number from 1 to {}", kMaxFrames));
    }
    script.frames_ = root["frames"].get<uint32_t>();
    if (!root.contains("keys") || !root["keys"].is_array() || root["keys"].empty()) {
        bad("keys", "must be a non-empty array of key frames");
    }
    for (size_t i = 0; i < root["keys"].size(); ++i) {
        const json& k = root["keys"][i];
        const std::string at = fmt::format("keys[{}]", i);
        if (!k.is_object()) {
            bad(at, "must be an object");
        }
        Key key;
        if (!k.contains("frame") || !k["frame"].is_number_unsigned() ||
            k["frame"].get<uint64_t>() >= script.frames_) {
            bad(at + ".frame",
                fmt::format("must be a frame number from 0 to {}", script.frames_ - 1));
        }
        key.frame = k["frame"].get<uint32_t>();
        if (!script.keys_.empty() && key.frame <= script.keys_.back().frame) {
            bad(at + ".frame", "key frames must come in increasing frame order");
        }
        for (const auto& [name, value] : k.items()) {
            const std::string field = at + "." + name;
            if (name == "frame") {
                continue;
            }
            if (name == "camera" || name == "light" || name == "medium") {
                if (!value.is_object()) {
                    bad(field, "must be an object");
                }
                for (const auto& [member, number] : value.items()) {
                    const std::string inner = field + "." + member;
                    const auto known = std::find_if(
                        std::begin(kNumberFields), std::end(kNumberFields),
                        [&](const NumberField& f) { return name == f.group && member == f.name; });
                    if (known == std::end(kNumberFields)) {
                        bad(inner, "unknown field");
                    }
                    std::vector<double> values;
                    if (known->count == 1 && number.is_number()) {
                        values.push_back(number.get<double>());
                    } else if (known->count == 3 && number.is_array() && number.size() == 3 &&
                               std::all_of(number.begin(), number.end(),
                                           [](const json& x) { return x.is_number(); })) {
                        for (const json& x : number) {
                            values.push_back(x.get<double>());
                        }
                    } else {
                        bad(inner, known->count == 1 ? "must be a number" : "must be 3 numbers");
                    }
                    key.numbers[name + "." + member] = values;
                }
            } else if (name == "size") {
                if (!value.is_array() || value.size() != 2 || !value[0].is_number_unsigned() ||
                    !value[1].is_number_unsigned() || value[0].get<uint64_t>() < 1 ||
                    value[1].get<uint64_t>() < 1 || value[0].get<uint64_t>() > kMaxSide ||
                    value[1].get<uint64_t>() > kMaxSide) {
                    bad(field, fmt::format("must be [width, height], each 1 to {}", kMaxSide));
                }
                key.width = value[0].get<uint32_t>();
                key.height = value[1].get<uint32_t>();
            } else if (name == "overlay") {
                if (!value.is_boolean()) {
                    bad(field, "must be true or false");
                }
                key.overlay = value.get<bool>();
            } else if (kWordFields.count(name) != 0) {
                if (!value.is_string()) {
                    bad(field, "must be a string");
                }
                const std::string word = value.get<std::string>();
                const bool known = name == "method" ? word == "raymarch" || word == "minmax"
                                   : name == "path" ? word == "fragment" || word == "compute"
                                                    : displayAovNamed(word).has_value();
                if (!known) {
                    bad(field,
                        fmt::format("\"{}\" is not one of {}", word,
                                    name == "method" ? "raymarch, minmax"
                                    : name == "path" ? "fragment, compute"
                                                     : "final, scatter, transmittance, status"));
                }
                key.words[name] = word;
            } else {
                bad(field, "unknown field");
            }
        }
        script.keys_.push_back(std::move(key));
    }
    return script;
}

std::optional<std::vector<double>> Script::number(const std::string& field, uint32_t frame) const {
    const Key* before = nullptr;
    const Key* after = nullptr;
    for (const Key& key : keys_) {
        if (key.numbers.count(field) == 0) {
            continue;
        }
        if (key.frame <= frame) {
            before = &key;
        } else if (after == nullptr) {
            after = &key;
        }
    }
    if (before == nullptr && after == nullptr) {
        return std::nullopt;
    }
    if (before == nullptr || after == nullptr) {
        return (before != nullptr ? before : after)->numbers.at(field);
    }
    const double t = double(frame - before->frame) / double(after->frame - before->frame);
    const std::vector<double>& a = before->numbers.at(field);
    const std::vector<double>& b = after->numbers.at(field);
    std::vector<double> out(a.size());
    for (size_t i = 0; i < a.size(); ++i) {
        // At a key frame (t = 0) the value is the key's exactly, as a flag would give it.
        out[i] = t == 0.0 ? a[i] : a[i] + t * (b[i] - a[i]);
    }
    return out;
}

template <typename T>
std::optional<T> Script::held(uint32_t frame, std::optional<T> Key::*member) const {
    std::optional<T> value;
    for (const Key& key : keys_) {
        if (key.frame <= frame && (key.*member).has_value()) {
            value = key.*member;
        }
    }
    return value;
}

std::optional<std::string> Script::word(const std::string& field, uint32_t frame) const {
    std::optional<std::string> value;
    for (const Key& key : keys_) {
        if (key.frame <= frame && key.words.count(field) != 0) {
            value = key.words.at(field);
        }
    }
    return value;
}

ScriptFrame Script::at(uint32_t frame) const {
    ScriptFrame f;
    scene::SceneOverrides& o = f.overrides;
    o.cameraPosition = vec3(number("camera.position", frame));
    o.cameraTarget = vec3(number("camera.target", frame));
    o.yfov = scalar(number("camera.yfov", frame));
    o.lightPosition = vec3(number("light.position", frame));
    o.lightDirection = vec3(number("light.direction", frame));
    o.lightIntensity = vec3(number("light.intensity", frame));
    o.spotInner = scalar(number("light.spot_inner", frame));
    o.spotOuter = scalar(number("light.spot_outer", frame));
    o.sigmaS = vec3(number("medium.sigma_s", frame));
    o.sigmaA = vec3(number("medium.sigma_a", frame));
    o.g = scalar(number("medium.g", frame));
    f.width = held(frame, &Key::width);
    f.height = held(frame, &Key::height);
    f.overlay = held(frame, &Key::overlay);
    if (const auto m = word("method", frame)) {
        f.method = *m == "minmax" ? volshadow::Method::Minmax : volshadow::Method::Raymarch;
    }
    if (const auto p = word("path", frame)) {
        f.path = *p == "compute" ? volshadow::PassForm::Compute : volshadow::PassForm::Fragment;
    }
    if (const auto a = word("aov", frame)) {
        f.aov = displayAovNamed(*a);
    }
    return f;
}

}  // namespace vs::viewer

namespace vs::viewer {

ViewState scriptedState(const ScriptFrame& frame, const ViewState& base,
                        const scene::Scene& scene) {
    // The volume alone: the overrides touch camera, light and medium, never the geometry.
    scene::Scene volume;
    volume.source = scene.source;
    volume.bounds = scene.bounds;
    volume.camera = base.camera;
    volume.light = base.light;
    volume.medium = base.medium;
    scene::applyOverrides(volume, frame.overrides);
    ViewState state = base;
    state.camera = volume.camera;
    state.light = volume.light;
    state.medium = volume.medium;
    if (frame.overlay) {
        state.overlay = *frame.overlay;
    }
    if (frame.method) {
        state.settings.method = *frame.method;
    }
    if (frame.path) {
        state.settings.path = *frame.path;
    }
    if (frame.aov) {
        state.aov = *frame.aov;
    }
    return state;
}

}  // namespace vs::viewer
