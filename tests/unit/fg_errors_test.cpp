// compile() refuses bad declarations with a message that names the pass and the resource.

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

using test::compileError;
using test::contains;

const ImageDesc kDesc{256, 256, VK_FORMAT_R16G16B16A16_SFLOAT};

ImageHandle importImage(FrameGraph& graph, const std::string& name, uint32_t n = 0) {
    return graph.importImage(name, test::fakeImage(n, kDesc), access::kNone,
                             access::kSampledFragment);
}

TEST(FrameGraphErrors, ReadOfAVersionNoPassWrites) {
    FrameGraph graph;
    const ImageHandle hdr = importImage(graph, "hdr");
    const ImageHandle out = importImage(graph, "out", 1);
    graph.addPass("tonemap", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(hdr.next(), access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "pass \"tonemap\" reads \"hdr\"@1"));
    EXPECT_TRUE(contains(message, "no pass writes that version"));
    EXPECT_FALSE(graph.isCompiled());
}

TEST(FrameGraphErrors, ReadOfANeverWrittenTransient) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    graph.addPass("blur", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(b.create("scratch", kDesc), access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "pass \"blur\" reads \"scratch\"@0"));
    EXPECT_TRUE(contains(message, "no content before its first write"));
}

TEST(FrameGraphErrors, WriteOfAVersionNoPassProduces) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    graph.addPass("late", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(out.next().next(), 0, LoadOp::Load);
        return ExecuteFn{};
    });
    EXPECT_TRUE(contains(compileError(graph),
                         "pass \"late\" writes \"out\"@2, but no pass "
                         "writes that version"));
}

TEST(FrameGraphErrors, TwoPassesWriteOneVersion) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    for (const char* name : {"first", "second"}) {
        graph.addPass(name, PassForm::Fragment, [&](PassBuilder& b) {
            (void)b.writeColor(out, 0);
            return ExecuteFn{};
        });
    }
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "passes \"first\" and \"second\" both write \"out\"@0"));
    EXPECT_TRUE(contains(message, "should write the version the earlier one returns (\"out\"@1)"));
}

TEST(FrameGraphErrors, CycleThroughReadsNamesItsPassesAndImages) {
    FrameGraph graph;
    const ImageHandle x = importImage(graph, "x", 0);
    const ImageHandle y = importImage(graph, "y", 1);
    graph.addPass("A", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(y.next(), access::kSampledFragment);
        (void)b.writeColor(x, 0);
        return ExecuteFn{};
    });
    graph.addPass("B", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(x.next(), access::kSampledFragment);
        (void)b.writeColor(y, 0);
        return ExecuteFn{};
    });
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "passes \"A\" -> \"B\" -> \"A\" form a cycle"));
    EXPECT_TRUE(contains(message, "\"B\" reads \"x\"@1, which \"A\" writes"));
    EXPECT_TRUE(contains(message, "\"A\" reads \"y\"@1, which \"B\" writes"));
}

TEST(FrameGraphErrors, CycleThroughAnOverwrite) {
    // "reader" needs y@1 from "writer", but "writer" also overwrites x@0 that "reader" reads.
    FrameGraph graph;
    const ImageHandle x = importImage(graph, "x", 0);
    const ImageHandle y = importImage(graph, "y", 1);
    graph.addPass("reader", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(x, access::kSampledFragment);
        b.read(y.next(), access::kSampledFragment);
        b.sideEffect();
        return ExecuteFn{};
    });
    graph.addPass("writer", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(x, 0);
        (void)b.writeColor(y, 1);
        return ExecuteFn{};
    });
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "form a cycle"));
    EXPECT_TRUE(contains(message, "\"writer\" overwrites \"x\"@0, which \"reader\" reads"));
    EXPECT_TRUE(contains(message, "\"reader\" reads \"y\"@1, which \"writer\" writes"));
}

TEST(FrameGraphErrors, UnknownAndInvalidHandles) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    graph.addPass("confused", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(ImageHandle{42, 0}, access::kSampledFragment);
        b.read(ImageHandle{}, access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "2 problems"));
    EXPECT_TRUE(contains(message,
                         "pass \"confused\" reads an unknown image handle (id 42, the graph has 1 "
                         "images)"));
    EXPECT_TRUE(
        contains(message, "pass \"confused\" reads an invalid (default-constructed) image handle"));
}

