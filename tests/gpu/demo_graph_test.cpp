// The frame graph end to end on lavapipe: pattern -> blur-x -> blur-y, once with fragment
// passes and once with compute passes. Both forms must give the same pixels, the blur must
// really have run (against a CPU blur of the CPU pattern), and validation must stay silent.

#include <cmath>

#include "fg/frame_graph.hpp"
#include "fg/vulkan_backend.hpp"
#include "gpu/gpu_fixture.hpp"
#include "passes/demo/demo_passes.hpp"
#include "vk/image.hpp"

namespace vs::test {
namespace {

constexpr uint32_t kWidth = 67;  // not a multiple of the compute group size
constexpr uint32_t kHeight = 45;

std::vector<float> renderDemo(vk::Context& context, passes::DemoPasses& demo, fg::PassForm form,
                              std::string* dump = nullptr) {
    vk::Image output(context, {.width = kWidth, .height = kHeight},
                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    fg::FrameGraph graph;
    const fg::ImageHandle target =
        graph.importImage("output", output.physical(), fg::access::kNone, fg::access::kTransferSrc);
    const fg::ImageHandle pattern = demo.addPattern(graph, kWidth, kHeight, form);
    const fg::ImageHandle blurredX =
        demo.addBlur(graph, pattern, kWidth, kHeight, passes::BlurAxis::X, form);
    (void)demo.addBlur(graph, blurredX, kWidth, kHeight, passes::BlurAxis::Y, form, target);
    // A pass nobody reads: compile must cull it, so it never runs.
    (void)demo.addPattern(graph, kWidth, kHeight, form, {}, 40.0f, "unused-pattern");
    graph.compile();
    if (dump != nullptr) {
        *dump = graph.dumpText();
    }
    fg::TransientPool pool(context);
    const std::vector<vk::PassTime> times = fg::runGraph(context, graph, pool);
    EXPECT_EQ(times.size(), 3u);
    return vk::readbackFloats(context, output, fg::access::kTransferSrc);
}

// The same math as shaders/demo/demo.glsl, on the CPU.
std::vector<float> cpuDemo() {
    auto pattern = [](int x, int y, int c) {
        x = std::clamp(x, 0, int(kWidth) - 1);
        y = std::clamp(y, 0, int(kHeight) - 1);
        const double u = (x + 0.5) / kWidth;
        const double v = (y + 0.5) / kHeight;
        const double frequency = 40.0;
        switch (c) {
            case 0:
                return 0.5 + 0.5 * std::cos(frequency * std::hypot(u - 0.5, v - 0.5));
            case 1:
                return (u * frequency * 0.25 - std::floor(u * frequency * 0.25)) >= 0.5 ? 1.0 : 0.0;
            case 2:
                return v;
            default:
                return 1.0;
        }
    };
    std::vector<double> weights;
    double total = 0;
    for (int i = -4; i <= 4; ++i) {
        weights.push_back(std::exp(-0.5 * i * i / 4.0));
        total += weights.back();
    }
    std::vector<double> blurX(size_t(kWidth) * kHeight * 4);
    for (int y = 0; y < int(kHeight); ++y) {
        for (int x = 0; x < int(kWidth); ++x) {
            for (int c = 0; c < 4; ++c) {
                double sum = 0;
                for (int i = -4; i <= 4; ++i) {
                    sum += weights[i + 4] / total * pattern(x + i, y, c);
                }
                blurX[(size_t(y) * kWidth + x) * 4 + c] = sum;
            }
        }
    }
    std::vector<float> out(blurX.size());
    for (int y = 0; y < int(kHeight); ++y) {
        for (int x = 0; x < int(kWidth); ++x) {
            for (int c = 0; c < 4; ++c) {
                double sum = 0;
                for (int i = -4; i <= 4; ++i) {
                    const int yy = std::clamp(y + i, 0, int(kHeight) - 1);
                    sum += weights[i + 4] / total * blurX[(size_t(yy) * kWidth + x) * 4 + c];
                }
                out[(size_t(y) * kWidth + x) * 4 + c] = float(sum);
            }
        }
    }
    return out;
}

class DemoGraph : public GpuTest {};

TEST_F(DemoGraph, FragmentAndComputeFormsGiveTheSamePixels) {
    passes::DemoPasses demo(context());
    std::string fragmentDump;
    const std::vector<float> fragment =
        renderDemo(context(), demo, fg::PassForm::Fragment, &fragmentDump);
    const std::vector<float> compute = renderDemo(context(), demo, fg::PassForm::Compute);
    ASSERT_EQ(fragment.size(), compute.size());
    ASSERT_EQ(fragment.size(), size_t(kWidth) * kHeight * 4);
    // Same math, same texel-centre reads: only rounding in the exp() of the weights and the
    // order of float sums may differ between the two JIT-compiled forms.
    constexpr float kFormTolerance = 1e-5f;
    double maxDifference = 0;
    for (size_t i = 0; i < fragment.size(); ++i) {
        ASSERT_TRUE(std::isfinite(fragment[i]) && std::isfinite(compute[i])) << "texel " << i / 4;
        maxDifference = std::max(maxDifference, double(std::abs(fragment[i] - compute[i])));
    }
    EXPECT_LE(maxDifference, kFormTolerance);
    EXPECT_NE(fragmentDump.find("pattern"), std::string::npos);
}

TEST_F(DemoGraph, BlurMatchesACpuBlurOfTheCpuPattern) {
    passes::DemoPasses demo(context());
    const std::vector<float> gpu = renderDemo(context(), demo, fg::PassForm::Fragment);
    const std::vector<float> cpu = cpuDemo();
    ASSERT_EQ(gpu.size(), cpu.size());
    // The stripes' step() edge can land on a texel centre in float on one side and double
    // on the other; every other texel agrees to float rounding.
    size_t mismatches = 0;
    for (size_t i = 0; i < gpu.size(); ++i) {
        if (std::abs(gpu[i] - cpu[i]) > 1e-4f) {
            ++mismatches;
        }
    }
    EXPECT_LE(mismatches, gpu.size() / 200) << "texels differing from the CPU blur";
}

}  // namespace
}  // namespace vs::test
