// Continuity (label `stability-heavy`, algorithm.md section 11: "small camera or light moves
// must change the image a little, not a lot"). Each sweep moves the camera or the light in
// small steps that carry (a) the epipole across the screen edge, (b) the light across the
// camera's image plane (the epipole through infinity), (c) the eye into and out of a spot
// cone. The truth of every frame is the CPU reference on the same shadow map. Per step, the
// change of the scatter image (relative L1 between neighbouring frames) of min-max and of the
// 256-step ray march must stay within kFollow times the truth's change plus a floor, so no step
// jumps (pops) where the true image does not; per frame, each method's error against the truth
// must stay within the sweep's own bound, so a frozen, black or drifting image fails too.
//
// Image size: VOLSHADOW_SWEEP_SIZE (WxH), default 32x24 for CI. Full size:
//   VOLSHADOW_SWEEP_SIZE=128x96 ctest --test-dir build -L stability-heavy --output-on-failure
// The per-frame bounds are measured at 32x24; at another size only the continuity is checked.

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "scene/scene_validation.hpp"
#include "stability/stability_support.hpp"
#include "support/measured_bound.hpp"

namespace vs::test::stability {
namespace {

constexpr uint32_t kSteps = 20;  ///< steps per sweep (kSteps + 1 frames)
constexpr uint32_t kDefaultWidth = 32;
constexpr uint32_t kDefaultHeight = 24;

struct Changes {
    std::vector<double> truth, minmax, raymarch;     ///< per step
    std::vector<double> minmaxError, raymarchError;  ///< per frame, against the truth
    bool defaultSize = true;                         ///< rendered at 32x24
};

// Renders frame(k, aspect) for k = 0..kSteps and returns the per-step changes and the
// per-frame errors.
Changes sweep(const char* name, const std::function<scene::Scene(uint32_t, double)>& frame) {
    uint32_t width = 0, height = 0;
    sweepSize(width, height, kDefaultWidth, kDefaultHeight);
    const double aspect = double(width) / double(height);
    FloatImage previous[3];
    Changes changes;
    changes.defaultSize = width == kDefaultWidth && height == kDefaultHeight;
    std::vector<double>* series[3] = {&changes.truth, &changes.minmax, &changes.raymarch};
    for (uint32_t k = 0; k <= kSteps; ++k) {
        const scene::Scene scene = frame(k, aspect);
        render::Renderer renderer(gpuContext(), scene);
        const render::RenderSettings settings[3] = {
            settingsFor(render::Method::Reference, width, height),
            settingsFor(render::Method::Minmax, width, height),
            settingsFor(render::Method::Raymarch, width, height)};
        for (int m = 0; m < 3; ++m) {
            FloatImage image = renderer.render(settings[m]).image;
            EXPECT_EQ(countNonFinite(image), 0u) << name << " frame " << k << " method " << m;
            if (k > 0) {
                series[m]->push_back(frameChange(previous[m], image));
            }
            if (m > 0) {
                (m == 1 ? changes.minmaxError : changes.raymarchError)
                    .push_back(compareImages(image, previous[0]).relativeL1);
            }
            previous[m] = std::move(image);
        }
    }
    std::cout << name << " (" << width << "x" << height << ") per-step change, truth / minmax / "
              << "raymarch 256, and the error of the step's second frame:\n";
    for (size_t i = 0; i < changes.truth.size(); ++i) {
        std::cout << fmt::format("  step {:2d}: {:.4f} {:.4f} {:.4f}   error {:.4f} {:.4f}\n", i,
                                 changes.truth[i], changes.minmax[i], changes.raymarch[i],
                                 changes.minmaxError[i + 1], changes.raymarchError[i + 1]);
    }
    std::cout << fmt::format(
        "  worst error over the frames: minmax {:.4g}, raymarch {:.4g}\n",
        *std::max_element(changes.minmaxError.begin(), changes.minmaxError.end()),
        *std::max_element(changes.raymarchError.begin(), changes.raymarchError.end()));
    return changes;
}

// A step's change may exceed the true change by this factor plus kFloor; a pop (one step
// whose image jumps) exceeds the true change by the jump. Measured at 32x24 against the CPU
// reference: min-max's change is within 1.13 times the true change on every step of every
// sweep, the 256-step march's within 1.25 (both in the directional sweep, whose shafts alias
// the march's steps and the h-columns; elsewhere 1.06 and 1.11). The floor, a third of the
// smallest true per-step change (1.3%), covers steps that barely move the image.
// docs/numerics.md, "Continuity".
constexpr double kFollow = 1.3;
constexpr double kFloor = 0.005;

/// The worst per-frame error of one sweep at 32x24 (relative L1 against the CPU reference over
/// its 21 frames), measured; the bounds are boundFromMeasured() of these. A frozen frame (off
/// by the sweep's per-step change, >= 1.3%) or a black one (100%) is far outside.
struct FrameErrors {
    double minmax;
    double raymarch;
};

void expectContinuousAndAccurate(const char* name, const Changes& c, const FrameErrors& measured) {
    for (size_t i = 0; i < c.truth.size(); ++i) {
        const double allowed = kFollow * c.truth[i] + kFloor;
        EXPECT_LE(c.minmax[i], allowed) << name << ": min-max jumps at step " << i;
        EXPECT_LE(c.raymarch[i], allowed) << name << ": ray march jumps at step " << i;
    }
    if (!c.defaultSize) {
        return;
    }
    for (size_t k = 0; k < c.minmaxError.size(); ++k) {
        EXPECT_LE(c.minmaxError[k], boundFromMeasured(measured.minmax))
            << name << ": min-max frame " << k << " against the CPU reference";
        EXPECT_LE(c.raymarchError[k], boundFromMeasured(measured.raymarch))
            << name << ": ray march frame " << k << " against the CPU reference";
    }
}

class Sweep : public GpuTest {};

// (a) The camera turned so that the point light's epipole is at the screen's right edge, and
// the light moved (at its distance from the eye) so that the epipole runs from NDC x = 0.90 to
// 1.10 (y = 0.2): across the edge, where the rows switch from the full circle of alpha to an
// arc.
TEST_F(Sweep, EpipoleAcrossTheScreenEdge) {
    const Changes c = sweep("epipole across the edge", [](uint32_t k, double aspect) {
        scene::Scene s = shipped("window_room.gltf");
        aimEpipoleAt(s, 1.0, 0.2, aspect);
        const double tanY = std::tan(0.5 * s.camera.yfov);
        const double x = 0.90 + 0.01 * k;
        s.light.position =
            s.camera.position +
            lightDistance(s) *
                glm::normalize(s.camera.forward + x * tanY * aspect * cameraRight(s.camera) +
                               0.2 * tanY * s.camera.up);
        scene::validateScene(s);
        return s;
    });
    expectContinuousAndAccurate("epipole across the edge", c, {0.0056, 0.00404});
}

// (b) A point light moving along the view direction through the plane of the eye: the
// epipole runs off to infinity and comes back from the other side as the anti-epipole.
TEST_F(Sweep, PointLightAcrossTheImagePlane) {
    const Changes c = sweep("point light across the image plane", [](uint32_t k, double) {
        scene::Scene s = shipped("window_room.gltf");
        const double t = -0.20 + 0.02 * k;
        s.light.position = s.camera.position + 0.6 * cameraRight(s.camera) + 0.8 * s.camera.up +
                           t * s.camera.forward;
        scene::validateScene(s);
        return s;
    });
    expectContinuousAndAccurate("point light across the image plane", c, {0.00535, 2.34e-5});
}

// (b) The sun's direction tilting through the image plane (epipole at infinity at k = 10).
TEST_F(Sweep, DirectionalLightAcrossTheImagePlane) {
    const Changes c = sweep("directional light across the image plane", [](uint32_t k, double) {
        scene::Scene s = shipped("canopy.gltf");
        const double t = -0.20 + 0.02 * k;
        s.light.direction = glm::normalize(-0.87 * s.camera.up + 0.5 * cameraRight(s.camera) +
                                           t * s.camera.forward);
        scene::validateScene(s);
        return s;
    });
    expectContinuousAndAccurate("directional light across the image plane", c, {0.0155, 0.0242});
}

// (c) The eye moving across the projector's cone (inner 0.44, outer 0.5 rad), 6 m from the
// light and looking at it: from 0.40 rad off the axis (inside the beam) to 0.52 (outside).
TEST_F(Sweep, EyeAcrossTheSpotCone) {
    const Changes c = sweep("eye across the spot cone", [](uint32_t k, double) {
        return eyeAroundSpotAxis(shipped("projector.gltf"), 6.0, 0.40 + 0.006 * k);
    });
    expectContinuousAndAccurate("eye across the spot cone", c, {0.00735, 0.0261});
}

}  // namespace
}  // namespace vs::test::stability
