#pragma once
// A scripted camera and light path (`volshadow view --script`, `volshadow render --script`):
//
//   {"frames": 48,
//    "keys": [{"frame": 0, "camera": {"position": [0, 2, 8], "target": [0, 1, 0]},
//              "light": {"position": [...], "direction": [...], "intensity": [...]},
//              "medium": {"sigma_s": [...], "sigma_a": [...], "g": 0.3},
//              "size": [640, 480], "overlay": false,
//              "method": "minmax", "path": "fragment", "aov": "final"},
//             {"frame": 47, "camera": {"position": [6, 2, 4], "target": [0, 1, 0]}}]}
//
// Numbers (positions, targets, intensities, the medium, yfov, spot cones) move linearly
// between the key frames that give them and hold before the first and after the last; the
// others (size, overlay, method, path, aov) hold from the key frame that sets them on. A
// field a script never names keeps the scene's value. Camera and light numbers reach the
// scene as `volshadow render`'s overrides do (--camera-position, --light-direction, ...), so
// a script frame renders exactly like the same flags given to `render`.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/overrides.hpp"
#include "viewer/view_state.hpp"
#include "volshadow/types.hpp"

namespace vs::viewer {

struct ScriptFrame {
    scene::SceneOverrides overrides;
    std::optional<uint32_t> width, height;
    std::optional<bool> overlay;
    std::optional<volshadow::Method> method;
    std::optional<volshadow::PassForm> path;
    std::optional<DisplayAov> aov;
};

class Script {
public:
    /// Reads and checks `path`; throws vs::Error naming the file and the field.
    static Script load(const std::string& path);
    static Script parse(const std::string& text, const std::string& source);

    uint32_t frames() const { return frames_; }
    /// What frame `frame` (0 .. frames() - 1) sets.
    ScriptFrame at(uint32_t frame) const;

private:
    struct Key {
        uint32_t frame = 0;
        std::map<std::string, std::vector<double>> numbers;  ///< "camera.position" -> x, y, z
        std::map<std::string, std::string> words;            ///< "method" -> "minmax"
        std::optional<uint32_t> width, height;
        std::optional<bool> overlay;
    };
    /// The value of number field `field` at `frame`, interpolated between the keys giving it.
    std::optional<std::vector<double>> number(const std::string& field, uint32_t frame) const;
    template <typename T>
    std::optional<T> held(uint32_t frame, std::optional<T> Key::*member) const;
    std::optional<std::string> word(const std::string& field, uint32_t frame) const;

    std::string source_;
    uint32_t frames_ = 0;
    std::vector<Key> keys_;  ///< in frame order
};

}  // namespace vs::viewer

namespace vs::viewer {

/// `base` with script frame `frame` applied: its overrides through scene::applyOverrides
/// (the same code `volshadow render`'s flags go through), its held words, its overlay.
/// Throws vs::Error naming the override a frame cannot apply. The size is the caller's.
ViewState scriptedState(const ScriptFrame& frame, const ViewState& base, const scene::Scene& scene);

}  // namespace vs::viewer
