#pragma once
// The graph printing itself: plain text for tests and logs, Graphviz DOT for a picture.

#include <string>

#include "fg/detail/graph.hpp"

namespace vs::fg::detail {

/// `plan` is null when the graph has not been compiled.
std::string dumpText(const Declarations& decl, const Plan* plan);
std::string dumpDot(const Declarations& decl, const Plan* plan);

/// One barrier as both dumps print it: `"x" OLD -> NEW  stages:access -> stages:access` (source,
/// then destination).
std::string barrierText(const Declarations& decl, const ImageBarrier& barrier);

}  // namespace vs::fg::detail
