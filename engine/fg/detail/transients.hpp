#pragma once
// compile() step 4: lifetimes, usage and physical slots of transient images.

#include "fg/detail/graph.hpp"

namespace vs::fg::detail {

/// A transient lives from the first to the last surviving pass that uses it (positions in
/// plan.order). It takes the lowest slot whose tenants all ended before it starts and whose
/// description is equal; transients no surviving pass uses get no slot. Fills
/// plan.transients, plan.slots and plan.slotOf.
void assignTransients(const Declarations& decl, Plan& plan);

}  // namespace vs::fg::detail
