#include "viewer/view_state.hpp"

#include <cmath>

namespace vs::viewer {

namespace {

bool sameCamera(const scene::Camera& a, const scene::Camera& b) {
    return a.position == b.position && a.forward == b.forward && a.up == b.up && a.yfov == b.yfov &&
           a.znear == b.znear && a.zfar == b.zfar;
}

bool samePlacement(const scene::Light& a, const scene::Light& b) {
    return a.type == b.type && a.position == b.position && a.direction == b.direction &&
           a.up == b.up && a.innerConeAngle == b.innerConeAngle &&
           a.outerConeAngle == b.outerConeAngle;
}

bool sameMedium(const std::optional<scene::Medium>& a, const std::optional<scene::Medium>& b) {
    if (a.has_value() != b.has_value()) {
        return false;
    }
    return !a || (a->sigmaS == b->sigmaS && a->sigmaA == b->sigmaA && a->g == b->g);
}

bool sameSettings(const ViewState& a, const ViewState& b) {
    const volshadow::Settings& s = a.settings;
    const volshadow::Settings& t = b.settings;
    return s.method == t.method && s.path == t.path && s.passForms == t.passForms &&
           s.raymarch == t.raymarch && s.minmax == t.minmax && a.aov == b.aov &&
           a.exposure == b.exposure && a.shadowSize == b.shadowSize && a.overlay == b.overlay;
}

}  // namespace

const char* toString(DisplayAov aov) {
    switch (aov) {
        case DisplayAov::Final:
            return "final";
        case DisplayAov::Scatter:
            return "scatter";
        case DisplayAov::Transmittance:
            return "transmittance";
        case DisplayAov::Status:
            return "status";
    }
    return "?";
}

std::optional<DisplayAov> displayAovNamed(const std::string& name) {
    for (DisplayAov aov :
         {DisplayAov::Final, DisplayAov::Scatter, DisplayAov::Transmittance, DisplayAov::Status}) {
        if (name == toString(aov)) {
            return aov;
        }
    }
    return std::nullopt;
}

std::vector<std::string> Changes::names() const {
    std::vector<std::string> out;
    const std::pair<bool, const char*> parts[] = {{camera, "camera"},
                                                  {lightPlacement, "light placement"},
                                                  {lightIntensity, "light intensity"},
                                                  {medium, "medium"},
                                                  {settings, "settings"}};
    for (const auto& [changed, name] : parts) {
        if (changed) {
            out.emplace_back(name);
        }
    }
    return out;
}

Changes changesBetween(const ViewState& before, const ViewState& after) {
    Changes c;
    c.camera = !sameCamera(before.camera, after.camera);
    c.lightPlacement = !samePlacement(before.light, after.light);
    c.lightIntensity = before.light.intensity != after.light.intensity;
    c.medium = !sameMedium(before.medium, after.medium);
    c.settings = !sameSettings(before, after);
    return c;
}

scene::Medium defaultFog(const scene::Scene& scene) {
    const double radius = scene::boundingSphere(scene.bounds).radius;
    // Optical depth 0.4 over the sphere's diameter: exp(-0.4) = 0.67 of the light crosses it.
    const double sigmaT = 0.4 / (2.0 * radius);
    scene::Medium fog;
    fog.sigmaS = glm::dvec3(0.8 * sigmaT);
    fog.sigmaA = glm::dvec3(0.2 * sigmaT);
    fog.g = 0.3;
    return fog;
}

}  // namespace vs::viewer
