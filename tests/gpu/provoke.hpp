#pragma once
// Deliberate validation errors, for the tests that prove the harness catches them.

#include "vk/context.hpp"

namespace vs::test {

/// Two clears of one image with no barrier between them: a write-after-write hazard that
/// only synchronization validation reports (lavapipe runs in order and gets it "right").
void provokeSyncHazard(vk::Context& context);

/// A sampler that is never destroyed: the layer reports it only when the device is destroyed,
/// after every test has finished.
void provokeLeakAtTeardown(vk::Context& context);

}  // namespace vs::test
