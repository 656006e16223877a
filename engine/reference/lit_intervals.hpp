#pragma once
// Finding where a camera ray is lit: interval bookkeeping, and the sampling + bisection search
// for visibilities that only answer point queries.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "reference/visibility.hpp"

namespace vs::reference {

/// Sorted, disjoint union of `intervals` clipped to [lo, hi]; empty and touching pieces merged.
std::vector<Interval> mergeIntervals(std::vector<Interval> intervals, double lo, double hi);

/// [lo, hi] minus the union of `covered`.
std::vector<Interval> complementIntervals(std::vector<Interval> covered, double lo, double hi);

struct LitSearchOptions {
    uint32_t minSamples = 8192;          ///< at least this many equal steps over the ray
    uint32_t maxSamples = 1u << 20;      ///< never more steps than this (caps tiny hinted steps)
    double transitionTolerance = 1e-10;  ///< bracket width, relative to min(ray, light distance)
};

struct LitSearch {
    std::vector<Interval> lit;       ///< sorted, disjoint
    std::vector<Interval> brackets;  ///< final bracket of each located transition
    uint32_t samples = 0;            ///< point queries made, bisection included
};

/// Samples V along origin + s dir, s in [0, distance], with steps of min(distance / minSamples,
/// visibility.sampleSpacing) (but at least distance / maxSamples), and bisects each change of
/// V to a bracket no wider than transitionTolerance * min(distance, distance to the light);
/// the transition is placed at the bracket's midpoint. `lightPosition` (point and spot) makes
/// the bracket width relative to the distance from the light, where the integrand peaks.
/// Changes of V that start and end inside one step are not seen.
LitSearch searchLitIntervals(const Visibility& visibility, const glm::dvec3& origin,
                             const glm::dvec3& dir, double distance,
                             const std::optional<glm::dvec3>& lightPosition,
                             const LitSearchOptions& options);

}  // namespace vs::reference
