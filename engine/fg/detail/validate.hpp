#pragma once
// compile() step 1: checks what setup declared and works out who produces and who reads
// each version of each image.

#include "fg/detail/graph.hpp"
#include "fg/detail/problems.hpp"

namespace vs::fg::detail {

/// Checks handles, versions and writers, and builds the version table. Throws vs::Error
/// listing every problem found (profile problems included, see profile.hpp).
VersionTable validate(const Declarations& decl);

/// The DX9 profile of fragment-form passes and the attachment rules of all passes. Uses
/// with unknown image ids are skipped (validate reports them).
void checkPassRules(const Declarations& decl, Problems& problems);

}  // namespace vs::fg::detail
