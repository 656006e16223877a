#pragma once
// Globally adaptive 7-point Gauss / 15-point Kronrod quadrature of an RGB integrand over a set
// of intervals, with the error estimate |K15 - G7| per channel.

#include <cstdint>
#include <functional>
#include <span>

#include <glm/glm.hpp>

#include "reference/visibility.hpp"

namespace vs::reference {

struct QuadratureOptions {
    double relativeTolerance = 1e-6;  ///< per channel, of the whole integral
    double absoluteTolerance = 0.0;   ///< per channel
    uint32_t maxSubdivisions = 20000;
};

struct QuadratureResult {
    glm::dvec3 value{0.0};
    glm::dvec3 error{0.0};  ///< sum over the final pieces of |K15 - G7|
    uint32_t evaluations = 0;
    uint32_t subdivisions = 0;
    bool converged = true;
};

/// One G7K15 rule on [a, b]: value (the Kronrod sum) and |K15 - G7|.
struct GaussKronrodRule {
    glm::dvec3 value{0.0};
    glm::dvec3 error{0.0};
};
GaussKronrodRule gaussKronrod15(const std::function<glm::dvec3(double)>& f, double a, double b);

/// Integrates f over the union of `pieces` (each is a starting piece; their endpoints are never
/// evaluated, so singular endpoints and kinks belong there). Splits the piece with the largest
/// error (relative to the tolerance) in two until every channel has
/// sum(error) <= max(relativeTolerance * |value|, absoluteTolerance) or the subdivision budget
/// is spent (converged = false, the error still honest).
QuadratureResult integrateAdaptive(const std::function<glm::dvec3(double)>& f,
                                   std::span<const Interval> pieces,
                                   const QuadratureOptions& options);

}  // namespace vs::reference
