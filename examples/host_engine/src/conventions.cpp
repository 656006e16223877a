#include "conventions.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace host {

namespace {

// Standard-Z perspective in Vulkan clip space; `flipY` puts view +Y at the top row.
glm::dmat4 perspective(double yfov, double near, double far, bool flipY) {
    glm::dmat4 p = glm::perspectiveRH_ZO(yfov, 1.0, near, far);
    if (flipY) {
        p[1][1] = -p[1][1];
    }
    return p;
}

}  // namespace

glm::dmat4 viewOf(const glm::dmat4& cameraToWorld) {
    return glm::inverse(cameraToWorld);
}

glm::dmat4 reversedInfiniteProjection(double yfov, double aspect, double znear) {
    const double f = 1.0 / std::tan(yfov / 2.0);
    glm::dmat4 p(0.0);
    p[0][0] = f / aspect;
    p[1][1] = -f;  // Vulkan: clip y down
    p[2][3] = -1.0;
    p[3][2] = znear;  // depth = znear / -z_view: 1 at the near plane, 0 at infinity
    return p;
}

ShadowViews shadowViews(const Scene& scene) {
    const Light& light = scene.light;
    // The depth range covers the scene from the light; a hundredth of it is the near plane,
    // which keeps D16's steps well below the shadow comparison's slack over that range.
    double far = 0.0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner((i & 1) ? scene.boundsMax.x : scene.boundsMin.x,
                                (i & 2) ? scene.boundsMax.y : scene.boundsMin.y,
                                (i & 4) ? scene.boundsMax.z : scene.boundsMin.z);
        far = std::max(far, glm::length(corner - light.position));
    }
    far *= 1.01;
    const double near = far / 100.0;

    ShadowViews out;
    if (light.kind == LightKind::Spot) {
        const glm::dmat4 view =
            glm::lookAtRH(light.position, light.position + light.direction, light.up);
        out.viewProjection[0] = perspective(2.0 * light.outerConeAngle, near, far, true) * view;
        return out;
    }
    // Vulkan's cube faces +X, -X, +Y, -Y, +Z, -Z: looking along each axis with these ups and
    // no y flip, texel rows run the way the cube-face selection rule reads them.
    const std::array<std::pair<glm::dvec3, glm::dvec3>, 6> faces{{
        {{1, 0, 0}, {0, -1, 0}},
        {{-1, 0, 0}, {0, -1, 0}},
        {{0, 1, 0}, {0, 0, 1}},
        {{0, -1, 0}, {0, 0, -1}},
        {{0, 0, 1}, {0, -1, 0}},
        {{0, 0, -1}, {0, -1, 0}},
    }};
    out.layers = 6;
    const double quarterTurn = 2.0 * std::atan(1.0);
    for (size_t k = 0; k < 6; ++k) {
        const glm::dmat4 view =
            glm::lookAtRH(light.position, light.position + faces[k].first, faces[k].second);
        out.viewProjection[k] = perspective(quarterTurn, near, far, false) * view;
    }
    return out;
}

}  // namespace host
