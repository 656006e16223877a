#pragma once
// compile() step 5: synchronization2 barriers and layout transitions.

#include "fg/detail/graph.hpp"

namespace vs::fg::detail {

/// Walks plan.order tracking, per physical image (an imported image or a transient slot),
/// its layout, its last write and the reads since, and plans the barriers each pass needs
/// before it runs, then those that leave imported images in their final state. Fills
/// plan.barriers and plan.finalBarriers.
void planBarriers(const Declarations& decl, Plan& plan);

}  // namespace vs::fg::detail
