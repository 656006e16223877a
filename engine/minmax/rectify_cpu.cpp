#include "minmax/rectify_cpu.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vs::minmax {

namespace {

// The texel the shaders read (nearest, as scene::litByShadowMap), or nothing outside the map.
struct MapTexel {
    bool valid = false;
    float stored = 0.0f;
};

MapTexel readMap(const ShadowMapView& map, const glm::dvec3& point) {
    const scene::ShadowLookup lookup = scene::projectToShadowMap(*map.projection, map.size, point);
    MapTexel out;
    if (!lookup.valid) {
        return out;
    }
    const double n = static_cast<double>(map.size);
    if (map.projection->type == scene::LightType::Directional &&
        (lookup.texel.x < 0 || lookup.texel.y < 0 || lookup.texel.x >= n || lookup.texel.y >= n)) {
        return out;
    }
    const auto index = [&](double t) {
        return static_cast<size_t>(std::clamp(std::floor(t), 0.0, n - 1.0));
    };
    out.valid = true;
    out.stored = map.texels[(lookup.face * size_t{map.size} + index(lookup.texel.y)) * map.size +
                            index(lookup.texel.x)];
    return out;
}

// The distance up to which litByShadowMap calls a point lit, from a stored value.
float biasedDistance(const ShadowMapView& map, float stored) {
    return stored * float(1.0 + scene::kShadowRelativeBias) +
           float(scene::kShadowAbsoluteBias * map.projection->depthRange);
}

bool noOccluder(float stored) {
    return !(stored < 0.5f * scene::kNoOccluder);
}

}  // namespace

float rectifiedAngle(const ShadowMapView& map, const EpipolarFrame<float>& frame,
                     const glm::vec3& dir, float gamma) {
    // Only the direction matters for a point or spot map.
    const MapTexel texel = readMap(map, map.projection->origin + glm::dvec3(dir));
    if (!texel.valid) {
        // Outside a spot map no light arrives; a point light's cube map is always valid.
        return map.projection->type == scene::LightType::Point ? float(kPiD) : 0.0f;
    }
    if (noOccluder(texel.stored)) {
        return float(kPiD);  // atan2 of the huge stored value would give pi - gamma, not pi
    }
    const float t = biasedDistance(map, texel.stored);
    return std::atan2(t * std::sin(gamma), frame.lightDistance - t * std::cos(gamma));
}

float rectifiedAngleDirectional(const ShadowMapView& map, const EpipolarFrame<float>& /*frame*/,
                                const glm::vec3& eye, const glm::vec3& w, float h) {
    const scene::LightProjection& p = *map.projection;
    // The light line E + h w + u l is parallel to the map's forward axis: one texel.
    const glm::vec3 point = eye + h * w;
    const MapTexel texel = readMap(map, glm::dvec3(point));
    if (!texel.valid || noOccluder(texel.stored)) {
        return float(kPiD);
    }
    // stored t = (p_occ - start).forward with p_occ = E + h w + u_occ l and l = -forward:
    // u_occ = (E - start).forward - t. Lit iff u >= u_occ, i.e. beta <= atan2(h, u_occ).
    const float eyeDepth = glm::dot(eye - glm::vec3(p.origin), glm::vec3(p.forward));
    const float uOcc = eyeDepth - biasedDistance(map, texel.stored);
    return std::atan2(h, uOcc);
}

void checkShadowMap(const scene::Scene& scene, const ShadowMapView& map) {
    if (map.projection == nullptr ||
        map.texels.size() != size_t{map.projection->faces} * map.size * map.size || map.size == 0) {
        fail("rectifyShadowMap: the shadow map has {} texels, not faces x {} x {}",
             map.texels.size(), map.size, map.size);
    }
    if (map.projection->type != scene.light.type) {
        fail("rectifyShadowMap: a {} shadow map for a {} light",
             scene::toString(map.projection->type), scene::toString(scene.light.type));
    }
}

void rectifyRow(const EpipolarSetup& setup, const ShadowMapView& map,
                const reference::LightModel& light, uint32_t r, std::span<float> s,
                std::span<float> t) {
    const EpipolarFrame<float> frame = setup.frameFloat();
    const glm::vec3 eye(setup.eye);
    const bool withT = !t.empty() && !setup.directional;
    // The shader's arithmetic: the row's alpha and w from float uniforms.
    const float alpha = frame.alphaStart + (float(r) + 0.5f) / frame.slices * frame.alphaSpan;
    const glm::vec3 w = std::cos(alpha) * frame.u1 + std::sin(alpha) * frame.u2;
    for (uint32_t j = 0; j < s.size(); ++j) {
        const float c = frame.columnMap.end(float(j) + 0.5f);
        if (setup.directional) {
            s[j] = rectifiedAngleDirectional(map, frame, eye, w, c);
            continue;
        }
        const glm::vec3 dir = -frame.l * std::cos(c) + w * std::sin(c);
        s[j] = rectifiedAngle(map, frame, dir, c);
        if (withT) {
            const glm::dvec3 factor = light.angularFactor(glm::normalize(glm::dvec3(dir)));
            for (uint32_t k = 0; k < 3; ++k) {
                t[size_t{j} * 4 + k] = static_cast<float>(factor[int(k)]);
            }
        }
    }
}

RectifiedMap rectifyShadowMap(const scene::Scene& scene, const EpipolarSetup& setup,
                              const ShadowMapView& map, bool textured) {
    checkShadowMap(scene, map);
    RectifiedMap out;
    out.slices = setup.slices;
    out.columns = setup.columns;
    out.s.assign(size_t{out.slices} * out.columns, 0.0f);
    if (textured && !setup.directional) {
        out.t.assign(size_t{4} * out.slices * out.columns, 0.0f);
    }
    const reference::LightModel light(scene);
    const size_t width = out.columns;
    for (uint32_t r = 0; r < out.slices; ++r) {
        rectifyRow(setup, map, light, r, std::span(out.s).subspan(r * width, width),
                   out.textured() ? std::span(out.t).subspan(r * width * 4, width * 4)
                                  : std::span<float>());
    }
    return out;
}

}  // namespace vs::minmax
