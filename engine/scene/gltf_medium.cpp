// The participating medium: the root extension VOLSHADOW_medium
// {"sigmaS": [r,g,b], "sigmaA": [r,g,b], "g": 0.0}. No extension means no medium.

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

constexpr std::string_view kMediumExtension = "VOLSHADOW_medium";

}  // namespace

std::optional<Medium> extractMedium(const Context& ctx) {
    const Json* extensions = member(ctx.json, "extensions");
    const Json* value = extensions ? member(*extensions, kMediumExtension) : nullptr;
    if (!value) {
        return std::nullopt;
    }
    const std::string field = fmt::format("extensions.{}", kMediumExtension);
    const Json& medium = object(ctx, *value, field);

    Medium out;
    const Json* sigmaS = member(medium, "sigmaS");
    if (!sigmaS) {
        ctx.fail("{}.sigmaS: missing (required when the extension is present)", field);
    }
    out.sigmaS = vec3(ctx, *sigmaS, field + ".sigmaS");
    if (auto problem = nonNegativeProblem(out.sigmaS, "sigmaS")) {
        ctx.fail("{}.sigmaS = {}: {}", field, formatVec3(out.sigmaS), *problem);
    }
    if (const Json* sigmaA = member(medium, "sigmaA")) {
        out.sigmaA = vec3(ctx, *sigmaA, field + ".sigmaA");
        if (auto problem = nonNegativeProblem(out.sigmaA, "sigmaA")) {
            ctx.fail("{}.sigmaA = {}: {}", field, formatVec3(out.sigmaA), *problem);
        }
    }
    if (const Json* g = member(medium, "g")) {
        out.g = number(ctx, *g, field + ".g");
        if (auto problem = phaseGProblem(out.g)) {
            ctx.fail("{}.g = {}: {}", field, out.g, *problem);
        }
    }
    return out;
}

}  // namespace vs::scene::gltf
