// The camera: the first node of the default scene (depth-first, document order) with a
// perspective camera, if any. Numbers are read from our own parse of the JSON, because tinygltf
// turns a missing zfar into 0 ("infinite projection"), and we must refuse that rather than guess.

#include "scene/gltf_context.hpp"

namespace vs::scene::gltf {

namespace {

double requiredNumber(const Context& ctx, const Json& obj, std::string_view key,
                      const std::string& field) {
    const Json* value = member(obj, key);
    if (!value) {
        ctx.fail("{}.{}: missing", field, key);
    }
    return number(ctx, *value, fmt::format("{}.{}", field, key));
}

void check(const Context& ctx, const std::string& field, double value, const Problem& problem) {
    if (problem) {
        ctx.fail("{} = {}: {}", field, value, *problem);
    }
}

}  // namespace

std::optional<Camera> extractCamera(const Context& ctx,
                                    const std::vector<NodeInstance>& instances) {
    const auto& cameras = ctx.model.cameras;
    const NodeInstance* chosen = nullptr;
    int chosenCamera = -1;
    for (const NodeInstance& instance : instances) {
        const int index = ctx.model.nodes[static_cast<std::size_t>(instance.node)].camera;
        if (index < 0) {
            continue;
        }
        if (static_cast<std::size_t>(index) >= cameras.size()) {
            ctx.fail("nodes[{}].camera = {}: out of range ({} cameras)", instance.node, index,
                     cameras.size());
        }
        const std::string& type = cameras[static_cast<std::size_t>(index)].type;
        if (type == "orthographic") {
            // Refused rather than skipped: silently rendering another camera would surprise.
            ctx.fail(
                "nodes[{}].camera: cameras[{}] is orthographic; volshadow renders only "
                "perspective cameras",
                instance.node, index);
        }
        if (type != "perspective") {
            ctx.fail("cameras[{}].type = {}: must be \"perspective\"", index,
                     quoteForMessage(type));
        }
        if (!chosen) {
            chosen = &instance;
            chosenCamera = index;
        }
    }
    if (!chosen) {
        return std::nullopt;
    }

    const std::string field = fmt::format("cameras[{}].perspective", chosenCamera);
    const Json* cameraJson = member(ctx.json, "cameras");
    const Json* perspective = nullptr;
    if (cameraJson && cameraJson->is_array() &&
        static_cast<std::size_t>(chosenCamera) < cameraJson->size()) {
        perspective = member((*cameraJson)[static_cast<std::size_t>(chosenCamera)], "perspective");
    }
    if (!perspective) {
        ctx.fail("{}: missing", field);
    }
    object(ctx, *perspective, field);

    Camera camera;
    camera.yfov = requiredNumber(ctx, *perspective, "yfov", field);
    camera.znear = requiredNumber(ctx, *perspective, "znear", field);
    if (!member(*perspective, "zfar")) {
        ctx.fail(
            "{}.zfar: missing; an infinite far plane is not supported (volshadow "
            "integrates rays that meet no surface up to a finite far plane)",
            field);
    }
    camera.zfar = requiredNumber(ctx, *perspective, "zfar", field);
    check(ctx, field + ".yfov", camera.yfov, yfovProblem(camera.yfov));
    check(ctx, field + ".znear", camera.znear, znearProblem(camera.znear));
    check(ctx, field + ".zfar", camera.zfar, zfarProblem(camera.znear, camera.zfar));

    const auto frame = nodeFrame(chosen->world);
    if (!frame) {
        ctx.fail(
            "nodes[{}]: its world transform has a zero scale, so the camera's direction is "
            "degenerate",
            chosen->node);
    }
    camera.position = frame->position;
    camera.forward = frame->forward;
    camera.up = frame->up;
    return camera;
}

}  // namespace vs::scene::gltf
