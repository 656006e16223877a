// The graph prints itself; two representative graphs are compared with stored text under
// tests/unit/expected/ (VOLSHADOW_BLESS=1 rewrites them).

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

const ImageDesc kHdr{1280, 720, VK_FORMAT_R16G16B16A16_SFLOAT};
const ImageDesc kShadow{1024, 1024, VK_FORMAT_D32_SFLOAT};
const ImageDesc kRectified{1024, 512, VK_FORMAT_R32_SFLOAT};
const ImageDesc kMinMax{1024, 512, VK_FORMAT_R32G32_SFLOAT, 10};

// The fragment path of the volumetric effect, in miniature: shadow map, rectification, a
// min-max mip chain built by the pass itself, ray marching into the imported HDR target,
// and a debug view nobody looks at.
void buildFragmentPath(FrameGraph& graph) {
    const ImageHandle hdr =
        graph.importImage("hdr", test::fakeImage(0, kHdr), access::kNone, access::kSampledFragment);
    ImageHandle shadow;
    ImageHandle rectified;
    ImageHandle minmax;
    graph.addPass("shadow-map", PassForm::Fragment, [&](PassBuilder& b) {
        shadow = b.writeDepth(b.create("shadow", kShadow));
        return ExecuteFn{};
    });
    graph.addPass("rectify", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(shadow, access::kSampledFragment);
        rectified = b.writeColor(b.create("rectified", kRectified), 0);
        return ExecuteFn{};
    });
    graph.addPass("minmax", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(rectified, access::kSampledFragment);
        minmax = b.write(b.create("minmax", kMinMax), access::kColorAttachment,
                         access::kSampledFragment);
        return ExecuteFn{};
    });
    graph.addPass("debug-epipolar", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(rectified, access::kSampledFragment);
        (void)b.writeColor(b.create("debug", kHdr), 0);
        return ExecuteFn{};
    });
    graph.addPass("raymarch", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(minmax, access::kSampledFragment);
        b.read(shadow, access::kSampledFragment);
        (void)b.writeColor(hdr, 0, LoadOp::Clear);
        return ExecuteFn{};
    });
}

// The compute path: storage writes, a transient slot reused, a side-effect readback.
void buildComputePath(FrameGraph& graph) {
    const ImageHandle hdr =
        graph.importImage("hdr", test::fakeImage(0, kHdr), access::kNone, access::kSampledFragment);
    ImageHandle shadow;
    ImageHandle rectified;
    ImageHandle minmax;
    ImageHandle inscatter;
    ImageHandle lit;
    graph.addPass("shadow-map", PassForm::Fragment, [&](PassBuilder& b) {
        shadow = b.writeDepth(b.create("shadow", kShadow));
        return ExecuteFn{};
    });
    graph.addPass("rectify-cs", PassForm::Compute, [&](PassBuilder& b) {
        b.read(shadow, access::kSampledCompute);
        rectified = b.write(b.create("rectified", kRectified), access::kStorageWriteCompute);
        return ExecuteFn{};
    });
    graph.addPass("minmax-cs", PassForm::Compute, [&](PassBuilder& b) {
        b.read(rectified, access::kSampledCompute);
        minmax = b.write(b.create("minmax", kMinMax), access::kStorageWriteCompute);
        return ExecuteFn{};
    });
    graph.addPass("raymarch-cs", PassForm::Compute, [&](PassBuilder& b) {
        b.read(minmax, access::kSampledCompute);
        inscatter = b.write(b.create("inscatter", kRectified), access::kStorageWriteCompute);
        return ExecuteFn{};
    });
    graph.addPass("compose", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(inscatter, access::kSampledFragment);
        lit = b.writeColor(hdr, 0, LoadOp::Clear);
        return ExecuteFn{};
    });
    graph.addPass("readback", PassForm::Compute, [&](PassBuilder& b) {
        b.read(lit, access::kTransferSrc);
        b.sideEffect();
        return ExecuteFn{};
    });
    graph.addPass("debug-minmax", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(minmax, access::kSampledFragment);
        (void)b.writeColor(b.create("debug", kHdr), 0);
        return ExecuteFn{};
    });
}

TEST(FrameGraphDump, FragmentPathText) {
    FrameGraph graph;
    buildFragmentPath(graph);
    graph.compile();
    test::expectMatchesFile(graph.dumpText(), "fg_fragment_path.txt");
}

TEST(FrameGraphDump, FragmentPathDot) {
    FrameGraph graph;
    buildFragmentPath(graph);
    graph.compile();
    test::expectMatchesFile(graph.dumpDot(), "fg_fragment_path.dot");
}

TEST(FrameGraphDump, ComputePathText) {
    FrameGraph graph;
    buildComputePath(graph);
    graph.compile();
    test::expectMatchesFile(graph.dumpText(), "fg_compute_path.txt");
}

TEST(FrameGraphDump, DumpIsDeterministic) {
    FrameGraph a;
    FrameGraph b;
    buildComputePath(a);
    buildComputePath(b);
    a.compile();
    b.compile();
    EXPECT_EQ(a.dumpText(), b.dumpText());
    EXPECT_EQ(a.dumpDot(), b.dumpDot());
}

}  // namespace
}  // namespace vs::fg
