// Barrier planning: synchronization2 barriers and layout transitions between passes.

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

using test::barrierStrings;

const ImageDesc kDesc{256, 256, VK_FORMAT_R16G16B16A16_SFLOAT};
const Access kPresent{VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                      "present"};

ImageHandle importTarget(FrameGraph& graph, const std::string& name, uint32_t n,
                         const Access& final = access::kNone) {
    return graph.importImage(name, test::fakeImage(n, kDesc), access::kNone, final);
}

using Strings = std::vector<std::string>;

// Only the barriers on image `name`.
Strings barriersOn(const FrameGraph& graph, const std::string& pass, const std::string& name) {
    Strings out;
    for (const std::string& b : barrierStrings(graph, graph.barriersBefore(pass))) {
        if (b.rfind("\"" + name + "\"", 0) == 0) {
            out.push_back(b);
        }
    }
    return out;
}

TEST(FrameGraphBarriers, SampleAfterRender) {
    FrameGraph graph;
    const ImageHandle target = importTarget(graph, "target", 0, access::kSampledFragment);
    ImageHandle color;
    graph.addPass("render", PassForm::Fragment, [&](PassBuilder& b) {
        color = b.writeColor(b.create("color", kDesc), 0, LoadOp::Clear);
        return ExecuteFn{};
    });
    graph.addPass("sample", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(color, access::kSampledFragment);
        (void)b.writeColor(target, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(barrierStrings(graph, graph.barriersBefore("render")),
              Strings{"\"color\" UNDEFINED -> COLOR_ATTACHMENT  none:none -> "
                      "color-output:color-read|color-write"});
    EXPECT_EQ(barrierStrings(graph, graph.barriersBefore("sample")),
              (Strings{"\"color\" COLOR_ATTACHMENT -> SHADER_READ_ONLY  color-output:color-write "
                       "-> fragment:sampled-read",
                       "\"target\" UNDEFINED -> COLOR_ATTACHMENT  none:none -> "
                       "color-output:color-read|color-write"}));
    EXPECT_EQ(barrierStrings(graph, graph.finalBarriers()),
              Strings{"\"target\" COLOR_ATTACHMENT -> SHADER_READ_ONLY  color-output:color-write "
                      "-> fragment:sampled-read"});
}

TEST(FrameGraphBarriers, RenderAfterSampleWaitsForTheReader) {
    FrameGraph graph;
    const ImageHandle img = importTarget(graph, "img", 0);
    const ImageHandle out = importTarget(graph, "out", 1);
    graph.addPass("draw", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(img, 0, LoadOp::Clear);
        return ExecuteFn{};
    });
    graph.addPass("sample", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(img.next(), access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.addPass("redraw", PassForm::Fragment, [&](PassBuilder& b) {
        (void)b.writeColor(img.next(), 0, LoadOp::Load);
        return ExecuteFn{};
    });
    graph.compile();
    // The source scope holds the fragment stage: the write must not start before the reads
    // of the sampling pass (and its layout transition) are done.
    EXPECT_EQ(barrierStrings(graph, graph.barriersBefore("redraw")),
              Strings{"\"img\" SHADER_READ_ONLY -> COLOR_ATTACHMENT  "
                      "fragment|color-output:color-write -> color-output:color-read|color-write"});
    EXPECT_TRUE(graph.finalBarriers().empty());  // kNone asks for no final state
}

TEST(FrameGraphBarriers, ReadersInDifferentStagesEachGetTheWrite) {
    FrameGraph graph;
    ImageHandle color;
    graph.addPass("render", PassForm::Fragment, [&](PassBuilder& b) {
        color = b.writeColor(b.create("color", kDesc), 0);
        return ExecuteFn{};
    });
    const struct {
        const char* pass;
        PassForm form;
        Access read;
    } readers[] = {
        {"fragment-reader", PassForm::Fragment, access::kSampledFragment},
        {"compute-reader", PassForm::Compute, access::kSampledCompute},
        {"second-fragment-reader", PassForm::Fragment, access::kSampledFragment},
        {"vertex-reader", PassForm::Fragment, access::kSampledVertex},
    };
    uint32_t n = 0;
    for (const auto& r : readers) {
        const ImageHandle out = importTarget(graph, std::string(r.pass) + "-out", n++);
        graph.addPass(r.pass, r.form, [&, out](PassBuilder& b) {
            b.read(color, r.read);
            if (r.form == PassForm::Compute) {
                (void)b.write(out, access::kStorageWriteCompute);
            } else {
                (void)b.writeColor(out, 0);
            }
            return ExecuteFn{};
        });
    }
    graph.compile();
    EXPECT_EQ(barriersOn(graph, "fragment-reader", "color"),
              Strings{"\"color\" COLOR_ATTACHMENT -> SHADER_READ_ONLY  color-output:color-write "
                      "-> fragment:sampled-read"});
    // Same layout, but the compute stage has not seen the write yet; the source scope also
    // holds the fragment stage, which the layout transition was ordered before.
    EXPECT_EQ(barriersOn(graph, "compute-reader", "color"),
              Strings{"\"color\" SHADER_READ_ONLY -> SHADER_READ_ONLY  "
                      "fragment|color-output:color-write -> compute:sampled-read"});
    EXPECT_EQ(barriersOn(graph, "second-fragment-reader", "color"), Strings{});
    EXPECT_EQ(barriersOn(graph, "vertex-reader", "color"),
              Strings{"\"color\" SHADER_READ_ONLY -> SHADER_READ_ONLY  "
                      "fragment|color-output:color-write -> vertex:sampled-read"});
}

TEST(FrameGraphBarriers, ComputeStorageWriteThenFragmentSample) {
    FrameGraph graph;
    const ImageHandle target = importTarget(graph, "target", 0);
    ImageHandle field;
    graph.addPass("simulate", PassForm::Compute, [&](PassBuilder& b) {
        field = b.write(b.create("field", {64, 64, VK_FORMAT_R32_SFLOAT}),
                        access::kStorageWriteCompute);
        return ExecuteFn{};
    });
    graph.addPass("shade", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(field, access::kSampledFragment);
        (void)b.writeColor(target, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(barrierStrings(graph, graph.barriersBefore("simulate")),
              Strings{"\"field\" UNDEFINED -> GENERAL  none:none -> compute:storage-write"});
    EXPECT_EQ(barriersOn(graph, "shade", "field"),
              Strings{"\"field\" GENERAL -> SHADER_READ_ONLY  compute:storage-write -> "
                      "fragment:sampled-read"});
}

TEST(FrameGraphBarriers, MipChainPassLeavesItsExitState) {
    FrameGraph graph;
    const ImageHandle out = importTarget(graph, "out", 0);
    const ImageHandle outCompute = importTarget(graph, "out-compute", 1);
    const ImageDesc mipDesc{256, 256, VK_FORMAT_R32G32_SFLOAT, 9};
    ImageHandle mips;
    graph.addPass("base", PassForm::Fragment, [&](PassBuilder& b) {
        mips = b.write(b.create("mips", mipDesc), access::kColorAttachment);
        return ExecuteFn{};
    });
    // Renders level i from level i-1 and moves each level to SHADER_READ_ONLY itself.
    graph.addPass("minmax", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(mips, access::kSampledFragment);
        mips = b.write(mips, access::kColorAttachment, access::kSampledFragment);
        return ExecuteFn{};
    });
    graph.addPass("march", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(mips, access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.addPass("march-compute", PassForm::Compute, [&](PassBuilder& b) {
        b.read(mips, access::kSampledCompute);
        (void)b.write(outCompute, access::kStorageWriteCompute);
        return ExecuteFn{};
    });
    graph.compile();
    // The image enters the pass in the write's layout; the pass owns the level transitions.
    EXPECT_EQ(barrierStrings(graph, graph.barriersBefore("minmax")),
              Strings{"\"mips\" COLOR_ATTACHMENT -> COLOR_ATTACHMENT  color-output:color-write -> "
                      "fragment|color-output:sampled-read|color-read|color-write"});
    // The pass made its writes visible to fragment sampling: no barrier for that...
    EXPECT_EQ(barriersOn(graph, "march", "mips"), Strings{});
    // ...but compute has not seen them.
    EXPECT_EQ(barriersOn(graph, "march-compute", "mips"),
              Strings{"\"mips\" SHADER_READ_ONLY -> SHADER_READ_ONLY  "
                      "fragment|color-output:color-write -> compute:sampled-read"});
    EXPECT_NE(graph.dumpText().find("  write \"mips\"@1 -> @2  color-attachment COLOR_ATTACHMENT  "
                                    "exit sampled-fragment SHADER_READ_ONLY\n"),
              std::string::npos)
        << graph.dumpText();
}

TEST(FrameGraphBarriers, ImportedImagesEndInTheirFinalState) {
    FrameGraph graph;
    const ImageHandle swap = importTarget(graph, "swap", 0, kPresent);
    const ImageHandle lut = graph.importImage("lut", test::fakeImage(1, kDesc),
                                              access::kTransferDst, access::kSampledFragment);
    graph.importImage("history", test::fakeImage(2, kDesc), access::kSampledFragment,
                      access::kTransferDst);
    graph.importImage("untouched", test::fakeImage(3, kDesc), access::kTransferDst,
                      access::kTransferDst);
    graph.addPass("draw", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(lut, access::kSampledFragment);
        (void)b.writeColor(swap, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(barrierStrings(graph, graph.barriersBefore("draw")),
              (Strings{"\"lut\" TRANSFER_DST -> SHADER_READ_ONLY  transfer:transfer-write -> "
                       "fragment:sampled-read",
                       "\"swap\" UNDEFINED -> COLOR_ATTACHMENT  none:none -> "
                       "color-output:color-read|color-write"}));
    // "lut" already is in its final state and visible to it, and so is "untouched"; "history"
    // was never used but must still move, after the reads it had before the frame.
    EXPECT_EQ(barrierStrings(graph, graph.finalBarriers()),
              (Strings{"\"swap\" COLOR_ATTACHMENT -> PRESENT_SRC  color-output:color-write -> "
                       "none:none",
                       "\"history\" SHADER_READ_ONLY -> TRANSFER_DST  fragment:none -> "
                       "transfer:transfer-write"}));
}

TEST(FrameGraphBarriers, ReusedSlotWaitsForThePreviousTenant) {
    FrameGraph graph;
    const ImageHandle out = importTarget(graph, "out", 0);
    ImageHandle t1;
    ImageHandle t2;
    ImageHandle t3;
    ImageHandle t4;
    graph.addPass("a", PassForm::Fragment, [&](PassBuilder& b) {
        t1 = b.writeColor(b.create("t1", kDesc), 0);
        return ExecuteFn{};
    });
    graph.addPass("b", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(t1, access::kSampledFragment);
        t2 = b.writeColor(b.create("t2", kDesc), 0);
        return ExecuteFn{};
    });
    graph.addPass("c", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(t2, access::kSampledFragment);
        t3 = b.writeColor(b.create("t3", kDesc), 0);
        return ExecuteFn{};
    });
    graph.addPass("d", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(t3, access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.addPass("unused", PassForm::Fragment, [&](PassBuilder& b) {
        t4 = b.writeColor(b.create("t4", kDesc), 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(graph.transientSlot(t1), 0u);
    EXPECT_EQ(graph.transientSlot(t2), 1u);
    EXPECT_EQ(graph.transientSlot(t3), 0u);  // t1 ended in "b", t3 starts in "c"
    EXPECT_EQ(graph.transientSlot(t4), std::nullopt);
    EXPECT_EQ(graph.transientSlot(out), std::nullopt);
    // Contents are discarded (UNDEFINED), but t3's first write must wait for t1's last uses.
    EXPECT_EQ(barriersOn(graph, "c", "t3"),
              Strings{"\"t3\" UNDEFINED -> COLOR_ATTACHMENT  fragment|color-output:color-write -> "
                      "color-output:color-read|color-write"});

    test::RecordingBackend backend(graph);
    graph.execute(backend);
    Strings transients;
    for (const std::string& call : backend.calls) {
        if (call.rfind("transient", 0) == 0) {
            transients.push_back(call);
        }
    }
    EXPECT_EQ(
        transients,
        (Strings{"transient slot 0: 256x256 R16G16B16A16_SFLOAT usage sampled|color-attachment",
                 "transient slot 1: 256x256 R16G16B16A16_SFLOAT usage "
                 "sampled|color-attachment"}));
}

TEST(FrameGraphBarriers, DifferentDescriptionsNeverShareASlot) {
    FrameGraph graph;
    const ImageHandle out = importTarget(graph, "out", 0);
    ImageHandle t1;
    ImageHandle t2;
    ImageHandle t3;
    graph.addPass("a", PassForm::Fragment, [&](PassBuilder& b) {
        t1 = b.writeColor(b.create("t1", kDesc), 0);
        return ExecuteFn{};
    });
    graph.addPass("b", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(t1, access::kSampledFragment);
        t2 = b.writeColor(b.create("t2", kDesc), 0);
        return ExecuteFn{};
    });
    graph.addPass("c", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(t2, access::kSampledFragment);
        t3 = b.writeColor(b.create("t3", {128, 128, VK_FORMAT_R16G16B16A16_SFLOAT}), 0);
        return ExecuteFn{};
    });
    graph.addPass("d", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(t3, access::kSampledFragment);
        (void)b.writeColor(out, 0);
        return ExecuteFn{};
    });
    graph.compile();
    EXPECT_EQ(graph.transientSlot(t3), 2u);
    EXPECT_EQ(barriersOn(graph, "c", "t3"),
              Strings{"\"t3\" UNDEFINED -> COLOR_ATTACHMENT  none:none -> "
                      "color-output:color-read|color-write"});
}

}  // namespace
}  // namespace vs::fg
