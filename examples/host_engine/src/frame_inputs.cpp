#include "frame_inputs.hpp"

#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

namespace host {

namespace {

volshadow::Mat4 toApi(const glm::dmat4& m) {
    const glm::mat4 f(m);
    volshadow::Mat4 out{};
    std::memcpy(out.data(), &f[0][0], sizeof(out));  // both column-major
    return out;
}

volshadow::Vec3 toApi(const glm::dvec3& v) {
    return {float(v.x), float(v.y), float(v.z)};
}

}  // namespace

FrameCamera frameCamera(const Scene& scene, double aspect, double yaw) {
    const glm::dmat4& toWorld = scene.camera.cameraToWorld;
    const glm::dvec3 position(toWorld[3]);
    const glm::dmat4 turn = glm::translate(glm::dmat4(1.0), position) *
                            glm::rotate(glm::dmat4(1.0), yaw, glm::dvec3(0, 1, 0)) *
                            glm::translate(glm::dmat4(1.0), -position);
    return {viewOf(turn * toWorld),
            reversedInfiniteProjection(scene.camera.yfov, aspect, scene.camera.znear)};
}

volshadow::FrameInputs frameInputs(const Scene& scene, const FrameCamera& camera,
                                   const ShadowViews& shadow, uint32_t width, uint32_t height,
                                   uint32_t shadowSize, const volshadow::Settings& settings) {
    volshadow::FrameInputs in;
    in.camera = {.view = toApi(camera.view),
                 .projection = toApi(camera.projection),
                 .zNear = float(scene.camera.znear),
                 .zFar = float(scene.camera.zfar)};
    // The pre-pass's depth, handed over in the layout the surface pass also reads it in.
    in.depth = {.kind = volshadow::DepthKind::HardwareDepth,
                .convention = volshadow::DepthConvention::Reversed,
                .format = kCameraDepthFormat,
                .width = width,
                .height = height,
                .layout = VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL};
    const Light& l = scene.light;
    in.light = {.type = l.kind == LightKind::Spot ? volshadow::LightType::Spot
                                                  : volshadow::LightType::Point,
                .position = toApi(l.position),
                .direction = toApi(l.direction),
                .up = toApi(l.up),
                .intensity = toApi(l.intensity),
                .innerConeAngle = float(l.innerConeAngle),
                .outerConeAngle = float(l.outerConeAngle)};
    in.shadowMap.present = true;
    in.shadowMap.format = kShadowFormat;
    in.shadowMap.size = shadowSize;
    in.shadowMap.convention = volshadow::DepthConvention::Standard;
    for (uint32_t k = 0; k < shadow.layers; ++k) {
        in.shadowMap.viewProjection[k] = toApi(shadow.viewProjection[k]);
    }
    in.shadowMap.layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    if (scene.medium) {
        in.medium = volshadow::MediumInput{toApi(scene.medium->sigmaS), toApi(scene.medium->sigmaA),
                                           float(scene.medium->g)};
    }
    // Every surface lies in this box: min-max spends its columns there (volshadow::BoundsInput).
    in.sceneBounds = volshadow::BoundsInput{toApi(scene.boundsMin), toApi(scene.boundsMax)};
    in.settings = settings;
    in.output = {.mode = volshadow::OutputMode::Images,
                 .format = kVolumetricsFormat,
                 .finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    return in;
}

}  // namespace host
