// The hard cases of algorithm.md section 11, one test per case (label `stability`). Each case
// is a shipped scene (or a scene built in code) with its camera, light or medium moved to the
// case, rendered with --method minmax (a walk per pixel, and with the balanced preset's
// epipolar sampling: its scatter AOV only), raymarch (fragment form) and raymarch (compute form).
// Every case asserts
//   - no NaN or Inf in any AOV (final, scatter, transmittance) of any method, and the
//     transmittance in [0, 1];
//   - the scatter AOV within the case's relative-L1 bound of the CPU reference on the same
//     shadow map (a black reference: every method exactly black); each case's bound is its own
//     measured error with the headroom of boundFromMeasured(), not a method-wide one;
//   - the ray march's rows ran in the form they are named after (fragment, compute);
//   - scale cases: the scaled scene's image, the radiance scale undone, equals the unscaled
//     scene's image of the same method to 3 digits;
//   - cases about a small feature (a one-texel occluder): without the feature, every method's
//     image is outside the case's bound, so the bound can see it;
//   - min-max bound hits as the case expects, and none unreported: lifting --max-iterations to
//     65536 changes no pixel that the report calls traversed or marched, and hits nothing;
//   - a bound looser than the defaults has a reason, and, where the case names one, a remedy
//     (more steps, terms, columns) that brings the error within the default bound.
// The table of cases with the measured errors is in docs/numerics.md; a failing case writes
// its images to build/tests/stability-output/.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "image/image_io.hpp"
#include "render/quality.hpp"
#include "render/renderer.hpp"
#include "scene/scene_validation.hpp"
#include "stability/stability_support.hpp"
#include "support/measured_bound.hpp"
#include "support/pass_forms.hpp"
#include "support/test_scenes.hpp"

