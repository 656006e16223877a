#pragma once
// Base fixture of every GPU test: a shared validated lavapipe context, and a check after each
// test that the validation layer said nothing.

#include <gtest/gtest.h>

#include "vk/context.hpp"

namespace vs::test {

/// The context shared by all GPU tests (validation and synchronization validation on).
vk::Context& gpuContext();

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    /// Fails the test for every validation message it caused.
    void TearDown() override;
    vk::Context& context() { return gpuContext(); }
};

}  // namespace vs::test
