// The DX9 profile of fragment-form passes (../shared/design/dx9-profile.md): compile()
// refuses what SM3-class hardware cannot do, and accepts the same declarations in compute.

#include <gtest/gtest.h>

#include "fg_test_support.hpp"

namespace vs::fg {
namespace {

using test::compileError;
using test::contains;

const ImageDesc kDesc{256, 256, VK_FORMAT_R16G16B16A16_SFLOAT};

// One pass of `form` whose setup is `declare`; its output is kept by a side effect.
std::string compileOnePass(PassForm form, const std::function<void(PassBuilder&)>& declare) {
    FrameGraph graph;
    graph.addPass("effect", form, [&](PassBuilder& b) {
        declare(b);
        b.sideEffect();
        return ExecuteFn{};
    });
    return compileError(graph);
}

TEST(FrameGraphProfile, FragmentPassStorageWriteRefused) {
    const auto declare = [](PassBuilder& b) {
        (void)b.write(b.create("volume", kDesc), access::kStorageWriteCompute);
    };
    const std::string message = compileOnePass(PassForm::Fragment, declare);
    EXPECT_TRUE(contains(message,
                         "fragment pass \"effect\" writes \"volume\"@0 with storage "
                         "access (storage-write)"));
    EXPECT_TRUE(contains(message, "use a compute pass"));
    EXPECT_EQ(compileOnePass(PassForm::Compute, declare), "compiled");
}

// A transfer pass (the upload of a frame's tables) copies and does nothing else.
TEST(FrameGraphProfile, TransferPassOnlyCopies) {
    EXPECT_EQ(compileOnePass(PassForm::Transfer,
                             [](PassBuilder& b) {
                                 (void)b.write(b.create("table", kDesc), access::kTransferDst);
                             }),
              "compiled");
    EXPECT_TRUE(contains(compileOnePass(PassForm::Transfer,
                                        [](PassBuilder& b) {
                                            b.read(b.create("table", kDesc),
                                                   access::kSampledFragment);
                                        }),
                         "transfer pass \"effect\" uses \"table\"@0 in stage fragment; a "
                         "transfer pass only copies"));
    EXPECT_TRUE(contains(
        compileOnePass(PassForm::Transfer,
                       [](PassBuilder& b) { (void)b.writeColor(b.create("table", kDesc), 0); }),
        "transfer pass \"effect\" declares 1 attachment(s)"));
}

TEST(FrameGraphProfile, FragmentPassShaderWriteInGeneralRefused) {
    // A storage write spelled with the legacy bits and fragment-stage only.
    const Access sneaky{VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_WRITE_BIT,
                        VK_IMAGE_LAYOUT_GENERAL, "shader-write-fragment"};
    EXPECT_TRUE(contains(
        compileOnePass(PassForm::Fragment,
                       [&](PassBuilder& b) { (void)b.write(b.create("img", kDesc), sneaky); }),
        "fragment pass \"effect\" writes \"img\"@0 with storage access "
        "(shader-write)"));
    const Access general{VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL,
                         "color-general"};
    EXPECT_TRUE(contains(
        compileOnePass(PassForm::Fragment,
                       [&](PassBuilder& b) { (void)b.write(b.create("img", kDesc), general); }),
        "fragment pass \"effect\" writes \"img\"@0 in layout GENERAL"));
}

TEST(FrameGraphProfile, FragmentPassIntegerRenderTargetRefused) {
    const std::string message = compileOnePass(PassForm::Fragment, [](PassBuilder& b) {
        (void)b.writeColor(b.create("mask", {256, 256, VK_FORMAT_R8_UINT}), 0);
    });
    EXPECT_TRUE(contains(message,
                         "fragment pass \"effect\" renders to \"mask\"@0 of format "
                         "R8_UINT, which the DX9 profile does not have"));
}

TEST(FrameGraphProfile, FragmentPassSamplingAnIntegerTextureRefused) {
    FrameGraph graph;
    ImageHandle ids;
    graph.addPass("make-ids", PassForm::Compute, [&](PassBuilder& b) {
        ids = b.write(b.create("ids", {64, 64, VK_FORMAT_R32_UINT}), access::kStorageWriteCompute);
        return ExecuteFn{};
    });
    graph.addPass("show", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(ids, access::kSampledFragment);
        b.sideEffect();
        return ExecuteFn{};
    });
    EXPECT_TRUE(contains(compileError(graph),
                         "fragment pass \"show\" samples \"ids\"@1 of "
                         "format R32_UINT"));
}

TEST(FrameGraphProfile, DepthAttachmentNeedsADepthFormat) {
    EXPECT_TRUE(
        contains(compileOnePass(PassForm::Fragment,
                                [](PassBuilder& b) { (void)b.writeDepth(b.create("z", kDesc)); }),
                 "fragment pass \"effect\" uses \"z\"@0 of format R16G16B16A16_SFLOAT as "
                 "depth attachment"));
}

TEST(FrameGraphProfile, ImageSideAbove4096Refused) {
    const auto declare = [](PassBuilder& b) {
        (void)b.write(b.create("huge", {8192, 8192, VK_FORMAT_R32_SFLOAT}),
                      access::kColorAttachment);
    };
    EXPECT_TRUE(contains(compileOnePass(PassForm::Fragment, declare),
                         "fragment pass \"effect\" uses \"huge\"@0 of size 8192x8192; the DX9 "
                         "profile allows no side above 4096"));
    const auto declareCompute = [](PassBuilder& b) {
        (void)b.write(b.create("huge", {8192, 8192, VK_FORMAT_R32_SFLOAT}),
                      access::kStorageWriteCompute);
    };
    EXPECT_EQ(compileOnePass(PassForm::Compute, declareCompute), "compiled");
}

TEST(FrameGraphProfile, AtMostFourColourAttachments) {
    const std::string message = compileOnePass(PassForm::Fragment, [](PassBuilder& b) {
        for (uint32_t slot = 0; slot < 5; ++slot) {
            (void)b.writeColor(b.create(fmt::format("mrt{}", slot), kDesc), slot);
        }
    });
    EXPECT_TRUE(contains(message,
                         "fragment pass \"effect\" has 5 colour attachments; the DX9 "
                         "profile allows at most 4"));
    EXPECT_TRUE(contains(message, "renders \"mrt4\"@0 to colour slot 4"));
}

TEST(FrameGraphProfile, ComputeStageInAFragmentPassRefused) {
    FrameGraph graph;
    ImageHandle img;
    graph.addPass("make", PassForm::Fragment, [&](PassBuilder& b) {
        img = b.writeColor(b.create("img", kDesc), 0);
        return ExecuteFn{};
    });
    graph.addPass("mixed", PassForm::Fragment, [&](PassBuilder& b) {
        b.read(img, access::kSampledCompute);
        b.sideEffect();
        return ExecuteFn{};
    });
    EXPECT_TRUE(
        contains(compileError(graph), "fragment pass \"mixed\" uses \"img\"@1 in stage compute"));
}

TEST(FrameGraphProfile, AttachmentRulesForEveryFragmentPass) {
    const std::string message = compileOnePass(PassForm::Fragment, [](PassBuilder& b) {
        (void)b.writeColor(b.create("a", kDesc), 0);
        (void)b.writeColor(b.create("b", kDesc), 0);
        (void)b.writeColor(b.create("small", {128, 128, VK_FORMAT_R16G16B16A16_SFLOAT}), 1);
    });
    EXPECT_TRUE(contains(message, "renders \"a\"@0 and \"b\"@0 to the same colour slot 0"));
    EXPECT_TRUE(contains(message, "renders to \"a\"@0 (256x256) and \"small\"@0 (128x128)"));
}

TEST(FrameGraphProfile, AttachmentSizeIsThatOfTheRenderedLevel) {
    const ImageDesc mips{256, 256, VK_FORMAT_R16G16B16A16_SFLOAT, 4};
    // Level 1 of a 256x256 image is 128x128, the size of the other target.
    EXPECT_EQ(
        compileOnePass(
            PassForm::Fragment,
            [&](PassBuilder& b) {
                (void)b.writeColor(b.create("mips", mips), 0, LoadOp::DontCare, {}, 1);
                (void)b.writeColor(b.create("small", {128, 128, VK_FORMAT_R16G16B16A16_SFLOAT}), 1);
            }),
        "compiled");
    EXPECT_TRUE(contains(compileOnePass(PassForm::Fragment,
                                        [&](PassBuilder& b) {
                                            (void)b.writeColor(b.create("mips", mips), 0,
                                                               LoadOp::DontCare, {}, 4);
                                        }),
                         "fragment pass \"effect\" renders to level 4 layer 0 of \"mips\"@0, "
                         "which has 4 level(s) and 1 layer(s)"));
}

}  // namespace
}  // namespace vs::fg
