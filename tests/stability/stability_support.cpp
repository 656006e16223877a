#include "stability/stability_support.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "scene/scene_validation.hpp"
#include "support/shipped_scenes.hpp"
#include "support/test_scenes.hpp"

namespace vs::test::stability {

glm::dvec3 towardsLight(const scene::Scene& scene) {
    if (scene.light.type == scene::LightType::Directional) {
        return -glm::normalize(scene.light.direction);
    }
    return glm::normalize(scene.light.position - scene.camera.position);
}

glm::dvec3 cameraRight(const scene::Camera& camera) {
    return glm::normalize(glm::cross(camera.forward, camera.up));
}

void aimDirectionAt(scene::Camera& camera, const glm::dvec3& dirIn, double ndcX, double ndcY,
                    double aspect) {
    // The frame that looks straight along dir, with the camera's up made orthogonal to it.
    const glm::dvec3 f0 = glm::normalize(dirIn);
    glm::dvec3 u0 = camera.up - glm::dot(camera.up, f0) * f0;
    if (glm::length(u0) < 1e-6) {
        u0 = camera.forward - glm::dot(camera.forward, f0) * f0;
    }
    u0 = glm::normalize(u0);
    const glm::dvec3 r0 = glm::cross(f0, u0);
    // In the new camera frame (right, up, forward) dir must have the coordinates q. With
    // [r u f] = [r0 u0 f0] Q, dir's new coordinates are Q^T e3; take Q^T the smallest rotation
    // from e3 to q.
    const double tanY = std::tan(0.5 * camera.yfov);
    const glm::dvec3 q = glm::normalize(glm::dvec3(ndcX * tanY * aspect, ndcY * tanY, 1.0));
    const glm::dvec3 e3(0, 0, 1);
    glm::dmat3 qt(1.0);
    const glm::dvec3 axis = glm::cross(e3, q);
    if (glm::length(axis) > 1e-15) {
        const double angle = std::atan2(glm::length(axis), glm::dot(e3, q));
        qt = glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, glm::normalize(axis)));
    }
    const glm::dmat3 basis(r0, u0, f0);
    const glm::dmat3 rotation = glm::transpose(qt);
    camera.forward = glm::normalize(basis * rotation[2]);
    camera.up = glm::normalize(basis * rotation[1]);
    camera.up = glm::normalize(camera.up - glm::dot(camera.up, camera.forward) * camera.forward);
}

void aimEpipoleAt(scene::Scene& scene, double ndcX, double ndcY, double aspect) {
    aimDirectionAt(scene.camera, towardsLight(scene), ndcX, ndcY, aspect);
    scene::validateScene(scene);
}

void aimAntiEpipoleAt(scene::Scene& scene, double ndcX, double ndcY, double aspect) {
    aimDirectionAt(scene.camera, -towardsLight(scene), ndcX, ndcY, aspect);
    scene::validateScene(scene);
}

scene::Scene eyeAroundSpotAxis(scene::Scene s, double distance, double angle) {
    const glm::dvec3 axis = s.light.direction;
    const glm::dvec3 side = glm::normalize(glm::dvec3(0, 1, 0) - axis.y * axis);
    s.camera.position =
        s.light.position + distance * (std::cos(angle) * axis + std::sin(angle) * side);
    const glm::dvec3 forward = glm::normalize(s.light.position - s.camera.position);
    s.camera.up = glm::normalize(side - glm::dot(side, forward) * forward);
    s.camera.forward = forward;
    scene::validateScene(s);
    return s;
}

void scaleScene(scene::Scene& scene, double k) {
    for (scene::Vertex& v : scene.vertices) {
        v.position = glm::vec3(glm::dvec3(v.position) * k);
    }
    updateBounds(scene);
    scene.camera.position *= k;
    scene.camera.znear *= k;
    scene.camera.zfar *= k;
    scene.light.position *= k;
    if (scene.medium) {
        scene.medium->sigmaS /= k;
        scene.medium->sigmaA /= k;
    }
    scene::validateScene(scene);
}

double radianceScale(const scene::Scene& scene, double k) {
    return scene.light.type == scene::LightType::Directional ? 1.0 : 1.0 / (k * k);
}

void setOpticalDepth(scene::Scene& scene, double opticalDepth, double length, double albedo) {
    const double g = scene.medium ? scene.medium->g : 0.0;
    const double sigmaT = opticalDepth / length;
    scene.medium =
        scene::Medium{glm::dvec3(albedo * sigmaT), glm::dvec3((1.0 - albedo) * sigmaT), g};
    scene::validateScene(scene);
}

double lightDistance(const scene::Scene& scene) {
    return glm::length(scene.light.position - scene.camera.position);
}

render::RenderSettings settingsFor(render::Method method, uint32_t width, uint32_t height,
                                   render::Aov aov, fg::PassForm path) {
    render::RenderSettings s;
    s.width = width;
    s.height = height;
    s.method = method;
    s.aov = aov;
    s.path = path;
    // Every pass the scene could need: a hard case must stay finite in the passes themselves
    // (sigma_s = 0, sigma_t = 0 run the scattering passes, as a host's frame does), not be
    // skipped by the effect culling (tests/gpu/effect_culling_test.cpp tests that).
    s.cullEffects = false;
    return s;
}

FloatImage scaled(const FloatImage& image, double factor) {
    FloatImage out = image;
    for (float& v : out.data) {
        v = static_cast<float>(double(v) * factor);
    }
    return out;
}

double frameChange(const FloatImage& a, const FloatImage& b) {
    double diff = 0.0, sum = 0.0;
    for (size_t i = 0; i < a.data.size(); ++i) {
        diff += std::abs(double(b.data[i]) - double(a.data[i]));
        sum += std::abs(double(a.data[i]));
    }
    return sum > 0.0 ? diff / sum : (diff > 0.0 ? HUGE_VAL : 0.0);
}

scene::Scene denseGrateScene(scene::LightType type, int bars, double barWidth) {
    scene::Scene s = occluderScene(type);
    s.source = "denseGrateScene";
    s.camera.position = {1.6, 0.5, -1.4};
    aimCamera(s.camera, glm::dvec3(-0.3, 0.0, -0.6) - s.camera.position);
    s.vertices.clear();
    s.indices.clear();
    const auto quad = [&s](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        addQuadFacingZ(s, a, b, c, d);
    };
    const double span = (2.0 * bars - 1.0) * barWidth;
    const auto half = static_cast<float>(0.5 * span);
    for (int bar = 0; bar < bars; ++bar) {
        const auto x0 = static_cast<float>(-0.5 * span + 2.0 * bar * barWidth);
        const auto x1 = static_cast<float>(x0 + barWidth);
        quad({x0, -half, 0}, {x1, -half, 0}, {x1, half, 0}, {x0, half, 0});
    }
    quad({-6, -6, -3}, {6, -6, -3}, {6, 6, -3}, {-6, 6, -3});
    s.draws = {{0, static_cast<uint32_t>(s.indices.size()), 0}};
    updateBounds(s);
    scene::validateScene(s);
    return s;
}

void sweepSize(uint32_t& width, uint32_t& height, uint32_t defaultWidth, uint32_t defaultHeight) {
    width = defaultWidth;
    height = defaultHeight;
    if (const char* env = std::getenv("VOLSHADOW_SWEEP_SIZE")) {
        unsigned w = 0, h = 0;
        char tail = 0;
        if (std::sscanf(env, "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0) {
            fail("VOLSHADOW_SWEEP_SIZE '{}' is not WxH", env);
        }
        width = w;
        height = h;
    }
}

}  // namespace vs::test::stability
