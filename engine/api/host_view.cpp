#include "api/host_view.hpp"

#include <cmath>

#include "api/matrices.hpp"
#include "core/error.hpp"
#include "dx9/profile.hpp"
#include "scene/scene_validation.hpp"

namespace vs::api {

namespace {

using volshadow::DepthKind;

bool isLinearFormat(VkFormat format) {
    return format == VK_FORMAT_R32_SFLOAT || format == VK_FORMAT_R16_SFLOAT;
}

bool isReadLayout(VkImageLayout layout) {
    return layout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL ||
           layout == VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL || layout == VK_IMAGE_LAYOUT_GENERAL;
}

void checkDepth(const volshadow::DepthInput& depth) {
    if (depth.width == 0 || depth.height == 0 || depth.width > dx9::kMaxImageSide ||
        depth.height > dx9::kMaxImageSide) {
        failField("depth.width x depth.height", fmt::format("{}x{}", depth.width, depth.height),
                  "each side must be between 1 and {}", dx9::kMaxImageSide);
    }
    if (depth.kind == DepthKind::HardwareDepth && !dx9::isDepthFormat(depth.format)) {
        failField("depth.format", int(depth.format),
                  "DepthKind::HardwareDepth takes D16_UNORM, X8_D24_UNORM_PACK32, "
                  "D24_UNORM_S8_UINT, D32_SFLOAT or D32_SFLOAT_S8_UINT");
    }
    if (depth.kind != DepthKind::HardwareDepth && !isLinearFormat(depth.format)) {
        failField("depth.format", int(depth.format),
                  "DepthKind::EyeDistance and ViewDepth take R32_SFLOAT or R16_SFLOAT");
    }
    if (!isReadLayout(depth.layout)) {
        failField("depth.layout", int(depth.layout),
                  "not a layout shaders can sample in (SHADER_READ_ONLY_OPTIMAL, "
                  "DEPTH_STENCIL_READ_ONLY_OPTIMAL, DEPTH_READ_ONLY_OPTIMAL, GENERAL)");
    }
}

}  // namespace

HostView hostView(const volshadow::CameraInput& input, const volshadow::DepthInput& depth) {
    checkDepth(depth);
    requireFinite(input.view, "camera.view");
    requireFinite(input.projection, "camera.projection");
    if (const scene::Problem p = scene::znearProblem(input.zNear)) {
        failField("camera.zNear", input.zNear, "{}", *p);
    }
    if (const scene::Problem p = scene::zfarProblem(input.zNear, input.zFar)) {
        failField("camera.zFar", input.zFar, "{}", *p);
    }

    const glm::dmat4 view = toGlm(input.view);
    const glm::dvec3 right = row3(view, 0);
    const glm::dvec3 up = row3(view, 1);
    const glm::dvec3 back = row3(view, 2);
    const double skew = std::abs(glm::dot(right, up)) + std::abs(glm::dot(up, back)) +
                        std::abs(glm::dot(back, right));
    const double scale = std::abs(glm::length(right) - 1.0) + std::abs(glm::length(up) - 1.0) +
                         std::abs(glm::length(back) - 1.0);
    if (skew > 1e-3 || scale > 1e-3 || glm::dot(glm::cross(right, up), back) < 0.0 ||
        view[0][3] != 0.0 || view[1][3] != 0.0 || view[2][3] != 0.0 || view[3][3] != 1.0) {
        failField("camera.view", "(matrix)", "not a rigid right-handed world-to-view transform");
    }

    // Column-major: p[c][r]. A perspective's w row is (0, 0, -k, 0), k > 0, for a camera
    // looking down -Z; scaling the whole matrix by k changes nothing.
    const glm::dmat4 p = toGlm(input.projection);
    const double k = -p[2][3];
    if (!(k > 0.0) || p[3][3] != 0.0 || p[0][3] != 0.0 || p[1][3] != 0.0) {
        failField("camera.projection", "(matrix)",
                  "not a perspective looking down -Z (row 3 must be (0, 0, -k, 0), k > 0)");
    }
    const double sx = p[0][0] / k;
    const double sy = p[1][1] / k;
    const double offCentre = std::abs(p[2][0]) + std::abs(p[2][1]) + std::abs(p[1][0]) +
                             std::abs(p[0][1]) + std::abs(p[0][2]) + std::abs(p[1][2]);
    if (offCentre > 1e-6 * (std::abs(p[0][0]) + std::abs(p[1][1]))) {
        failField("camera.projection", "(matrix)",
                  "off-centre, sheared or jittered projections are not supported (the [2][0], "
                  "[2][1] terms and the off-diagonal x/y terms must be 0)");
    }
    if (!(sx > 0.0) || sy == 0.0) {
        failField("camera.projection[0][0]", p[0][0],
                  "must be positive (no mirrored x), and [1][1] non-zero");
    }
    const double tanHalfY = 1.0 / std::abs(sy);
    const double aspect = std::abs(sy) / sx;
    const double imageAspect = double(depth.width) / double(depth.height);
    if (std::abs(aspect / imageAspect - 1.0) > 1e-3) {
        failField("camera.projection", fmt::format("aspect {:.5g}", aspect),
                  "does not match the depth image's {}x{} (aspect {:.5g})", depth.width,
                  depth.height, imageAspect);
    }

    HostView out;
    out.camera.position = -glm::transpose(glm::dmat3(view)) * glm::dvec3(view[3]);
    out.camera.forward = -back;
    out.camera.up = up;
    out.camera.yfov = 2.0 * std::atan(tanHalfY);
    out.camera.znear = input.zNear;
    out.camera.zfar = input.zFar;
    if (const scene::Problem problem = scene::yfovProblem(out.camera.yfov)) {
        failField("camera.projection[1][1]", p[1][1], "vertical field of view {}", *problem);
    }
    // Vulkan's y points down: a matrix with [1][1] > 0 puts the view's +Y at the bottom row.
    out.flipRows = sy > 0.0;
    const bool reversed = depth.convention == volshadow::DepthConvention::Reversed;
    const passes::HostDepthKind kind =
        depth.kind == DepthKind::HardwareDepth ? passes::HostDepthKind::Hardware
        : depth.kind == DepthKind::EyeDistance ? passes::HostDepthKind::EyeDistance
                                               : passes::HostDepthKind::ViewDepth;
    out.depth.unproject = glm::vec4(float(p[3][2]), float(p[3][3]), float(p[2][3]), float(p[2][2]));
    out.depth.mode =
        glm::vec4(float(int(kind)), reversed ? 0.0f : 1.0f, out.flipRows ? 1.0f : 0.0f, 0.0f);
    return out;
}

}  // namespace vs::api
