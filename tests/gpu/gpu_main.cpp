// The GPU test harness: one lavapipe context with the validation layer and synchronization
// validation for the whole run. A validation message during a test fails that test; one while
// the context is created fails the test that created it; one while it is destroyed after the
// last test (objects never destroyed) is printed and makes the binary exit non-zero. Shared by
// the gpu, image, stability and canary binaries.

#include <cstdio>

#include <gtest/gtest.h>

#include "gpu/gpu_fixture.hpp"

namespace vs::test {

namespace {
// Declared before the context so that it outlives it: the context's destruction reports here.
vk::ValidationLog gLog;
std::unique_ptr<vk::Context> gContext;
// Messages from the creation of the instance and the device, until a test has reported them.
std::vector<std::string> gCreationMessages;

}  // namespace

vk::Context& gpuContext() {
    if (!gContext) {
        gContext =
            std::make_unique<vk::Context>(vk::ContextOptions{.validate = true, .log = &gLog});
        gCreationMessages = gLog.messages();
        gLog.clear();
    }
    return *gContext;
}

void GpuTest::SetUp() {
    vk::Context& context = gpuContext();
    ASSERT_TRUE(context.validationEnabled());
    for (const std::string& message : gCreationMessages) {
        ADD_FAILURE() << "validation message at context creation: " << message;
    }
    gCreationMessages.clear();
    context.validationLog().clear();
}

void GpuTest::TearDown() {
    const std::vector<std::string> messages = gpuContext().validationLog().messages();
    for (const std::string& message : messages) {
        ADD_FAILURE() << "validation message: " << message;
    }
    gpuContext().validationLog().clear();
}

/// Destroys the context and returns how many validation messages its destruction caused,
/// printing each.
size_t destroyContextAndCountMessages() {
    std::fflush(stdout);  // gtest's summary before the teardown's messages
    gContext.reset();
    const std::vector<std::string> messages = gLog.messages();
    for (const std::string& message : messages) {
        std::fprintf(stderr, "validation message at teardown: %s\n", message.c_str());
    }
    return messages.size();
}

}  // namespace vs::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    const int result = RUN_ALL_TESTS();
    const size_t teardownMessages = vs::test::destroyContextAndCountMessages();
    if (teardownMessages > 0) {
        std::fprintf(stderr, "FAILED: %zu validation message(s) while the context was destroyed\n",
                     teardownMessages);
        return 1;
    }
    return result;
}
