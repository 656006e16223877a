// A GPU test that makes a synchronization hazard on purpose. ctest runs it as
// gpu.validation_message_fails_the_run with WILL_FAIL: the shared fixture must turn the
// message into a failed test and a non-zero exit, or the harness could not be trusted.

#include "gpu/gpu_fixture.hpp"
#include "gpu/provoke.hpp"

namespace vs::test {
namespace {

class DeliberateError : public GpuTest {};

TEST_F(DeliberateError, SyncHazardFailsTheTest) {
    provokeSyncHazard(context());
}

}  // namespace
}  // namespace vs::test
