// Culling: passes that contribute to no output are removed, with a reason, and never run.

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

using test::RecordingBackend;

const ImageDesc kDesc{256, 256, VK_FORMAT_R16G16B16A16_SFLOAT};

// "main" renders into the imported target; the rest is whatever a test adds.
ImageHandle addMain(FrameGraph& graph, std::vector<std::string>& ran) {
    const ImageHandle target = graph.importImage("target", test::fakeImage(0, kDesc), access::kNone,
                                                 access::kSampledFragment);
    graph.addPass("main", PassForm::Fragment, [&, target](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(target, 0, LoadOp::Clear);
        return [&ran](PassContext&) { ran.push_back("main"); };
    });
    return target;
}

TEST(FrameGraphCulling, UnreadPassIsCulledAndItsExecuteNeverRuns) {
    FrameGraph graph;
    std::vector<std::string> ran;
    addMain(graph, ran);
    graph.addPass("debug-view", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(b.create("debug", kDesc), 0);
        return [&ran](PassContext&) { ran.push_back("debug-view"); };
    });
    graph.compile();

    EXPECT_EQ(graph.orderedPasses(), std::vector<std::string>{"main"});
    EXPECT_EQ(graph.culledPasses(), std::vector<std::string>{"debug-view"});
    EXPECT_EQ(graph.cullReason("debug-view"), "no pass reads \"debug\"@1 and it is not an output");
    EXPECT_EQ(graph.cullReason("main"), "");

    RecordingBackend backend(graph);
    graph.execute(backend);
    EXPECT_EQ(ran, std::vector<std::string>{"main"});
    for (const std::string& call : backend.calls) {
        EXPECT_EQ(call.find("debug"), std::string::npos) << call;
    }
}

TEST(FrameGraphCulling, ChainFeedingNothingIsCulledBackToFront) {
    FrameGraph graph;
    std::vector<std::string> ran;
    addMain(graph, ran);
    ImageHandle a;
    ImageHandle bOut;
    graph.addPass("blurX", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        a = b.writeColor(b.create("blurX", kDesc), 0);
        return [&ran](PassContext&) { ran.push_back("blurX"); };
    });
    graph.addPass("blurY", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        b.read(a, access::kSampledFragment);
        bOut = b.writeColor(b.create("blurY", kDesc), 0);
        return [&ran](PassContext&) { ran.push_back("blurY"); };
    });
    graph.addPass("histogram", PassForm::Compute, [&](PassBuilder& b) -> ExecuteFn {
        b.read(bOut, access::kSampledCompute);
        (void)b.write(b.create("bins", kDesc), access::kStorageWriteCompute);
        return [&ran](PassContext&) { ran.push_back("histogram"); };
    });
    graph.compile();

    EXPECT_EQ(graph.orderedPasses(), std::vector<std::string>{"main"});
    EXPECT_EQ(graph.culledPasses(), (std::vector<std::string>{"blurX", "blurY", "histogram"}));
    EXPECT_EQ(graph.cullReason("histogram"), "no pass reads \"bins\"@1 and it is not an output");
    EXPECT_EQ(graph.cullReason("blurY"), "its only reader \"histogram\" was culled");
    EXPECT_EQ(graph.cullReason("blurX"), "its only reader \"blurY\" was culled");

    RecordingBackend backend(graph);
    graph.execute(backend);
    EXPECT_EQ(ran, std::vector<std::string>{"main"});
}

TEST(FrameGraphCulling, ReasonNamesEveryCulledReader) {
    FrameGraph graph;
    std::vector<std::string> ran;
    addMain(graph, ran);
    ImageHandle shared;
    graph.addPass("source", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        shared = b.writeColor(b.create("shared", kDesc), 0);
        (void)b.writeColor(b.create("extra", kDesc), 1);
        return {};
    });
    for (const char* name : {"reader-a", "reader-b"}) {
        graph.addPass(name, PassForm::Fragment, [&, name](PassBuilder& b) -> ExecuteFn {
            b.read(shared, access::kSampledFragment);
            (void)b.writeColor(b.create(std::string(name) + "-out", kDesc), 0);
            return {};
        });
    }
    graph.compile();
    EXPECT_EQ(graph.cullReason("source"),
              "its readers \"reader-a\", \"reader-b\" were culled; no pass reads \"extra\"@1 and "
              "it is not an output");
}

