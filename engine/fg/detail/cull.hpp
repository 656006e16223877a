#pragma once
// compile() step 2: removes passes that contribute to no output.

#include "fg/detail/graph.hpp"

namespace vs::fg::detail {

/// Filament-style reference counting from the outputs back. Fills plan.alive and
/// plan.culled (with a reason a person can act on) from plan.versions.
void cull(const Declarations& decl, Plan& plan);

}  // namespace vs::fg::detail
