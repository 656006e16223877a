// Ordering: passes run in data-flow order, whatever order they were added in.

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

const ImageDesc kDesc{128, 128, VK_FORMAT_R16G16B16A16_SFLOAT};

TEST(FrameGraphOrdering, PassAddedFirstRunsAfterTheProducerAddedLater) {
    FrameGraph graph;
    const ImageHandle target = graph.importImage("target", test::fakeImage(0, kDesc), access::kNone,
                                                 access::kSampledFragment);
    ImageHandle scene;
    // The consumer names version 1 of an image that only a later pass will write.
    graph.addPass("compose", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        scene = b.create("scene", kDesc);
        b.read(scene.next(), access::kSampledFragment);
        (void)b.writeColor(target, 0);
        return {};
    });
    ImageHandle lit;
    graph.addPass("lighting", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        lit = b.writeColor(scene, 0, LoadOp::Clear);
        return {};
    });
    EXPECT_EQ(lit, scene.next());
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"lighting", "compose"}));
}

TEST(FrameGraphOrdering, ChainAddedBackwardsRunsForwards) {
    FrameGraph graph;
    const ImageHandle img = graph.importImage("img", test::fakeImage(0, kDesc), access::kNone,
                                              access::kSampledFragment);
    graph.addPass("third", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(img.next().next(), 0, LoadOp::Load);
        return {};
    });
    graph.addPass("second", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(img.next(), 0, LoadOp::Load);
        return {};
    });
    graph.addPass("first", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(img, 0, LoadOp::Clear);
        return {};
    });
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"first", "second", "third"}));
}

TEST(FrameGraphOrdering, IndependentPassesKeepAddPassOrder) {
    FrameGraph graph;
    std::vector<ImageHandle> outs;
    for (int i = 0; i < 3; ++i) {
        outs.push_back(graph.importImage(fmt::format("out{}", i), test::fakeImage(i, kDesc),
                                         access::kNone, access::kSampledFragment));
    }
    for (int i : {2, 0, 1}) {
        graph.addPass(fmt::format("pass{}", i), PassForm::Fragment, [&, i](PassBuilder& b) {
            (void)b.writeColor(outs[i], 0);
            return ExecuteFn{};
        });
    }
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"pass2", "pass0", "pass1"}));
}

TEST(FrameGraphOrdering, OverwriteWaitsForEveryReaderOfThePreviousVersion) {
    // "overwrite" is added first and depends only on "make" by data, but it writes the same
    // physical image that "sample" still reads at version 1.
    FrameGraph graph;
    const ImageHandle img = graph.importImage("img", test::fakeImage(0, kDesc), access::kNone,
                                              access::kSampledFragment);
    const ImageHandle out = graph.importImage("out", test::fakeImage(1, kDesc), access::kNone,
                                              access::kSampledFragment);
    graph.addPass("overwrite", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(img.next(), 0, LoadOp::Load);
        return ExecuteFn{};
    });
    graph.addPass("make", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(img, 0, LoadOp::Clear);
        return ExecuteFn{};
    });
    graph.addPass("sample", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(img.next(), access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"make", "sample", "overwrite"}));
}

TEST(FrameGraphOrdering, AddingAPassAfterCompileNeedsAnotherCompile) {
    FrameGraph graph;
    const ImageHandle out = graph.importImage("out", test::fakeImage(0, kDesc), access::kNone,
                                              access::kSampledFragment);
    graph.addPass("a", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_TRUE(graph.isCompiled());
    graph.addPass("b", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(out.next(), 0, LoadOp::Load);
        return ExecuteFn{};
    });
    EXPECT_FALSE(graph.isCompiled());
    EXPECT_THROW((void)graph.orderedPasses(), Error);
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"a", "b"}));
}

}  // namespace
}  // namespace vs::fg
