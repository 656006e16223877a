#include "reference/light_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace vs::reference {

double henyeyGreenstein(double g, double cosTheta) {
    if (g == 0.0) {
        return 1.0 / (4.0 * kPi);
    }
    const double denom = 1.0 + g * g - 2.0 * g * cosTheta;
    return (1.0 - g * g) / (4.0 * kPi * denom * std::sqrt(denom));
}

double spotFalloff(const scene::Light& light, const glm::dvec3& w) {
    if (light.type != scene::LightType::Spot) {
        return 1.0;
    }
    const double cd = glm::dot(light.direction, w);
    const double cosOuter = std::cos(light.outerConeAngle);
    const double scale = 1.0 / std::max(0.001, std::cos(light.innerConeAngle) - cosOuter);
    const double offset = -cosOuter * scale;
    const double t = std::clamp(cd * scale + offset, 0.0, 1.0);
    return t * t;
}

glm::dvec3 sampleProjectorTexture(const scene::Texture& texture, double u, double v) {
    if (!(u >= 0.0 && u <= 1.0 && v >= 0.0 && v <= 1.0)) {
        return glm::dvec3(0.0);
    }
    const auto w = static_cast<int64_t>(texture.width);
    const auto h = static_cast<int64_t>(texture.height);
    const double px = u * static_cast<double>(w) - 0.5;
    const double py = v * static_cast<double>(h) - 0.5;
    const double fx0 = std::floor(px);
    const double fy0 = std::floor(py);
    const double tx = px - fx0;
    const double ty = py - fy0;
    const auto clampX = [w](int64_t i) { return std::clamp<int64_t>(i, 0, w - 1); };
    const auto clampY = [h](int64_t j) { return std::clamp<int64_t>(j, 0, h - 1); };
    const auto x0 = static_cast<int64_t>(fx0);
    const auto y0 = static_cast<int64_t>(fy0);
    const auto texel = [&](int64_t i, int64_t j) {
        const size_t index = (static_cast<size_t>(clampY(j)) * static_cast<size_t>(w) +
                              static_cast<size_t>(clampX(i))) *
                             4;
        return glm::dvec3(texture.rgba[index], texture.rgba[index + 1], texture.rgba[index + 2]);
    };
    const glm::dvec3 top = texel(x0, y0) * (1.0 - tx) + texel(x0 + 1, y0) * tx;
    const glm::dvec3 bottom = texel(x0, y0 + 1) * (1.0 - tx) + texel(x0 + 1, y0 + 1) * tx;
    return top * (1.0 - ty) + bottom * ty;
}

LightModel::LightModel(const scene::Scene& scene) : light_(scene.light) {
    const double len = glm::length(light_.direction);
    if (!(len > 0.0) || !std::isfinite(len)) {
        fail("{}: light direction has length {}", scene.source, len);
    }
    light_.direction /= len;
    if (light_.type == scene::LightType::Spot) {
        cosInner_ = std::cos(light_.innerConeAngle);
        cosOuter_ = std::cos(light_.outerConeAngle);
        if (light_.texture) {
            if (*light_.texture >= scene.textures.size()) {
                fail("{}: light texture {} out of range ({} textures)", scene.source,
                     *light_.texture, scene.textures.size());
            }
            texture_ = scene.textures[*light_.texture];
            if (texture_->width == 0 || texture_->height == 0 ||
                texture_->rgba.size() != size_t{4} * texture_->width * texture_->height) {
                fail("{}: light texture '{}' has {} floats for {}x{} RGBA", scene.source,
                     texture_->name, texture_->rgba.size(), texture_->width, texture_->height);
            }
            // The projector uses the shadow map's frame, so take it from the same code.
            projection_ = scene::makeLightProjection(scene);
            // x / z = (2u - 1) tanHalf is the plane dot(w, right - (2u - 1) tanHalf forward) = 0;
            // y / z = (1 - 2v) tanHalf likewise with up.
            const scene::LightProjection& p = *projection_;
            for (uint32_t i = 0; i < texture_->width; ++i) {
                const double u = (i + 0.5) / texture_->width;
                kinkPlanes_.push_back(p.right - (2.0 * u - 1.0) * p.tanHalf * p.forward);
            }
            for (uint32_t j = 0; j < texture_->height; ++j) {
                const double v = (j + 0.5) / texture_->height;
                kinkPlanes_.push_back(p.up - (1.0 - 2.0 * v) * p.tanHalf * p.forward);
            }
        }
    }
}

glm::dvec3 LightModel::projectorFactor(const glm::dvec3& w) const {
    if (!texture_) {
        return glm::dvec3(1.0);
    }
    const scene::LightProjection& p = *projection_;
    const double z = glm::dot(w, p.forward);
    if (!(z > 0.0)) {
        return glm::dvec3(0.0);
    }
    const double x = glm::dot(w, p.right) / (z * p.tanHalf);
    const double y = glm::dot(w, p.up) / (z * p.tanHalf);
    return sampleProjectorTexture(*texture_, 0.5 + 0.5 * x, 0.5 - 0.5 * y);
}

glm::dvec3 LightModel::angularFactor(const glm::dvec3& w) const {
    if (light_.type != scene::LightType::Spot) {
        return glm::dvec3(1.0);
    }
    const double falloff = spotFalloff(light_, w);
    if (falloff == 0.0) {
        return glm::dvec3(0.0);
    }
    return falloff * projectorFactor(w);
}

glm::dvec3 LightModel::travelDirection(const glm::dvec3& x) const {
    if (isDirectional()) {
        return light_.direction;
    }
    return glm::normalize(x - light_.position);
}

glm::dvec3 LightModel::incidentRadiance(const glm::dvec3& x, const glm::dvec3& sigmaT) const {
    if (isDirectional()) {
        return light_.intensity;
    }
    const glm::dvec3 d = x - light_.position;
    const double r2 = glm::dot(d, d);
    const double r = std::sqrt(r2);
    return light_.intensity * angularFactor(d / r) * glm::exp(-sigmaT * r) / r2;
}

}  // namespace vs::reference