TEST(FrameGraphCulling, PassThatWritesNothingIsCulled) {
    FrameGraph graph;
    std::vector<std::string> ran;
    const ImageHandle target = addMain(graph, ran);
    graph.addPass("peek", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        b.read(target.next(), access::kSampledFragment);
        return [&ran](PassContext&) { ran.push_back("peek"); };
    });
    graph.compile();
    EXPECT_EQ(graph.culledPasses(), std::vector<std::string>{"peek"});
    EXPECT_NE(graph.cullReason("peek").find("writes nothing and has no side effect"),
              std::string::npos);
}

TEST(FrameGraphCulling, SideEffectPinsThePassAndWhatItReads) {
    FrameGraph graph;
    std::vector<std::string> ran;
    addMain(graph, ran);
    ImageHandle stats;
    graph.addPass("measure", PassForm::Compute, [&](PassBuilder& b) -> ExecuteFn {
        stats = b.write(b.create("stats", kDesc), access::kStorageWriteCompute);
        return [&ran](PassContext&) { ran.push_back("measure"); };
    });
    graph.addPass("readback", PassForm::Compute, [&](PassBuilder& b) -> ExecuteFn {
        b.read(stats, access::kTransferSrc);
        b.sideEffect();
        return [&ran](PassContext&) { ran.push_back("readback"); };
    });
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"main", "measure", "readback"}));
    EXPECT_TRUE(graph.culledPasses().empty());

    RecordingBackend backend(graph);
    graph.execute(backend);
    EXPECT_EQ(ran, (std::vector<std::string>{"main", "measure", "readback"}));
}

TEST(FrameGraphCulling, MarkOutputKeepsTheWriterAndItsProducers) {
    for (const bool mark : {false, true}) {
        SCOPED_TRACE(mark ? "marked" : "not marked");
        FrameGraph graph;
        std::vector<std::string> ran;
        addMain(graph, ran);
        ImageHandle depth;
        ImageHandle linear;
        graph.addPass("depth", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
            depth = b.writeDepth(b.create("depth", {256, 256, VK_FORMAT_D32_SFLOAT}));
            return {};
        });
        graph.addPass("linearize", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
            b.read(depth, access::kSampledFragment);
            linear = b.writeColor(b.create("linear", {256, 256, VK_FORMAT_R32_SFLOAT}), 0);
            return {};
        });
        if (mark) {
            graph.markOutput(linear);
        }
        graph.compile();
        if (mark) {
            EXPECT_EQ(graph.orderedPasses(),
                      (std::vector<std::string>{"main", "depth", "linearize"}));
        } else {
            EXPECT_EQ(graph.culledPasses(), (std::vector<std::string>{"depth", "linearize"}));
        }
    }
}

TEST(FrameGraphCulling, AnEarlierWriteOfAnImportedImageIsKeptByTheLaterOne) {
    // The last version of an imported image is its output; a pass that writes an earlier
    // version survives because the later writer continues it.
    FrameGraph graph;
    const ImageHandle img = graph.importImage("accum", test::fakeImage(0, kDesc), access::kNone,
                                              access::kSampledFragment);
    graph.addPass("first", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(img, 0, LoadOp::Clear);
        return {};
    });
    graph.addPass("second", PassForm::Fragment, [&](PassBuilder& b) -> ExecuteFn {
        (void)b.writeColor(img.next(), 0, LoadOp::Load);
        return {};
    });
    graph.compile();
    EXPECT_EQ(graph.orderedPasses(), (std::vector<std::string>{"first", "second"}));
}

}  // namespace
}  // namespace vs::fg