namespace vs::test::stability {
namespace {

using scene::LightType;
using Tune = std::function<void(render::RenderSettings&)>;

struct Size {
    uint32_t width = 48;
    uint32_t height = 36;
    double aspect() const { return double(width) / double(height); }
};

// The default bounds, which a case's bound may exceed only with a reason: min-max at its
// defaults is within 2% of the same-map reference on every shipped scene at 128x96
// (tests/gpu/minmax_test.cpp), and at 48x36, where the pixels are coarser than the shafts,
// within 3%; the ray march's 256 steps are first order at shadow edges: up to 2% on the
// canopy (12 cm steps along 30 m rays across 4 cm shadow-map texels). A remedy must bring a
// looser case within these.
constexpr double kMinmax = 0.03;
constexpr double kRaymarch = 0.02;

// Scale cases: the scaled and the unscaled scene's images of one method agree to 3 digits.
constexpr double kScaleDigits = 1e-3;

struct StabilityCase {
    const char* name;
    std::function<scene::Scene(const Size&)> make;
    /// Why the case's bound is looser than the default (required then).
    const char* why = "";
    /// Settings that bring a loosened case within the default bounds (tested when given).
    Tune remedy = {};
    Size size = {};
    Tune tune = {};                  ///< settings of the case itself (map size, slices)
    bool boundHitsExpected = false;  ///< the default --max-iterations is reached
    /// Scale cases: the unscaled scene and k. The scaled scatter divided by radianceScale(k)
    /// must equal the unscaled scene's scatter of the same method to kScaleDigits.
    std::function<scene::Scene()> unscaled = {};
    double scale = 1.0;
    /// No reference to compare with (its integral diverges): only finiteness is checked.
    bool finiteOnly = false;
    /// The report must show at least this SVD residual (cases limited by the terms).
    double reportedResidual = 0.0;
    /// The case's scene without the small feature it is about: each method's image of it must
    /// differ from the case's reference by more than the case's bound.
    std::function<scene::Scene(const Size&)> without = {};
};

/// A case's scatter error, relative L1 against the same-map CPU reference at the case's size,
/// measured on lavapipe (docs/numerics.md, "The table of cases"; the ray march's fragment and
/// compute forms alike). The bounds are boundFromMeasured() of these.
struct MeasuredError {
    double minmax;
    double raymarch;
    double minmaxSampled;  ///< min-max with epipolar sampling (kSampleSpacing)
};

const std::map<std::string, MeasuredError>& measuredErrors() {
    static const std::map<std::string, MeasuredError> table = {
        {"epipole_centre_point", {0.0106, 0.00555, 0.00759}},
        {"epipole_centre_spot", {0.0171, 0.0474, 0.0195}},
        {"epipole_centre_directional", {0.00452, 0.00356, 0.00483}},
        {"epipole_on_pixel_no_march_point", {0.00375, 0.00229, 0.00326}},
        {"epipole_edge_pixel_point", {0.00521, 0.00289, 0.0047}},
        {"epipole_edge_point", {0.00569, 0.00296, 0.00448}},
        {"epipole_edge_directional", {0.00612, 0.00478, 0.00643}},
        {"epipole_off_screen_spot", {0.00277, 0.00849, 0.00392}},
        {"epipole_far_point", {0.0185, 0.00855, 0.00889}},
        {"epipole_far_directional", {0.0141, 0.017, 0.0146}},
        {"epipole_behind_point", {0.00621, 8.68e-05, 0.00657}},
        {"epipole_behind_off_screen_point", {0.00557, 0.000108, 0.00577}},
        {"epipole_behind_spot", {0.00888, 1.91e-05, 0.00919}},
        {"epipole_behind_directional", {0.0199, 0.00283, 0.0211}},
        {"epipole_infinity_directional", {0.0137, 0.0181, 0.0142}},
        {"epipole_infinity_point", {0.00385, 1.62e-05, 0.00387}},
        {"eye_near_point", {0.000461, 0.000461, 0.000461}},
        {"eye_near_spot_inside", {0.000133, 0.000133, 0.000133}},
        {"eye_near_spot_outside", {0.00181, 0.00181, 0.00181}},
        {"flashlight_spot", {0.00153, 0.00107, 0.00153}},
        {"eye_in_projector_cone", {0.00516, 0.0204, 0.00556}},
        {"depth_0_point", {0, 0, 0}},
        {"depth_1e-6_point", {0.00805, 0.00448, 0.00575}},
        {"depth_1_point", {0.00931, 0.00497, 0.00694}},
        {"depth_20_point", {0.0149, 0.00713, 0.012}},
        {"depth_80_point", {0.0488, 0.00877, 0.0539}},
        {"depth_1e-6_spot", {0.00275, 0.00833, 0.0039}},
        {"depth_20_spot", {0.00502, 0.0121, 0.0143}},
        {"depth_0_directional", {0, 0, 0}},
        {"depth_1e-6_directional", {0.0122, 0.0152, 0.0131}},
        {"depth_80_directional", {0.055, 0.0618, 0.055}},
        {"sigma_s_0_point", {0, 0, 0}},
        {"g_-0.9_point", {0.0912, 0.000311, 0.0903}},
        {"g_0_point", {0.00938, 0.00484, 0.00712}},
        {"g_0.5_point", {0.0131, 0.00726, 0.00926}},
        {"g_0.9_point", {0.0197, 0.00912, 0.017}},
        {"g_0.9_spot", {0.00351, 0.00994, 0.0073}},
        {"g_0.9_directional", {0.0142, 0.0155, 0.0147}},
        {"far_plane_spot", {0.00427, 0.00809, 0.00469}},
        {"far_plane_unshadowed", {0.000364, 6.22e-06, 0.00029}},
        {"near_zero_rays_point", {0.0113, 1.68e-07, 0.00984}},
        {"near_zero_rays_spot", {0.0109, 1.68e-07, 0.00931}},
        {"near_zero_rays_directional", {0.01, 1.78e-07, 0.00167}},
        {"one_texel_occluder_point", {0.00128, 0.00335, 0.00273}},
        {"one_texel_occluder_spot", {0.000547, 0.00289, 0.00127}},
        {"dense_grate_spot", {0.00894, 0.0723, 0.00947}},
        {"dense_grate_point", {0.0186, 0.0448, 0.0102}},
        {"dense_grate_directional", {0.0115, 0.0155, 0.005}},
        {"rows_unlit_projector", {0.0142, 0.071, 0.0176}},
        {"size_1x1_point", {0.0103, 0.00495, 0.00198}},
        {"size_3x7_point", {0.00809, 0.00579, 0.00639}},
        {"size_1000x10_point", {0.00805, 0.101, 0.00694}},
        {"size_3x7_spot", {0.00486, 0.0188, 0.0392}},
        {"size_1x1_directional", {0.0325, 0.0456, 0.0325}},
        {"npot_map_777_slices_333_point", {0.0155, 0.00554, 0.0126}},
        {"npot_map_333_slices_777_spot", {0.0185, 0.0711, 0.0216}},
        {"npot_map_777_slices_333_directional", {0.0211, 0.0166, 0.0218}},
        {"scale_1e-3_point", {0.00938, 0.00484, 0.00712}},
        {"scale_1e4_point", {0.00938, 0.00484, 0.00712}},
        {"scale_1e4_spot", {0.0142, 0.071, 0.0176}},
        {"scale_1e-3_directional", {0.014, 0.017, 0.0146}},
        {"scale_1e4_directional", {0.014, 0.017, 0.0146}},
    };
    return table;
}

scene::Scene windowRoom() {
    return shipped("window_room.gltf");
}
scene::Scene colonnade() {
    return shipped("colonnade.gltf");
}
scene::Scene projector() {
    return shipped("projector.gltf");
}
scene::Scene canopy() {
    return shipped("canopy.gltf");
}
scene::Scene unshadowed() {
    return shipped("unshadowed.gltf");
}

scene::Scene withG(scene::Scene s, double g) {
    s.medium->g = g;
    scene::validateScene(s);
    return s;
}

scene::Scene withDepth(scene::Scene s, double opticalDepth) {
    const double length = s.light.type == LightType::Directional ? s.camera.zfar : lightDistance(s);
    setOpticalDepth(s, opticalDepth, length, 0.8);
    return s;
}

scene::Scene scaledBy(scene::Scene s, double k) {
    scaleScene(s, k);
    return s;
}

// Outside the window room between the point light and the window: the light behind the eye.
scene::Scene behindWindow() {
    scene::Scene s = windowRoom();
    s.camera.position = {0.4, 2.6, -6.5};
    return s;
}

// Behind the colonnade's wall, in the spot cone 4 m down from the light, looking along it.
scene::Scene behindWall() {
    scene::Scene s = colonnade();
    s.camera.position = s.light.position + 4.0 * s.light.direction + glm::dvec3(0.3, 0, 0);
    return s;
}

// The camera just in front of the occluder plate, looking at it: every ray ends within a few
// znear of the eye.
scene::Scene closeUp(LightType type) {
    scene::Scene s = occluderScene(type, 4.0);
    s.camera.position = {0.3, 0.2, 1.02 * s.camera.znear};
    s.camera.forward = {0, 0, -1};
    s.camera.up = {0, 1, 0};
    scene::validateScene(s);
    return s;
}

// Occluders one shadow-map texel wide (1024 map): a lattice of 32 x 32 plates, 4 texels apart,
// each covering exactly one texel, seen from below across their shadows (the dense grates'
// camera). The spot map spans 2 * 3 tan(0.6) at the plates, a cube face 2 * 3, and the map's
// axis passes through a texel corner, so the plates lie on texel corners and each holds one
// texel centre (a plate centred on the axis would cover a quarter of four texels, the centre
// of none, and rasterise to nothing). One such plate alone shadows too little of the medium
// to change the image at the methods' accuracy; the lattice's shadows are 1/16 of the volume
// under it.
scene::Scene oneTexel(LightType type) {
    const double span = type == LightType::Spot ? 6.0 * std::tan(0.6) : 6.0;
    const auto texel = static_cast<float>(span / 1024.0);
    scene::Scene s = denseGrateScene(type, 1, texel);
    s.vertices.clear();
    s.indices.clear();
    for (int i = -16; i < 16; ++i) {
        for (int j = -16; j < 16; ++j) {
            const float x = 4.0f * float(i) * texel, y = 4.0f * float(j) * texel;
            addQuadFacingZ(s, {x, y, 0}, {x + texel, y, 0}, {x + texel, y + texel, 0},
                           {x, y + texel, 0});
        }
    }
    s.draws = {{0, static_cast<uint32_t>(s.indices.size()), 0}};
    updateBounds(s);
    scene::validateScene(s);
    return s;
}

// The scene with its geometry removed: every ray sees the light.
scene::Scene withoutGeometry(scene::Scene s) {
    s.vertices.clear();
    s.indices.clear();
    s.draws.clear();
    updateBounds(s);
    scene::validateScene(s);
    return s;
}

// Reasons for the looser bounds (docs/numerics.md, "The table of cases").
constexpr const char* kAngular =
    "256 equal steps in s undersample angular features seen from the light (projector panes, "
    "grate shadows) on rays that pass near it but not within the 2 steps that switch to phi";
constexpr const char* kDense =
    "sigma_t D = 80: the kernel exp(-sigma_t D (sin b + sin g) / sin(b + g)) is a ridge along "
    "beta ~ 0 narrower than the 64-grid cells next to the epipole; the signal is e^-80";
constexpr const char* kDenseDirectional =
    "sigma_t zfar = 80: the light comes from the first 1/sigma_t = 0.37 m of each ray, about 13 "
    "h-columns (min-max) or 3 steps (ray march) of rays that span the far plane";
constexpr const char* kBackward =
    "g = -0.9: the backward peak lies along beta + gamma = pi, 4 SVD terms leave a 9.8% "
    "residual, and the report says so";
constexpr const char* kWide =
    "1000x10 sees 177 degrees across: beta spans nearly [0, pi] (4 SVD terms leave 3.8%, "
    "reported), and 256 steps in s undersample the grate's shadows seen from the light";
constexpr const char* kOnePixel =
    "one pixel: no averaging over an image; one ray through many shafts at 1024 columns "
    "(min-max) or 256 steps (ray march)";
constexpr const char* kGrate = "160 bars of 2 texels: 256 steps undersample the grate";
constexpr const char* kTinySampled =
    "3x7 pixels of a projector's pattern: min-max with epipolar sampling every 4 pixels "
    "interpolates across the pattern between two or three samples a slice (3.9%; 0.49% walked)";

void steps4096(render::RenderSettings& s) {
    s.steps = 4096;
}

const std::vector<StabilityCase>& cases() {
    static const std::vector<StabilityCase> list = [] {
        std::vector<StabilityCase> l;
        const auto add = [&l](StabilityCase c) { l.push_back(std::move(c)); };
        // --- epipole positions ---
        add({.name = "epipole_centre_point", .make = [](const Size& z) {
                 scene::Scene s = windowRoom();
                 aimEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});
        add({.name = "epipole_centre_spot",
             .make =
                 [](const Size& z) {
                     scene::Scene s = projector();
                     aimEpipoleAt(s, 0.0, 0.0, z.aspect());
                     return s;
                 },
             .why = kAngular,
             .remedy = steps4096});
        add({.name = "epipole_centre_directional", .make = [](const Size& z) {
                 scene::Scene s = canopy();
                 aimEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});
        // --epipole-angle 0: no pixel is left to the march, and the epipole sits exactly on
        // the centre of pixel (24, 18), where sin(beta) -> 0 in the 1 / (D sin beta) factor.
        add({.name = "epipole_on_pixel_no_march_point",
             .make =
                 [](const Size& z) {
                     scene::Scene s = windowRoom();
                     aimEpipoleAt(s, 24.5 / z.width * 2.0 - 1.0, 1.0 - 18.5 / z.height * 2.0,
                                  z.aspect());
                     return s;
                 },
             .tune = [](render::RenderSettings& s) { s.minmax.epipoleAngle = 0.0; }});
        // On the outermost column of pixel centres, and on the screen's edge (half a pixel
        // outside the centres: the rows switch from the full circle to an arc there).
        add({.name = "epipole_edge_pixel_point", .make = [](const Size& z) {
                 scene::Scene s = windowRoom();
                 aimEpipoleAt(s, 1.0 - 1.0 / z.width, 0.2, z.aspect());
                 return s;
             }});
        add({.name = "epipole_edge_point", .make = [](const Size& z) {
                 scene::Scene s = windowRoom();
                 aimEpipoleAt(s, 1.0, 0.2, z.aspect());
                 return s;
             }});
        add({.name = "epipole_edge_directional", .make = [](const Size& z) {
                 scene::Scene s = canopy();
                 aimEpipoleAt(s, 0.3, 1.0, z.aspect());
                 return s;
             }});
        // The shipped colonnade: just above the top edge (NDC (-0.05, 1.26)).
        add({.name = "epipole_off_screen_spot", .make = [](const Size&) { return colonnade(); }});
        add({.name = "epipole_far_point", .make = [](const Size& z) {
                 scene::Scene s = windowRoom();
                 aimEpipoleAt(s, 4.0, 0.5, z.aspect());
                 return s;
             }});
        // The shipped canopy: NDC (-3.4, 10.5).
        add({.name = "epipole_far_directional", .make = [](const Size&) { return canopy(); }});
        // The light behind the eye: every beta > pi/2.
        add({.name = "epipole_behind_point", .make = [](const Size& z) {
                 scene::Scene s = behindWindow();
                 aimAntiEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});
        add({.name = "epipole_behind_off_screen_point", .make = [](const Size& z) {
                 scene::Scene s = behindWindow();
                 aimAntiEpipoleAt(s, 1.5, 0.0, z.aspect());
                 return s;
             }});
        add({.name = "epipole_behind_spot", .make = [](const Size& z) {
                 scene::Scene s = behindWall();
                 aimAntiEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});
        add({.name = "epipole_behind_directional", .make = [](const Size& z) {
                 scene::Scene s = canopy();
                 aimAntiEpipoleAt(s, 0.2, 0.1, z.aspect());
                 return s;
             }});
        // Light travelling parallel to the image plane: the epipole at infinity.
        add({.name = "epipole_infinity_directional", .make = [](const Size&) {
                 scene::Scene s = canopy();
                 s.light.direction =
                     glm::normalize(-0.87 * s.camera.up + 0.5 * cameraRight(s.camera));
                 scene::validateScene(s);
                 return s;
             }});
        // A point light in the camera's image plane through the eye.
        add({.name = "epipole_infinity_point", .make = [](const Size&) {
                 scene::Scene s = windowRoom();
                 s.light.position =
                     s.camera.position + 0.6 * cameraRight(s.camera) + 0.8 * s.camera.up;
                 scene::validateScene(s);
                 return s;
             }});

        // --- the eye next to the light (D -> 0) ---
        add({.name = "eye_near_point", .make = [](const Size&) {
                 scene::Scene s = windowRoom();
                 const glm::dvec3 d = glm::normalize(
                     s.camera.forward + 0.2 * cameraRight(s.camera) + 0.1 * s.camera.up);
                 s.light.position = s.camera.position + 1e-3 * d;
                 scene::validateScene(s);
                 return s;
             }});
        // The eye exactly at the light: D = 0, so the epipolar frame is undefined (D is clamped
        // to 1e-6 of the scene's size, l falls back to the camera's up) and 1/d^2 is infinite
        // at the eye (the march's samples come within 1e-7 of the light: the 1e-12 clamp of
        // d^2). The true radiance diverges (the integral of ds / s^2 from 0), so the
        // reference has nothing to give: every AOV of every method must stay finite.
        add({.name = "eye_at_point_light",
             .make =
                 [](const Size&) {
                     scene::Scene s = windowRoom();
                     s.light.position = s.camera.position;
                     return s;
                 },
             .finiteOnly = true});
        // On the cone's axis 1e-3 in front of the light, looking along the beam. Every ray's
        // stretch beyond a few mm lies in gamma within D sin(beta) of pi - beta, inside the SVD
        // grid's last cell: the tail criterion (--tail-cells) marches every pixel (the tables
        // gave 4.0% here, 9.3% in the next case).
        add({.name = "eye_near_spot_inside", .make = [](const Size& z) {
                 scene::Scene s = colonnade();
                 s.light.position = s.camera.position - 1e-3 * s.light.direction;
                 aimAntiEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});
        // 1e-3 behind the light (outside the cone), looking along the beam.
        add({.name = "eye_near_spot_outside", .make = [](const Size& z) {
                 scene::Scene s = colonnade();
                 s.light.position = s.camera.position + 1e-3 * s.light.direction;
                 aimEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});
        // A flashlight: the eye 1 m behind the spot light, looking along its beam. The rays'
        // tails (s ~ 1 / sigma_t = 20 m) lie within 0.05 sin(beta) of pi - beta (4.9% without
        // the tail criterion, which marches the pixels whose attenuation changes there).
        add({.name = "flashlight_spot", .make = [](const Size& z) {
                 scene::Scene s = colonnade();
                 s.camera.position = s.light.position - 1.0 * s.light.direction;
                 aimEpipoleAt(s, 0.0, 0.0, z.aspect());
                 return s;
             }});

        // The eye inside the projector's beam (0.4 rad off its axis, inner cone 0.44) 6 m
        // from the light, looking back at it: every ray starts in the textured light.
        add({.name = "eye_in_projector_cone",
             .make = [](const Size&) { return eyeAroundSpotAxis(projector(), 6.0, 0.40); },
             .why = kAngular,
             .remedy = steps4096});

        // --- optical depth sigma_t D (albedo 0.8; directional: sigma_t zfar) and sigma_s = 0 ---
        add({.name = "depth_0_point",
             .make = [](const Size&) { return withDepth(windowRoom(), 0); }});
        add({.name = "depth_1e-6_point",
             .make = [](const Size&) { return withDepth(windowRoom(), 1e-6); }});
        add({.name = "depth_1_point",
             .make = [](const Size&) { return withDepth(windowRoom(), 1); }});
        add({.name = "depth_20_point",
             .make = [](const Size&) { return withDepth(windowRoom(), 20); }});
        add({.name = "depth_80_point",
             .make = [](const Size&) { return withDepth(windowRoom(), 80); },
             .why = kDense,
             .remedy =
                 [](render::RenderSettings& s) {
                     s.minmax.gridBeta = s.minmax.gridGamma = 256;
                     s.minmax.terms = 16;
                 }});
        add({.name = "depth_1e-6_spot",
             .make = [](const Size&) { return withDepth(colonnade(), 1e-6); }});
        add({.name = "depth_20_spot",
             .make = [](const Size&) { return withDepth(colonnade(), 20); }});
        // sigma_t = 0 under a directional light: the closed-form lit runs divide by sigma_t.
        add({.name = "depth_0_directional",
             .make = [](const Size&) { return withDepth(canopy(), 0); }});
        add({.name = "depth_1e-6_directional",
             .make = [](const Size&) { return withDepth(canopy(), 1e-6); }});
        add({.name = "depth_80_directional",
             .make = [](const Size&) { return withDepth(canopy(), 80); },
             .why = kDenseDirectional,
             .remedy =
                 [](render::RenderSettings& s) {
                     s.minmax.columns = 4095;
                     s.steps = 4096;
                 }});
        add({.name = "sigma_s_0_point", .make = [](const Size&) {
                 scene::Scene s = windowRoom();
                 s.medium->sigmaS = glm::dvec3(0.0);
                 s.medium->sigmaA = glm::dvec3(0.06);
                 return s;
             }});

        // --- phase function ---
        add({.name = "g_-0.9_point",
             .make = [](const Size&) { return withG(windowRoom(), -0.9); },
             .why = kBackward,
             .remedy = [](render::RenderSettings& s) { s.minmax.terms = 0; },
             .reportedResidual = 0.05});
        add({.name = "g_0_point", .make = [](const Size&) { return withG(windowRoom(), 0.0); }});
        add({.name = "g_0.5_point", .make = [](const Size&) { return withG(windowRoom(), 0.5); }});
        add({.name = "g_0.9_point", .make = [](const Size&) { return withG(windowRoom(), 0.9); }});
        add({.name = "g_0.9_spot", .make = [](const Size&) { return withG(colonnade(), 0.9); }});
        add({.name = "g_0.9_directional",
             .make = [](const Size&) { return withG(canopy(), 0.9); }});

        // --- ray lengths ---
        // The camera tilted up: the top of the image sees over the wall to the far plane.
        add({.name = "far_plane_spot", .make = [](const Size& z) {
                 scene::Scene s = colonnade();
                 aimDirectionAt(s.camera, s.camera.forward, 0.0, -0.9, z.aspect());
                 return s;
             }});
        // No geometry: every ray to the far plane, every row of S entirely lit.
        add({.name = "far_plane_unshadowed", .make = [](const Size&) { return unshadowed(); }});
        add({.name = "near_zero_rays_point",
             .make = [](const Size&) { return closeUp(LightType::Point); }});
        add({.name = "near_zero_rays_spot",
             .make = [](const Size&) { return closeUp(LightType::Spot); }});
        add({.name = "near_zero_rays_directional",
             .make = [](const Size&) { return closeUp(LightType::Directional); }});

        // --- occluders and rows ---
        add({.name = "one_texel_occluder_point",
             .make = [](const Size&) { return oneTexel(LightType::Point); },
             .without = [](const Size&) { return withoutGeometry(oneTexel(LightType::Point)); }});
        add({.name = "one_texel_occluder_spot",
             .make = [](const Size&) { return oneTexel(LightType::Spot); },
             .without = [](const Size&) { return withoutGeometry(oneTexel(LightType::Spot)); }});
        add({.name = "dense_grate_spot",
             .make = [](const Size&) { return denseGrateScene(LightType::Spot, 160, 0.008); },
             .why = kGrate,
             .remedy = steps4096,
             .boundHitsExpected = true});
        add({.name = "dense_grate_point",
             .make = [](const Size&) { return denseGrateScene(LightType::Point, 160, 0.012); },
             .why = kGrate,
             .remedy = steps4096});
        // The directional map spans the whole 12 m floor: the 1 cm bars are about a texel.
        add({.name = "dense_grate_directional", .make = [](const Size&) {
                 return denseGrateScene(LightType::Directional, 160, 0.01);
             }});
        // Camera outside the cone: many rows of S miss the map entirely (S = 0); the slices
        // through the colonnade's wall (epipole_off_screen_spot) are entirely shadowed.
        add({.name = "rows_unlit_projector",
             .make = [](const Size&) { return projector(); },
             .why = kAngular,
             .remedy = steps4096});

        // --- image, map and table sizes ---
        add({.name = "size_1x1_point",
             .make = [](const Size&) { return windowRoom(); },
             .size = {1, 1}});
        add({.name = "size_3x7_point",
             .make = [](const Size&) { return windowRoom(); },
             .size = {3, 7}});
        add({.name = "size_1000x10_point",
             .make = [](const Size&) { return windowRoom(); },
             .why = kWide,
             .remedy =
                 [](render::RenderSettings& s) {
                     s.minmax.terms = 0;
                     s.steps = 4096;
                 },
             .size = {1000, 10},
             .reportedResidual = 0.03});
        add({.name = "size_3x7_spot",
             .make = [](const Size&) { return projector(); },
             .why = kTinySampled,
             .size = {3, 7}});
        add({.name = "size_1x1_directional",
             .make = [](const Size&) { return canopy(); },
             .why = kOnePixel,
             .remedy =
                 [](render::RenderSettings& s) {
                     s.minmax.columns = 4095;
                     s.steps = 4096;
                 },
             .size = {1, 1}});
        add({.name = "npot_map_777_slices_333_point",
             .make = [](const Size&) { return windowRoom(); },
             .tune =
                 [](render::RenderSettings& s) {
                     s.shadowSize = 777;
                     s.minmax.slices = 333;
                     s.minmax.columns = 777;
                 }});
        add({.name = "npot_map_333_slices_777_spot",
             .make = [](const Size&) { return projector(); },
             .why = kAngular,
             .remedy = steps4096,
             .tune =
                 [](render::RenderSettings& s) {
                     s.shadowSize = 333;
                     s.minmax.slices = 777;
                     s.minmax.columns = 333;
                 }});
        add({.name = "npot_map_777_slices_333_directional",
             .make = [](const Size&) { return canopy(); },
             .tune =
                 [](render::RenderSettings& s) {
                     s.shadowSize = 777;
                     s.minmax.slices = 333;
                     s.minmax.columns = 555;
                 }});

        // --- scene scale (optical depths kept) ---
        add({.name = "scale_1e-3_point",
             .make = [](const Size&) { return scaledBy(windowRoom(), 1e-3); },
             .unscaled = windowRoom,
             .scale = 1e-3});
        add({.name = "scale_1e4_point",
             .make = [](const Size&) { return scaledBy(windowRoom(), 1e4); },
             .unscaled = windowRoom,
             .scale = 1e4});
        add({.name = "scale_1e4_spot",
             .make = [](const Size&) { return scaledBy(projector(), 1e4); },
             .why = kAngular,
             .unscaled = projector,
             .scale = 1e4});
        add({.name = "scale_1e-3_directional",
             .make = [](const Size&) { return scaledBy(canopy(), 1e-3); },
             .unscaled = canopy,
             .scale = 1e-3});
        add({.name = "scale_1e4_directional",
             .make = [](const Size&) { return scaledBy(canopy(), 1e4); },
             .unscaled = canopy,
             .scale = 1e4});
        return l;
    }();
    return list;
}

// gtest prints a failing case by its name, not its bytes.
void PrintTo(const StabilityCase& c, std::ostream* os) {
    *os << c.name;
}

class Stability : public GpuTest, public ::testing::WithParamInterface<StabilityCase> {};

struct MethodRun {
    const char* label;
    render::Method method;
    fg::PassForm path;
    double bound;
    double remedyBound;
    /// Min-max with epipolar sampling at the balanced preset's spacing: its scatter only, its
    /// error and scaling; the bound's own checks belong to the walk's run (a sample that hits
    /// the bound hands its pixels their own walks, so the bound moves which pixels interpolate).
    bool sampled = false;
};

// The balanced preset's spacing (render/quality.cpp).
const double kSampleSpacing =
    render::qualitySettings(render::Method::Minmax, render::Quality::Balanced)
        .sampleSpacing.value();

TEST_P(Stability, FiniteAccurateAndBounded) {
    const StabilityCase& c = GetParam();
    MeasuredError measured{0.0, 0.0};
    if (!c.finiteOnly) {
        const auto found = measuredErrors().find(c.name);
        ASSERT_NE(found, measuredErrors().end()) << "no measured error for the case";
        measured = found->second;
    }
    // A case without a reason keeps the method's default bound as its ceiling.
    const bool reasoned = std::string(c.why).size() > 0;
    const auto boundFor = [reasoned](double error, double ceiling) {
        return reasoned ? boundFromMeasured(error) : std::min(boundFromMeasured(error), ceiling);
    };
    const double minmaxBound = boundFor(measured.minmax, kMinmax);
    const double sampledBound = boundFor(measured.minmaxSampled, kMinmax);
    const double raymarchBound = boundFor(measured.raymarch, kRaymarch);
    ASSERT_TRUE(reasoned || (measured.minmax < kMinmax && measured.raymarch < kRaymarch))
        << "a case measured beyond the default bounds needs a reason";
    const scene::Scene scene = c.make(c.size);
    render::Renderer renderer(context(), scene);
    const auto settings = [&](render::Method method, render::Aov aov, fg::PassForm path,
                              bool sampled = false) {
        render::RenderSettings s = settingsFor(method, c.size.width, c.size.height, aov, path);
        s.minmax.sampleSpacing = sampled ? kSampleSpacing : 0.0;
        if (c.tune) {
            c.tune(s);
        }
        return s;
    };
    FloatImage reference = FloatImage::make(c.size.width, c.size.height, {"R", "G", "B"});
    if (!c.finiteOnly) {
        reference =
            renderer.render(settings(render::Method::Reference, render::Aov::Scatter, {})).image;
        ASSERT_EQ(countNonFinite(reference), 0u) << "the CPU reference";
    }
    const bool black = std::all_of(reference.data.begin(), reference.data.end(),
                                   [](float v) { return v == 0.0f; });
    std::vector<std::pair<std::string, FloatImage>> images{{"reference", reference}};

    std::string line = fmt::format("CASE {} {}x{}:", c.name, c.size.width, c.size.height);
    // The renders of the same case in another form: the unscaled scene, the scene without its
    // feature. Each method's scatter of it is compared with this case's.
    std::optional<scene::Scene> unscaledScene, withoutScene;
    std::unique_ptr<render::Renderer> unscaledRenderer, withoutRenderer;
    if (c.unscaled) {
        unscaledScene = c.unscaled();
        unscaledRenderer = std::make_unique<render::Renderer>(context(), *unscaledScene);
        const FloatImage unscaledReference =
            unscaledRenderer->render(settings(render::Method::Reference, render::Aov::Scatter, {}))
                .image;
        const double referenceScaleError =
            compareImages(scaled(reference, 1.0 / radianceScale(scene, c.scale)), unscaledReference)
                .relativeL1;
        EXPECT_LT(referenceScaleError, kScaleDigits) << "the reference against the unscaled one";
        line += fmt::format(" reference_scales {:.3g}", referenceScaleError);
    }
    if (c.without) {
        withoutScene = c.without(c.size);
        withoutRenderer = std::make_unique<render::Renderer>(context(), *withoutScene);
    }

    const MethodRun runs[] = {
        {"minmax", render::Method::Minmax, fg::PassForm::Fragment, minmaxBound, kMinmax},
        {"minmax_sampled", render::Method::Minmax, fg::PassForm::Fragment, sampledBound, kMinmax,
         true},
        {"raymarch_fragment", render::Method::Raymarch, fg::PassForm::Fragment, raymarchBound,
         kRaymarch},
        {"raymarch_compute", render::Method::Raymarch, fg::PassForm::Compute, raymarchBound,
         kRaymarch},
    };
    for (const MethodRun& run : runs) {
        for (const render::Aov aov :
             {render::Aov::Final, render::Aov::Transmittance, render::Aov::Scatter}) {
            if (run.sampled && aov != render::Aov::Scatter) {
                continue;
            }
            const render::FrameResult frame =
                renderer.render(settings(run.method, aov, run.path, run.sampled));
            EXPECT_EQ(countNonFinite(frame.image), 0u)
                << run.label << " " << render::toString(aov) << ": NaN or Inf";
            // The transmittance is exp(-sigma_t d): its frame runs no scattering pass.
            if (run.method == render::Method::Raymarch) {
                EXPECT_EQ(bool(ranInForm(frame, "raymarch", run.path)),
                          aov != render::Aov::Transmittance)
                    << run.label << " " << render::toString(aov);
            }
            if (aov == render::Aov::Transmittance) {
                const auto [lo, hi] =
                    std::minmax_element(frame.image.data.begin(), frame.image.data.end());
                EXPECT_GE(*lo, 0.0f) << run.label << " transmittance";
                EXPECT_LE(*hi, 1.0f) << run.label << " transmittance";
            }
            if (aov != render::Aov::Scatter) {
                continue;
            }
            images.emplace_back(run.label, frame.image);
            if (!c.finiteOnly) {
                const ImageDiff diff = compareImages(frame.image, reference);
                if (black) {
                    EXPECT_EQ(diff.maxAbs, 0.0) << run.label << ": the reference is black";
                } else {
                    EXPECT_LT(diff.relativeL1, run.bound) << run.label << " against the reference";
                }
                line += fmt::format(" {} {:.3g}", run.label, diff.relativeL1);
                if (unscaledRenderer) {
                    // scaleScene(k) multiplies the radiance by radianceScale(k): undo it.
                    const FloatImage unscaled =
                        unscaledRenderer->render(settings(run.method, aov, run.path, run.sampled))
                            .image;
                    const double scaleError =
                        compareImages(scaled(frame.image, 1.0 / radianceScale(scene, c.scale)),
                                      unscaled)
                            .relativeL1;
                    EXPECT_LT(scaleError, kScaleDigits)
                        << run.label << " against the unscaled scene";
                    line += fmt::format(" (scales {:.3g})", scaleError);
                }
                if (withoutRenderer && !run.sampled) {
                    const double withoutError =
                        compareImages(
                            withoutRenderer->render(settings(run.method, aov, run.path)).image,
                            reference)
                            .relativeL1;
                    EXPECT_GT(withoutError, run.bound)
                        << run.label << ": the bound does not see the feature the case is about";
                    line += fmt::format(" (without {:.3g})", withoutError);
                }
                if (c.remedy && !black && run.bound > run.remedyBound &&
                    run.path == fg::PassForm::Fragment && !run.sampled) {
                    render::RenderSettings s = settings(run.method, aov, run.path);
                    c.remedy(s);
                    const double remedied =
                        compareImages(renderer.render(s).image, reference).relativeL1;
                    EXPECT_LT(remedied, run.remedyBound) << run.label << " with the remedy";
                    line += fmt::format(" (remedy {:.3g})", remedied);
                }
            }
            if (run.method != render::Method::Minmax || !scene.medium || run.sampled) {
                continue;
            }
            // Bound hits: as the case expects, and none unreported.
            ASSERT_TRUE(frame.minmax.has_value());
            const render::MinmaxReport& report = *frame.minmax;
            if (c.boundHitsExpected) {
                EXPECT_GT(report.boundHits, 0u) << "the case should reach --max-iterations";
            } else {
                EXPECT_EQ(report.boundHits, 0u) << "bound hits at the default --max-iterations";
            }
            render::RenderSettings unbounded = settings(run.method, aov, run.path);
            unbounded.minmax.maxIterations = 65536;
            const render::FrameResult free = renderer.render(unbounded);
            ASSERT_TRUE(free.minmax.has_value());
            EXPECT_EQ(free.minmax->boundHits, 0u) << "65536 iterations finish every walk";
            size_t changedUnreported = 0;
            for (size_t p = 0; p < report.pixels; ++p) {
                for (size_t ch = 0; report.status[p] != 2 && ch < 3; ++ch) {
                    changedUnreported +=
                        frame.image.data[p * 3 + ch] != free.image.data[p * 3 + ch] ? 1 : 0;
                }
            }
            EXPECT_EQ(changedUnreported, 0u)
                << "samples that the bound changed but the report calls finished";
            EXPECT_GE(report.residual, c.reportedResidual) << "the SVD residual is reported";
            line += fmt::format(" [terms {} residual {:.2g} hits {} marched {}]", report.terms,
                                report.residual, report.boundHits, report.marchedPixels);
        }
    }
    std::cout << line << "\n";
    if (HasFailure()) {
        const std::filesystem::path out =
            std::filesystem::path(VOLSHADOW_BINARY_DIR) / "stability-output";
        std::filesystem::create_directories(out);
        for (const auto& [label, image] : images) {
            writeImage(out / fmt::format("{}_{}.exr", c.name, label), image);
        }
        std::cout << "images in " << out << "\n";
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, Stability, ::testing::ValuesIn(cases()), [](const auto& p) {
    // gtest names allow letters, digits and '_': "g_-0.9" becomes "g_m0p9".
    std::string name;
    for (const char ch : std::string(p.param.name)) {
        name += ch == '-' ? 'm' : ch == '.' ? 'p' : ch;
    }
    return name;
});

}  // namespace
}  // namespace vs::test::stability
