// The lights: every node of the default scene (depth-first, document order) that carries a
// KHR_lights_punctual light. Read from our own parse of the JSON (tinygltf 2.7 keeps no light
// index on nodes, and silently defaults mistyped values). `range` is ignored: volshadow lights
// follow the inverse-square law to infinity. No photometric conversion: intensity x color is
// used as I0 (point, spot) or E (directional) as it stands.

#include <numbers>

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

constexpr std::string_view kLightsExtension = "KHR_lights_punctual";
constexpr std::string_view kLightTextureExtension = "VOLSHADOW_light_texture";

const Json* nodeExtension(const Context& ctx, int node, std::string_view name) {
    const Json* nodes = member(ctx.json, "nodes");
    if (!nodes || !nodes->is_array() || static_cast<std::size_t>(node) >= nodes->size()) {
        return nullptr;
    }
    const Json* extensions = member((*nodes)[static_cast<std::size_t>(node)], "extensions");
    return extensions ? member(*extensions, name) : nullptr;
}

double optionalNumber(const Context& ctx, const Json& obj, std::string_view key,
                      const std::string& field, double fallback) {
    const Json* value = member(obj, key);
    return value ? number(ctx, *value, fmt::format("{}.{}", field, key)) : fallback;
}

/// The light definition nodes[node] refers to, checked: its field name, JSON object and index.
struct Definition {
    std::string field;
    const Json* json = nullptr;
    uint32_t index = 0;
};

Definition lightDefinition(const Context& ctx, int node, const Json& reference) {
    const std::string refField = fmt::format("nodes[{}].extensions.{}", node, kLightsExtension);
    object(ctx, reference, refField);
    const Json* lightValue = member(reference, "light");
    if (!lightValue) {
        ctx.fail("{}.light: missing", refField);
    }
    const uint64_t light = index(ctx, *lightValue, refField + ".light");

    const Json* rootExtensions = member(ctx.json, "extensions");
    const Json* root = rootExtensions ? member(*rootExtensions, kLightsExtension) : nullptr;
    const Json* lights = root ? member(*root, "lights") : nullptr;
    if (!lights || !lights->is_array()) {
        ctx.fail("{}.light = {}: the file has no extensions.{}.lights array", refField, light,
                 kLightsExtension);
    }
    if (light >= lights->size()) {
        ctx.fail("{}.light = {}: out of range ({} lights in extensions.{}.lights)", refField, light,
                 lights->size(), kLightsExtension);
    }
    const std::string field = fmt::format("extensions.{}.lights[{}]", kLightsExtension, light);
    return {field, &object(ctx, (*lights)[light], field), static_cast<uint32_t>(light)};
}

LightType lightType(const Context& ctx, const Json& definition, const std::string& field) {
    const Json* type = member(definition, "type");
    if (!type) {
        ctx.fail("{}.type: missing", field);
    }
    if (type->is_string()) {
        if (auto named = lightTypeNamed(type->get_ref<const std::string&>())) {
            return *named;
        }
    }
    ctx.fail("{}.type = {}: must be \"point\", \"spot\" or \"directional\"", field,
             type->is_string() ? quoteForMessage(type->get_ref<const std::string&>())
                               : std::string(type->type_name()));
}

Light readLight(const Context& ctx, const Json& definition, const std::string& field) {
    Light light;
    light.type = lightType(ctx, definition, field);

    const Json* colorValue = member(definition, "color");
    const glm::dvec3 color =
        colorValue ? vec3(ctx, *colorValue, field + ".color") : glm::dvec3(1.0);
    if (auto problem = nonNegativeProblem(color, "color")) {
        ctx.fail("{}.color = {}: {}", field, formatVec3(color), *problem);
    }
    const double intensity = optionalNumber(ctx, definition, "intensity", field, 1.0);
    if (intensity < 0.0) {
        ctx.fail("{}.intensity = {}: intensity must be >= 0", field, intensity);
    }
    light.intensity = intensity * color;
    if (auto problem = nonNegativeProblem(light.intensity, "intensity x color")) {
        ctx.fail("{}.intensity = {}: {}", field, intensity, *problem);
    }

    if (light.type == LightType::Spot) {
        const std::string spotField = field + ".spot";
        const Json* spotValue = member(definition, "spot");
        if (!spotValue) {
            ctx.fail("{}: missing (required for spot lights)", spotField);
        }
        const Json& spot = object(ctx, *spotValue, spotField);
        light.innerConeAngle = optionalNumber(ctx, spot, "innerConeAngle", spotField, 0.0);
        light.outerConeAngle =
            optionalNumber(ctx, spot, "outerConeAngle", spotField, std::numbers::pi / 4);
        if (auto problem = spotConeProblem(light.innerConeAngle, light.outerConeAngle)) {
            ctx.fail("{}: {}", spotField, *problem);
        }
    }
    return light;
}

void attachProjector(Context& ctx, int node, Light& light, Scene& scene) {
    const Json* reference = nodeExtension(ctx, node, kLightTextureExtension);
    if (!reference) {
        return;
    }
    const std::string field = fmt::format("nodes[{}].extensions.{}", node, kLightTextureExtension);
    if (light.type != LightType::Spot) {
        ctx.fail("{}: only spot lights take a projector texture (this light is {})", field,
                 toString(light.type));
    }
    object(ctx, *reference, field);
    const Json* textureValue = member(*reference, "texture");
    if (!textureValue) {
        ctx.fail("{}.texture: missing", field);
    }
    const uint64_t texture = index(ctx, *textureValue, field + ".texture");
    if (texture >= ctx.model.textures.size()) {
        ctx.fail("{}.texture = {}: out of range ({} textures)", field, texture,
                 ctx.model.textures.size());
    }
    light.texture = sceneTexture(ctx, scene, static_cast<int>(texture), field + ".texture");
}

}  // namespace

std::vector<PlacedLight> extractLights(Context& ctx, const std::vector<NodeInstance>& instances,
                                       Scene& scene) {
    std::vector<PlacedLight> lights;
    for (const NodeInstance& instance : instances) {
        const Json* reference = nodeExtension(ctx, instance.node, kLightsExtension);
        if (!reference) {
            continue;
        }
        const Definition definition = lightDefinition(ctx, instance.node, *reference);
        PlacedLight placed{readLight(ctx, *definition.json, definition.field), instance.node,
                           definition.index};
        Light& light = placed.light;

        const auto frame = nodeFrame(instance.world);
        if (frame) {
            light.position = frame->position;
            light.direction = frame->forward;
            light.up = frame->up;
        } else if (light.type == LightType::Point) {
            // A point light has no direction to lose; keep the defaults.
            light.position = glm::dvec3(instance.world[3]);
        } else {
            ctx.fail(
                "nodes[{}]: its world transform has a zero scale, so the {} light's "
                "direction is degenerate",
                instance.node, toString(light.type));
        }
        attachProjector(ctx, instance.node, light, scene);
        lights.push_back(std::move(placed));
    }
    return lights;
}

}  // namespace vs::scene::gltf
