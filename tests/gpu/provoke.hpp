#pragma once
// Deliberate validation errors, for the tests that prove the harness catches them.

#include "vk/context.hpp"

namespace vs::test {

/// Two clears of one image with no barrier between them: a write-after-write hazard that
/// only synchronization validation reports (lavapipe runs in order and gets it "right").
void provokeSyncHazard(vk::Context& context);

}  // namespace vs::test
