// The harness must notice a validation message. These tests provoke one on purpose: a core
// validation error and a synchronization hazard (two writes with no barrier between).

#include "gpu/gpu_fixture.hpp"
#include "vk/check.hpp"
#include "vk/image.hpp"

namespace vs::test {
namespace {

// Two clears of one image with no barrier between them: a write-after-write hazard that only
// synchronization validation reports (lavapipe itself runs in order and gets it "right").
void provokeSyncHazard(vk::Context& context) {
    vk::Image image(context, {.width = 4, .height = 4},
                    VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    context.submitAndWait([&](VkCommandBuffer cmd) {
        VkImageMemoryBarrier2 toGeneral{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        toGeneral.dstStageMask = VK_PIPELINE_STAGE_2_CLEAR_BIT;
        toGeneral.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        toGeneral.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
        toGeneral.newLayout = VK_IMAGE_LAYOUT_GENERAL;
        toGeneral.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toGeneral.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        toGeneral.image = image.handle();
        toGeneral.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dependency.imageMemoryBarrierCount = 1;
        dependency.pImageMemoryBarriers = &toGeneral;
        vkCmdPipelineBarrier2(cmd, &dependency);
        const VkClearColorValue color{{1, 0, 0, 1}};
        const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_GENERAL, &color, 1, &range);
        vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_GENERAL, &color, 1, &range);
    });
}

// A zero-sized buffer breaks a core valid-usage rule.
void provokeCoreError(vk::Context& context) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    // The layer reports before the driver sees the call; the result itself does not matter.
    if (vkCreateBuffer(context.device(), &info, nullptr, &buffer) == VK_SUCCESS) {
        vkDestroyBuffer(context.device(), buffer, nullptr);
    }
}

class ValidationHarness : public GpuTest {};

TEST_F(ValidationHarness, SynchronizationHazardIsCounted) {
    provokeSyncHazard(context());
    const std::vector<std::string> messages = context().validationLog().messages();
    ASSERT_FALSE(messages.empty()) << "synchronization validation did not report a WAW hazard";
    EXPECT_NE(messages.front().find("SYNC-HAZARD-WRITE-AFTER-WRITE"), std::string::npos)
        << messages.front();
    context().validationLog().clear();  // provoked on purpose: keep this test green
}

TEST_F(ValidationHarness, CoreErrorIsCounted) {
    provokeCoreError(context());
    EXPECT_GE(context().validationLog().count(), 1u);
    context().validationLog().clear();
}

// Run by ctest as gpu.validation_message_fails_the_run with WILL_FAIL: the fixture must turn
// the message into a failed test and a non-zero exit.
TEST_F(ValidationHarness, DISABLED_DeliberateErrorFailsTheTest) { provokeSyncHazard(context()); }

}  // namespace
}  // namespace vs::test