TEST(FrameGraphErrors, MarkOutputOfAVersionNoPassWrites) {
    FrameGraph graph;
    ImageHandle scratch;
    graph.addPass("make", PassForm::Fragment, [&](PassBuilder& b) {
        scratch = b.writeColor(b.create("scratch", kDesc), 0);
        return ExecuteFn{};
    });
    graph.markOutput(scratch.next());
    EXPECT_TRUE(contains(compileError(graph),
                         "markOutput(\"scratch\"@2) names a version that "
                         "no pass writes"));
}

TEST(FrameGraphErrors, ComputePassWithAnAttachment) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    graph.addPass("dispatch", PassForm::Compute, [&](PassBuilder& b) {
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    EXPECT_TRUE(contains(compileError(graph),
                         "compute pass \"dispatch\" declares 1 attachment(s) (first: \"out\"@0)"));
}

TEST(FrameGraphErrors, PassUsingTwoVersionsOfOneImage) {
    FrameGraph graph;
    const ImageHandle img = importImage(graph, "img");
    graph.addPass("make", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(img, 0);
        return ExecuteFn{};
    });
    graph.addPass("feedback", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(img, access::kSampledFragment);
        (void)b.writeColor(img.next(), 0);
        return ExecuteFn{};
    });
    EXPECT_TRUE(
        contains(compileError(graph), "pass \"feedback\" uses both \"img\"@0 and \"img\"@1"));
}

TEST(FrameGraphErrors, ReadsInTwoLayouts) {
    FrameGraph graph;
    const ImageHandle img = importImage(graph, "img");
    graph.addPass("confused", PassForm::Compute, [&](PassBuilder& b) {
        b.read(img, access::kSampledCompute);
        b.read(img, access::kStorageReadCompute);
        b.sideEffect();
        return ExecuteFn{};
    });
    EXPECT_TRUE(contains(compileError(graph),
                         "pass \"confused\" reads \"img\"@0 in two layouts (sampled-compute as "
                         "SHADER_READ_ONLY, storage-read-compute as GENERAL)"));
}

TEST(FrameGraphErrors, DuplicateNames) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    importImage(graph, "out", 1);
    for (int i = 0; i < 2; ++i) {
        graph.addPass("same", PassForm::Fragment, [&](PassBuilder& b) {
            b.sideEffect();
            return ExecuteFn{};
        });
    }
    (void)out;
    const std::string message = compileError(graph);
    EXPECT_TRUE(contains(message, "two images are called \"out\""));
    EXPECT_TRUE(contains(message, "two passes are called \"same\""));
}

TEST(FrameGraphErrors, SetupThatThrowsLeavesNoPassBehind) {
    FrameGraph graph;
    const ImageHandle out = importImage(graph, "out");
    EXPECT_THROW(graph.addPass("broken", PassForm::Fragment,
                               [&](PassBuilder& b) -> ExecuteFn {
                                   (void)b.create("half", kDesc);
                                   fail("setup failed");
                               }),
                 Error);
    graph.addPass("fine", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), std::vector<std::string>{"fine"});
    EXPECT_TRUE(graph.culledPasses().empty());
}

TEST(FrameGraphErrors, QueriesAndExecuteNeedACompiledGraph) {
    FrameGraph graph;
    test::RecordingBackend backend(graph);
    try {
        graph.execute(backend);
        FAIL() << "execute() ran on an uncompiled graph";
    } catch (const Error& error) {
        EXPECT_TRUE(contains(error.what(), "execute() needs a compiled graph; call compile()"));
    }
    EXPECT_THROW((void)graph.orderedPasses(), Error);
    EXPECT_THROW((void)graph.culledPasses(), Error);
    EXPECT_TRUE(backend.calls.empty());
    EXPECT_EQ(graph.dumpText(), "frame graph: not compiled (0 passes, 0 images declared)\n");
}

}  // namespace
}  // namespace vs::fg
