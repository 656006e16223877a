#include "passes/frame_uniforms.hpp"

#include <cmath>

namespace vs::passes {

glm::dmat4 cameraViewProjection(const scene::Camera& camera, double aspect) {
    const glm::dvec3 f = glm::normalize(camera.forward);
    const glm::dvec3 r = glm::normalize(glm::cross(f, camera.up));
    const glm::dvec3 u = glm::cross(r, f);
    const double tanHalf = std::tan(camera.yfov / 2.0);
    const double n = camera.znear;
    const double fa = camera.zfar;
    // Rows of clip = M * (p - eye): x right, y down (Vulkan), depth 0 at znear, 1 at zfar.
    glm::dmat4 m(0.0);
    const glm::dvec3 rx = r / (tanHalf * aspect);
    const glm::dvec3 ry = -u / tanHalf;
    const double a = fa / (fa - n);
    const double b = -fa * n / (fa - n);
    for (int c = 0; c < 3; ++c) {
        m[c][0] = rx[c];
        m[c][1] = ry[c];
        m[c][2] = a * f[c];
        m[c][3] = f[c];
    }
    m[3][2] = b;
    glm::dmat4 translate(1.0);
    translate[3] = glm::dvec4(-camera.position, 1.0);
    return m * translate;
}

FrameUniforms makeFrameUniforms(const scene::Scene& scene, const scene::LightProjection& light,
                                uint32_t width, uint32_t height, uint32_t shadowSize,
                                uint32_t marchSteps) {
    const scene::Camera& camera = scene.camera;
    const double aspect = double(width) / double(height);
    const glm::dvec3 forward = glm::normalize(camera.forward);
    const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::dvec3 up = glm::cross(right, forward);

    FrameUniforms u{};
    u.cameraViewProjection = glm::mat4(cameraViewProjection(camera, aspect));
    u.cameraPosition = glm::vec4(glm::vec3(camera.position), float(camera.zfar));
    u.cameraForward = glm::vec4(glm::vec3(forward), float(std::tan(camera.yfov / 2.0)));
    u.cameraRight = glm::vec4(glm::vec3(right), float(aspect));
    u.cameraUp = glm::vec4(glm::vec3(up), float(camera.znear));
    u.imageSize = glm::vec4(float(width), float(height), 1.0f / float(width), 1.0f / float(height));

    const scene::Light& l = scene.light;
    const float type = l.type == scene::LightType::Point  ? 0.0f
                       : l.type == scene::LightType::Spot ? 1.0f
                                                          : 2.0f;
    u.lightPosition = glm::vec4(glm::vec3(l.position), type);
    u.lightForward = glm::vec4(glm::vec3(light.forward), float(std::cos(l.outerConeAngle)));
    u.lightRight = glm::vec4(glm::vec3(light.right), float(std::cos(l.innerConeAngle)));
    u.lightUp = glm::vec4(glm::vec3(light.up), float(light.tanHalf));
    u.lightIntensity = glm::vec4(glm::vec3(l.intensity), l.texture ? 1.0f : 0.0f);
    u.shadowParams = glm::vec4(float(shadowSize), float(light.depthRange), float(light.radius),
                               float(scene::kShadowRelativeBias));
    u.shadowOrigin =
        glm::vec4(glm::vec3(light.origin), float(scene::kShadowAbsoluteBias * light.depthRange));
    const scene::Medium medium = scene.medium.value_or(scene::Medium{});
    u.sigmaS = glm::vec4(glm::vec3(medium.sigmaS), float(medium.g));
    u.sigmaT = glm::vec4(glm::vec3(medium.sigmaT()), float(marchSteps));
    return u;
}

}  // namespace vs::passes
