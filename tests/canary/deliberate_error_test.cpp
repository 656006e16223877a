// GPU tests that make validation errors on purpose. ctest runs each alone through
// canary/expect_failure.cmake, which passes only when the output names the failure and the
// binary exits non-zero: the shared harness (gpu/gpu_main.cpp) must turn a message during a
// test, and one while the context is destroyed after the last test, into a failed run, or no
// green GPU run could be trusted.

#include "gpu/gpu_fixture.hpp"
#include "gpu/provoke.hpp"

namespace vs::test {
namespace {

class DeliberateError : public GpuTest {};

TEST_F(DeliberateError, SyncHazardFailsTheTest) {
    provokeSyncHazard(context());
}

// The test itself sees no message; the layer reports the sampler when the device goes.
TEST_F(DeliberateError, LeakFailsTheRunAtTeardown) {
    provokeLeakAtTeardown(context());
}

}  // namespace
}  // namespace vs::test
