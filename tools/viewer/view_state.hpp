#pragma once
// Everything the viewer's user (or a script) can change, and which parts of a frame a change
// makes stale: the camera only the view-dependent passes, the light's placement the shadow
// map, a setting the frame graph.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "volshadow/settings.hpp"

namespace vs::viewer {

/// What the window shows: the host's composite, one of volshadow's two outputs, or the
/// false-colour view of how min-max computed each pixel.
enum class DisplayAov { Final, Scatter, Transmittance, Status };

const char* toString(DisplayAov aov);
/// The AOV named "final", "scatter", "transmittance" or "status"; nullopt for another name.
std::optional<DisplayAov> displayAovNamed(const std::string& name);

struct ViewState {
    scene::Camera camera;
    scene::Light light;
    std::optional<scene::Medium> medium;
    volshadow::Settings settings;
    DisplayAov aov = DisplayAov::Final;
    float exposure = 1.0f;
    uint32_t shadowSize = 1024;  ///< side of the shadow map (each cube face for a point light)
    bool overlay = true;         ///< the Dear ImGui panel
};

/// Which parts of the frame a change between two states makes stale.
struct Changes {
    bool camera = false;
    bool lightPlacement = false;  ///< position, direction, cone, type: the shadow map
    bool lightIntensity = false;
    bool medium = false;
    bool settings = false;  ///< method, path, AOV, exposure, method settings, map size
    bool any() const { return camera || lightPlacement || lightIntensity || medium || settings; }
    /// The names of what changed ("camera", "light", ...), for the timings file.
    std::vector<std::string> names() const;
};

Changes changesBetween(const ViewState& before, const ViewState& after);

/// A medium for a scene that has none, scaled to its size so that a ray across the bounding
/// sphere loses about a third of its light: the fog the user then tunes.
scene::Medium defaultFog(const scene::Scene& scene);

}  // namespace vs::viewer
