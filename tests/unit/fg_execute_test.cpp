// execute(): the exact sequence of backend calls, and what a pass sees of its images.

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

using test::fakeHandle;
using test::RecordingBackend;

TEST(FrameGraphExecute, RecordsBarriersPassesAndRenderingInOrder) {
    FrameGraph graph;
    RecordingBackend backend(graph);
    const ImageDesc size{640, 360, VK_FORMAT_R16G16B16A16_SFLOAT};
    const ImageHandle target =
        graph.importImage("target", test::fakeImage(0, {640, 360, VK_FORMAT_R8G8B8A8_UNORM}),
                          access::kNone, access::kSampledFragment);
    ImageHandle albedo;
    ImageHandle depth;
    ImageHandle lit;
    bool unusedRan = false;
    graph.addPass("gbuffer", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        albedo = b.create("albedo", {640, 360, VK_FORMAT_R8G8B8A8_UNORM});
        depth = b.create("depth", {640, 360, VK_FORMAT_D32_SFLOAT});
        // Depth declared first: the backend still gets colour attachments first.
        depth = b.writeDepth(depth);
        albedo = b.writeColor(albedo, 0, LoadOp::Clear);
        return [&](PassContext& ctx) {
            EXPECT_EQ(ctx.commandBuffer(), fakeHandle<VkCommandBuffer>(test::kFakeCommandBuffer));
            backend.calls.push_back("run gbuffer");
        };
    });
    graph.addPass("light", PassForm::Compute, [&](PassBuilder& b) -> ExecuteFn {
        b.read(albedo, access::kSampledCompute);
        b.read(depth, access::kSampledCompute);
        const ImageHandle created = b.create("lit", size);
        lit = b.write(created, access::kStorageWriteCompute);
        return [&, created](PassContext& ctx) {
            // Every declared version resolves to the slot's image.
            EXPECT_EQ(ctx.image(created).image, fakeHandle<VkImage>(0x102));
            EXPECT_EQ(ctx.image(lit).image, fakeHandle<VkImage>(0x102));
            EXPECT_EQ(ctx.image(albedo).view, fakeHandle<VkImageView>(0x201));
            backend.calls.push_back("run light");
        };
    });
    graph.addPass("present", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        b.read(lit, access::kSampledFragment);
        (void)b.writeColor(target, 0);
        return [&](PassContext& ctx) {
            EXPECT_EQ(ctx.image(target).view, fakeHandle<VkImageView>(0x2000));
            EXPECT_EQ(ctx.image(target.next()).image, fakeHandle<VkImage>(0x1000));
            try {
                (void)ctx.image(albedo);
                ADD_FAILURE() << "image() resolved an image the pass did not declare";
            } catch (const Error& error) {
                EXPECT_TRUE(test::contains(error.what(),
                                           "pass \"present\" asked for \"albedo\"@1 at execute "
                                           "time, but its setup did not declare that version"));
            }
            backend.calls.push_back("run present");
        };
    });
    graph.addPass("unused", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        b.read(lit, access::kSampledFragment);
        (void)b.writeColor(b.create("nobody-reads-this", size), 0);
        return [&](PassContext&) { unusedRan = true; };
    });
    graph.compile();
    graph.execute(backend);

    EXPECT_FALSE(unusedRan);
    const std::vector<std::string> expected{
        "transient slot 0: 640x360 D32_SFLOAT usage sampled|depth-attachment",
        "transient slot 1: 640x360 R8G8B8A8_UNORM usage sampled|color-attachment",
        "transient slot 2: 640x360 R16G16B16A16_SFLOAT usage sampled|storage",
        "barriers [\"depth\" UNDEFINED -> DEPTH_ATTACHMENT  none:none -> "
        "early-tests|late-tests:depth-read|depth-write on 0x100] [\"albedo\" UNDEFINED -> "
        "COLOR_ATTACHMENT  none:none -> color-output:color-read|color-write on 0x101]",
        "begin fragment \"gbuffer\"",
        "begin rendering color0=0x201(clear) depth=0x200(clear)",
        "run gbuffer",
        "end rendering",
        "end \"gbuffer\"",
        "barriers [\"albedo\" COLOR_ATTACHMENT -> SHADER_READ_ONLY  color-output:color-write -> "
        "compute:sampled-read on 0x101] [\"depth\" DEPTH_ATTACHMENT -> SHADER_READ_ONLY  "
        "early-tests|late-tests:depth-write -> compute:sampled-read on 0x100] [\"lit\" "
        "UNDEFINED -> GENERAL  none:none -> compute:storage-write on 0x102]",
        "begin compute \"light\"",
        "run light",
        "end \"light\"",
        "barriers [\"lit\" GENERAL -> SHADER_READ_ONLY  compute:storage-write -> "
        "fragment:sampled-read on 0x102] [\"target\" UNDEFINED -> COLOR_ATTACHMENT  none:none "
        "-> color-output:color-read|color-write on 0x1000]",
        "begin fragment \"present\"",
        "begin rendering color0=0x2000(dont-care)",
        "run present",
        "end rendering",
        "end \"present\"",
        "barriers [\"target\" COLOR_ATTACHMENT -> SHADER_READ_ONLY  color-output:color-write -> "
        "fragment:sampled-read on 0x1000]",
    };
    EXPECT_EQ(backend.calls, expected);
}

