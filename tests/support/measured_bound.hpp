#pragma once
// The bound a test puts on an error it has measured: the measured value with a stated headroom.

#include <algorithm>

namespace vs::test {

// The renders are deterministic on one lavapipe build. A quarter more than the measured error
// leaves room for another LLVM's code generation in a method's own error; kRoundingFloor more
// at least covers errors that are themselves float rounding (the ray march's 2e-7 on near-zero
// rays): the ray march's fragment and compute forms, which differ only in float contraction,
// differ by up to 1e-5 relative L1 (render_test.cpp).
constexpr double kMeasuredHeadroom = 1.25;
constexpr double kRoundingFloor = 2e-5;

/// The bound for an error measured at `measured` (relative L1).
constexpr double boundFromMeasured(double measured) {
    return std::max(kMeasuredHeadroom * measured, measured + kRoundingFloor);
}

}  // namespace vs::test
