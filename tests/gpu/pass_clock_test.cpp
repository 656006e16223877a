// fg::PassClock::Wall (the bench's clock on lavapipe): every pass of the frame submitted alone
// and timed by the wall clock. It must time the same passes in the same order as the GPU
// timestamps do, one submission each, and render the same image.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "gpu/gpu_fixture.hpp"
#include "image/compare.hpp"
#include "render/renderer.hpp"
#include "support/shipped_scenes.hpp"

namespace vs::test {
namespace {

class PassClock : public GpuTest {};

std::vector<std::string> namesOf(const std::vector<vk::PassTime>& passes) {
    std::vector<std::string> names;
    for (const vk::PassTime& pass : passes) {
        names.push_back(pass.name);
    }
    return names;
}

// window_room with epipolar sampling in the fragment form: its masked passes (the edge walks,
// the epipole mask and march) are the ones lavapipe's timestamps under-count.
TEST_F(PassClock, WallTimesEachPassOfTheSameFrameInASubmissionOfItsOwn) {
    const scene::Scene scene = shipped("window_room.gltf");
    render::Renderer renderer(context(), scene);
    render::RenderSettings s;
    s.width = 96;
    s.height = 72;
    s.method = render::Method::Minmax;
    s.minmax.sampleSpacing = 4.0;
    (void)renderer.render(s);  // the tables' upload, which only a first frame runs
    const render::FrameResult gpu = renderer.render(s, 1);
    s.passClock = fg::PassClock::Wall;
    const uint64_t before = context().submissions();
    const render::FrameResult wall = renderer.render(s, 1);
    const uint64_t submissions = context().submissions() - before;

    const std::vector<std::string> names = namesOf(wall.passes);
    EXPECT_EQ(names, namesOf(gpu.passes));
    for (const char* masked : {"minmax edge walks", "epipole mask", "epipole march"}) {
        EXPECT_NE(std::find(names.begin(), names.end(), masked), names.end()) << masked;
    }
    // A warm-up frame and a timed one, each a submission a pass and one for what follows the
    // last pass (the final barriers), and the image's readback.
    EXPECT_GE(submissions, 2 * (names.size() + 1));
    EXPECT_LE(submissions, 2 * (names.size() + 1) + 2);
    for (const vk::PassTime& pass : wall.passes) {
        EXPECT_TRUE(std::isfinite(pass.ms) && pass.ms > 0.0) << pass.name << ": " << pass.ms;
    }
    EXPECT_EQ(compareImages(wall.image, gpu.image).relativeL1, 0.0);
}

}  // namespace
}  // namespace vs::test
