#include "viewer/panel.hpp"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace vs::viewer {

namespace {

bool editVector(const char* label, glm::dvec3& value, float speed, float lo = 0.0f,
                float hi = 0.0f) {
    float v[3] = {float(value.x), float(value.y), float(value.z)};
    if (!ImGui::DragFloat3(label, v, speed, lo, hi, "%.4g")) {
        return false;
    }
    value = glm::dvec3(v[0], v[1], v[2]);
    return true;
}

template <typename T>
bool editUnsigned(const char* label, T& value, uint32_t lo, uint32_t hi) {
    uint32_t v = value;
    if (!ImGui::SliderScalar(label, ImGuiDataType_U32, &v, &lo, &hi, "%u",
                             ImGuiSliderFlags_Logarithmic)) {
        return false;
    }
    value = v;
    return true;
}

bool editDouble(const char* label, double& value, float lo, float hi, bool logarithmic = false) {
    float v = float(value);
    if (!ImGui::SliderFloat(label, &v, lo, hi, "%.4g",
                            logarithmic ? ImGuiSliderFlags_Logarithmic : 0)) {
        return false;
    }
    value = v;
    return true;
}

void timings(const FrameLog& log, const std::string& device) {
    ImGui::Text("%s", device.c_str());
    const std::vector<FrameEntry>& entries = log.entries();
    if (entries.empty()) {
        return;
    }
    const FrameEntry& last = entries.back();
    // The frame rate over the last second's frames (at most 60).
    double interval = 0.0;
    size_t counted = 0;
    for (auto it = entries.rbegin(); it != entries.rend() && counted < 60; ++it, ++counted) {
        interval += it->intervalMs;
    }
    const double fps = interval > 0.0 ? 1000.0 * double(counted) / interval : 0.0;
    ImGui::Text("%ux%u, %.1f fps, CPU %.2f ms a frame", last.width, last.height, fps, last.cpuMs);
    ImGui::Text("  Volumetrics::update %.2f, plan/graph/record %.2f", last.report.updateMs,
                last.report.graphMs);
    const FrameReport& r = last.report;
    ImGui::Text("shadow map %s, volshadow's copy %s,", r.shadowRendered ? "drawn" : "kept",
                r.shadowResampled ? "resampled" : "kept");
    ImGui::Text("SVD tables %s%s, frame graph %s", r.tablesRecomputed ? "recomputed" : "kept",
                r.tablesUploaded ? " and uploaded" : "", r.graphRebuilt ? "rebuilt" : "kept");
    if (r.svdTerms > 0) {
        ImGui::Text("SVD: %u terms, residual %.3g", r.svdTerms, r.svdResidual);
    }
    const FrameEntry* timed = log.latestComplete();
    if (timed == nullptr) {
        return;
    }
    ImGui::Text("GPU %.2f ms (frame %llu), the passes that ran:", timed->gpuMs(),
                static_cast<unsigned long long>(timed->frame));
    const float rows = float(std::min<size_t>(timed->gpu.size(), 9));
    if (ImGui::BeginTable("passes", 2, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY,
                          ImVec2(0, rows * ImGui::GetTextLineHeightWithSpacing()))) {
        for (const vk::PassTime& pass : timed->gpu) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(pass.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.3f ms", pass.ms);
        }
        ImGui::EndTable();
    }
}

void cameraControls(ViewState& state, CameraControl& camera) {
    int mode = camera.mode == CameraMode::Orbit ? 0 : 1;
    if (ImGui::Combo("mode (Tab)", &mode, "orbit\0fly\0\0")) {
        camera.mode = mode == 0 ? CameraMode::Orbit : CameraMode::Fly;
    }
    if (ImGui::Button("reset (R)")) {
        camera.reset();
        state.camera = camera.camera();
    }
    const glm::dvec3 p = state.camera.position;
    ImGui::Text("at %.3g, %.3g, %.3g", p.x, p.y, p.z);
    scene::Camera placed = state.camera;
    if (editDouble("yfov", placed.yfov, 0.1f, 2.5f)) {
        camera.place(placed);
        state.camera = camera.camera();
    }
}

void lightControls(scene::Light& light) {
    if (light.type != scene::LightType::Directional) {
        editVector("position", light.position, 0.05f);
    }
    if (light.type != scene::LightType::Point) {
        glm::dvec3 d = light.direction;
        if (editVector("direction (L+drag)", d, 0.01f) && glm::length(d) > 1e-6) {
            light.direction = glm::normalize(d);
            light.up =
                glm::normalize(light.up - glm::dot(light.up, light.direction) * light.direction);
        }
    }
    editVector("intensity (L+scroll)", light.intensity, 0.05f, 0.0f, 1e9f);
    if (light.type == scene::LightType::Spot) {
        float outer = float(light.outerConeAngle);
        float inner = float(light.innerConeAngle);
        if (ImGui::SliderAngle("outer cone", &outer, 1.0f, 85.0f)) {
            light.outerConeAngle = outer;
            light.innerConeAngle = std::min(light.innerConeAngle, light.outerConeAngle);
        }
        if (ImGui::SliderAngle("inner cone", &inner, 0.0f, float(outer * 180.0 / M_PI))) {
            light.innerConeAngle = inner;
        }
    }
}

void mediumControls(std::optional<scene::Medium>& medium, const scene::Medium& fallback) {
    bool on = medium.has_value();
    if (ImGui::Checkbox("medium", &on)) {
        medium = on ? std::optional(fallback) : std::nullopt;
    }
    if (!medium) {
        return;
    }
    editVector("sigma_s", medium->sigmaS, 0.001f, 0.0f, 1e6f);
    editVector("sigma_a", medium->sigmaA, 0.001f, 0.0f, 1e6f);
    editDouble("g", medium->g, -0.95f, 0.95f);
}

void methodControls(ViewState& state) {
    volshadow::Settings& s = state.settings;
    int method = s.method == volshadow::Method::Minmax ? 1 : 0;
    if (ImGui::Combo("method (M)", &method, "raymarch\0minmax\0\0")) {
        s.method = method == 1 ? volshadow::Method::Minmax : volshadow::Method::Raymarch;
    }
    int path = s.path == volshadow::PassForm::Compute ? 1 : 0;
    if (ImGui::Combo("path (P)", &path, "fragment\0compute\0\0")) {
        s.path = path == 1 ? volshadow::PassForm::Compute : volshadow::PassForm::Fragment;
    }
    if (s.method == volshadow::Method::Minmax && s.path == volshadow::PassForm::Compute) {
        ImGui::TextDisabled("min-max has fragment passes only: the path sets the rest");
    }
    int aov = static_cast<int>(state.aov);
    if (ImGui::Combo("AOV (V)", &aov, "final\0scatter\0transmittance\0status (min-max)\0\0")) {
        state.aov = static_cast<DisplayAov>(aov);
    }
    if (state.aov == DisplayAov::Status) {
        ImGui::TextColored(ImVec4(0.1f, 0.8f, 0.2f, 1), "traversed");
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1, 0.1f, 0.1f, 1), "bound hit");
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(0.15f, 0.3f, 1, 1), "ray-marched");
    }
    ImGui::SliderFloat("exposure", &state.exposure, 0.05f, 20.0f, "%.3g",
                       ImGuiSliderFlags_Logarithmic);
    editUnsigned("shadow map", state.shadowSize, 16, 4096);
    if (ImGui::TreeNode("ray march")) {
        editUnsigned("steps", s.raymarch.steps, 1, 4096);
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("min-max")) {
        volshadow::MinmaxSettings& m = s.minmax;
        editUnsigned("slices", m.slices, 1, 4096);
        editUnsigned("columns", m.columns, 1, volshadow::kMaxColumns);
        editUnsigned("directional columns (0: columns)", m.directionalColumns, 0,
                     volshadow::kMaxColumns);
        editDouble("outer column ratio", m.outerColumnRatio, 1.0f, 64.0f);
        editUnsigned("terms (0: auto)", m.terms, 0, volshadow::kMaxTerms);
        editDouble("error target", m.errorTarget, 1e-6f, 0.5f, true);
        editUnsigned("at most (auto)", m.automaticTermsCap, 1, volshadow::kMaxTerms);
        if (editUnsigned("SVD grid (0: auto)", m.gridBeta, 0, 512)) {
            m.gridGamma = m.gridBeta;
        }
        editUnsigned("beta table", m.betaTableSize, 2, 4096);
        editDouble("epipole angle", m.epipoleAngle, 0.0f, 0.5f);
        editDouble("min ray span", m.minRaySpan, 0.0f, 1.0f);
        editDouble("tail cells", m.tailCells, 0.0f, 8.0f);
        editUnsigned("max iterations", m.maxIterations, 1, 16384);
        editUnsigned("fallback steps", m.fallbackSteps, 1, 4096);
        editDouble("sample spacing (0: off)", m.sampleSpacing, 0.0f, 64.0f);
        editDouble("sample depth tolerance", m.sampleDepthTolerance, 0.0f, 0.5f);
        ImGui::TreePop();
    }
}

}  // namespace

PanelActions drawPanel(ViewState& state, CameraControl& camera, const scene::Medium& startMedium,
                       const FrameLog& log, const std::string& device, const std::string& error,
                       const std::string& lastSaved) {
    PanelActions actions;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(400, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("volshadow (H hides)");
    timings(log, device);
    if (!error.empty()) {
        ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "refused: %s", error.c_str());
    }
    if (ImGui::Button("save frame (F12)")) {
        actions.saveFrame = true;
    }
    if (!lastSaved.empty()) {
        ImGui::SameLine();
        ImGui::TextUnformatted(lastSaved.c_str());
    }
    if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        cameraControls(state, camera);
    }
    if (ImGui::CollapsingHeader("light")) {
        lightControls(state.light);
    }
    if (ImGui::CollapsingHeader("medium", ImGuiTreeNodeFlags_DefaultOpen)) {
        mediumControls(state.medium, startMedium);
    }
    if (ImGui::CollapsingHeader("method and settings", ImGuiTreeNodeFlags_DefaultOpen)) {
        methodControls(state);
    }
    if (ImGui::Button("quit (Esc)")) {
        actions.quit = true;
    }
    ImGui::End();
    return actions;
}

}  // namespace vs::viewer
