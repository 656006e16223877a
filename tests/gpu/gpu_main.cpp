// The GPU test harness: one lavapipe context with the validation layer and synchronization
// validation for the whole run; any validation message during a test fails that test.

#include <gtest/gtest.h>

#include "gpu/gpu_fixture.hpp"

namespace vs::test {

namespace {
std::unique_ptr<vk::Context> gContext;

}  // namespace

vk::Context& gpuContext() {
    if (!gContext) {
        gContext = std::make_unique<vk::Context>(vk::ContextOptions{.validate = true});
    }
    return *gContext;
}

void GpuTest::SetUp() {
    vk::Context& context = gpuContext();
    ASSERT_TRUE(context.validationEnabled());
    context.validationLog().clear();
}

void GpuTest::TearDown() {
    const std::vector<std::string> messages = gpuContext().validationLog().messages();
    for (const std::string& message : messages) {
        ADD_FAILURE() << "validation message: " << message;
    }
    gpuContext().validationLog().clear();
}

}  // namespace vs::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    const int result = RUN_ALL_TESTS();
    vs::test::gContext.reset();
    return result;
}
