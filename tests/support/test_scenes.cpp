#include "support/test_scenes.hpp"

namespace vs::test {

void updateBounds(scene::Scene& scene) {
    scene.bounds = {};
    for (const scene::Vertex& v : scene.vertices) {
        const glm::dvec3 p(v.position);
        if (scene.bounds.empty) {
            scene.bounds = {p, p, false};
        }
        scene.bounds.min = glm::min(scene.bounds.min, p);
        scene.bounds.max = glm::max(scene.bounds.max, p);
    }
}

scene::Scene occluderScene(scene::LightType type, double side) {
    scene::Scene s;
    s.source = "occluderScene";
    s.camera.position = {2.5, 0.3, 1.2};
    aimCamera(s.camera, glm::dvec3(0, 0, 0.5) - s.camera.position);
    s.camera.yfov = 0.9;
    s.camera.znear = 0.05;
    s.camera.zfar = 12.0;

    s.light.type = type;
    s.light.position = {0, 0, 3};
    s.light.direction = {0, 0, -1};
    s.light.up = {0, 1, 0};
    s.light.intensity = type == scene::LightType::Directional ? glm::dvec3(1.5) : glm::dvec3(8.0);
    s.light.innerConeAngle = 0.3;
    s.light.outerConeAngle = 0.6;
    s.medium = scene::Medium{{0.2, 0.2, 0.2}, {0.05, 0.05, 0.05}, 0.3};

    const float h = static_cast<float>(side / 2);
    const glm::vec3 n(0, 0, 1);
    s.vertices = {{{-h, -h, 0}, n, {0, 1}},
                  {{h, -h, 0}, n, {1, 1}},
                  {{h, h, 0}, n, {1, 0}},
                  {{-h, h, 0}, n, {0, 0}}};
    s.indices = {0, 1, 2, 0, 2, 3};
    s.materials = {scene::Material{}};
    s.draws = {{0, 6, 0}};
    updateBounds(s);
    return s;
}

scene::Scene facingScene(scene::LightType type) {
    scene::Scene s = occluderScene(type);
    s.camera.position = {1.5, 0.3, -1.5};
    aimCamera(s.camera, glm::dvec3(0.0, 0.0, 1.5) - s.camera.position);
    return s;
}

scene::Scene overOccluderScene(scene::LightType type) {
    scene::Scene s = occluderScene(type);
    s.camera.position = {2.5, 0.3, 2.0};
    aimCamera(s.camera, {-1.0, 0.0, 0.0});
    return s;
}

scene::Scene grateScene(scene::LightType type, GrateView view) {
    scene::Scene s = occluderScene(type);
    s.source = "grateScene";
    s.light.position = {0, 0, 2};
    s.light.innerConeAngle = 0.4;
    s.light.outerConeAngle = 0.7;
    switch (view) {
        case GrateView::Across:
            s.camera.position = {3.2, 0.6, -0.8};
            s.camera.forward = glm::normalize(glm::dvec3(0, 0, -1.2) - s.camera.position);
            s.light.direction = glm::normalize(glm::dvec3(-0.2, 0.1, -1.0));
            break;
        case GrateView::Facing:
            s.camera.position = {1.8, 0.4, -2.2};
            s.camera.forward = glm::normalize(glm::dvec3(0, 0, 1) - s.camera.position);
            s.light.direction = glm::normalize(glm::dvec3(0.35, 0.1, -1.0));
            break;
        case GrateView::Away:
            s.camera.position = {0.6, 0.3, 1.2};
            s.camera.forward =
                glm::normalize(s.camera.position - s.light.position + glm::dvec3(0.1, 0.05, 0));
            s.light.direction = glm::normalize(glm::dvec3(0.4, 0.2, -1.0));
            break;
    }
    aimCamera(s.camera, s.camera.forward);
    s.vertices.clear();
    s.indices.clear();
    for (int bar = 0; bar < 6; ++bar) {
        const float x0 = -1.5f + 0.5f * float(bar);
        addQuadFacingZ(s, {x0, -1.5f, 0}, {x0 + 0.25f, -1.5f, 0}, {x0 + 0.25f, 1.5f, 0},
                       {x0, 1.5f, 0});
    }
    addQuadFacingZ(s, {-6, -6, -3}, {6, -6, -3}, {6, 6, -3}, {-6, 6, -3});
    s.draws = {{0, static_cast<uint32_t>(s.indices.size()), 0}};
    updateBounds(s);
    return s;
}

scene::Scene emptyScene() {
    scene::Scene s;
    s.source = "emptyScene";
    s.camera.position = {0, 0, 0};
    s.camera.forward = {0, 0, -1};
    s.camera.up = {0, 1, 0};
    s.camera.yfov = 0.8;
    s.camera.znear = 0.05;
    s.camera.zfar = 10.0;
    s.light.type = scene::LightType::Point;
    s.light.position = {0.3, 0.2, -4};
    s.light.intensity = glm::dvec3(5.0);
    s.medium = scene::Medium{{1e-3, 1e-3, 1e-3}, {0, 0, 0}, 0.0};
    return s;
}

void addQuadFacingZ(scene::Scene& scene, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const auto base = static_cast<uint32_t>(scene.vertices.size());
    const glm::vec3 n(0, 0, 1);
    scene.vertices.push_back({a, n, {0, 0}});
    scene.vertices.push_back({b, n, {1, 0}});
    scene.vertices.push_back({c, n, {1, 1}});
    scene.vertices.push_back({d, n, {0, 1}});
    for (const uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) {
        scene.indices.push_back(base + i);
    }
}

void aimCamera(scene::Camera& camera, glm::dvec3 forward) {
    camera.forward = glm::normalize(forward);
    const glm::dvec3 right = glm::normalize(glm::cross(camera.forward, glm::dvec3(0, 0, 1)));
    camera.up = glm::cross(right, camera.forward);
}

}  // namespace vs::test
