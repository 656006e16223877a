// The harness must notice a validation message. These tests provoke one on purpose: a core
// validation error and a synchronization hazard (two writes with no barrier between).

#include "gpu/gpu_fixture.hpp"
#include "gpu/provoke.hpp"
#include "vk/check.hpp"

namespace vs::test {
namespace {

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

}  // namespace
}  // namespace vs::test
