#include "passes/pass_resources.hpp"

namespace vs::passes {

ShadowVariant shadowVariantFor(const PassResources& resources) {
    const scene::Scene& scene = resources.scene;
    if (!resources.shadowed) {
        return ShadowVariant::None;
    }
    if (scene.light.type == scene::LightType::Point) {
        return ShadowVariant::Cube;
    }
    return scene.light.texture ? ShadowVariant::Map2DTextured : ShadowVariant::Map2D;
}

const char* shaderSuffix(ShadowVariant variant) {
    switch (variant) {
        case ShadowVariant::Map2D:
            return "2d";
        case ShadowVariant::Map2DTextured:
            return "2d_textured";
        case ShadowVariant::Cube:
            return "cube";
        case ShadowVariant::None:
            return "unshadowed";
    }
    return "2d";
}

}  // namespace vs::passes