TEST(FrameGraphExecute, RunsAgainWithFreshTransientsEachTime) {
    FrameGraph graph;
    const ImageHandle out =
        graph.importImage("out", test::fakeImage(0, {8, 8}), access::kNone, access::kNone);
    int runs = 0;
    graph.addPass("only", PassForm::Compute, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.write(out, access::kStorageWriteCompute);
        return [&](PassContext&) { ++runs; };
    });
    graph.compile();
    RecordingBackend first(graph);
    graph.execute(first);
    RecordingBackend second(graph);
    graph.execute(second);
    EXPECT_EQ(runs, 2);
    EXPECT_EQ(first.calls, second.calls);
}

TEST(FrameGraphExecute, PassWithoutExecuteFunctionStillBeginsAndEnds) {
    FrameGraph graph;
    const ImageHandle out =
        graph.importImage("out", test::fakeImage(0, {8, 8}), access::kNone, access::kNone);
    graph.addPass("clear", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(out, 0, LoadOp::Clear);
        return ExecuteFn{};
    });
    graph.compile();
    RecordingBackend backend(graph);
    graph.execute(backend);
    EXPECT_EQ(backend.calls, (std::vector<std::string>{
                                 "barriers [\"out\" UNDEFINED -> COLOR_ATTACHMENT  "
                                 "none:none -> color-output:color-read|color-write on "
                                 "0x1000]",
                                 "begin fragment \"clear\"", "begin rendering color0=0x2000(clear)",
                                 "end rendering", "end \"clear\""}));
}

TEST(FrameGraphExecute, RenderingIntoACubeFaceLevelPassesTheSubresource) {
    FrameGraph graph;
    ImageHandle cube;
    graph.addPass("face", PassForm::Fragment, [&](PassBuilder& b) {
        cube = b.writeColor(b.create("cube", {64, 64, VK_FORMAT_R16G16B16A16_SFLOAT, 3, 6, true}),
                            0, LoadOp::Clear, {}, 2, 3);
        return ExecuteFn{};
    });
    graph.markOutput(cube);
    graph.compile();
    RecordingBackend backend(graph);
    graph.execute(backend);
    ASSERT_EQ(backend.calls.size(), 6u);
    EXPECT_EQ(backend.calls[3], "begin rendering color0=0x200(clear)@level2/layer3");
    EXPECT_NE(graph.dumpText().find("[color 0, clear, level 2 layer 3]"), std::string::npos)
        << graph.dumpText();
}

}  // namespace
}  // namespace vs::fg

namespace vs::fg {
namespace {

// The clocks' names are defined once (kPassClocks): both command lines and the --timings JSON
// read and print them through these.
TEST(PassClockNames, EachClockRoundTripsThroughItsName) {
    EXPECT_EQ(passClockNames(), (std::vector<std::string>{"gpu", "wall"}));
    for (const PassClock clock : {PassClock::Gpu, PassClock::Wall}) {
        EXPECT_EQ(passClockNamed(toString(clock)), clock) << toString(clock);
    }
    EXPECT_EQ(toString(PassClock::Wall), "wall");
    EXPECT_FALSE(passClockNamed("Wall").has_value()) << "names are exact";
    EXPECT_FALSE(passClockNamed("").has_value());
}

}  // namespace
}  // namespace vs::fg
