#pragma once
// compile() step 3: the run order of the surviving passes.

#include "fg/detail/graph.hpp"

namespace vs::fg::detail {

/// Topological order by data flow (read after write, and write after read since a new
/// version is the same physical image), ties broken by addPass order. Fills plan.order;
/// throws vs::Error naming the passes and resources of a cycle.
void order(const Declarations& decl, Plan& plan);

}  // namespace vs::fg::detail
