#include "image/compare.hpp"

#include <cmath>
#include <limits>

#include <fmt/ranges.h>

#include "core/error.hpp"

namespace vs {

namespace {

void checkComparable(const FloatImage& a, const FloatImage& reference, std::string_view what) {
    checkImageShape(a, fmt::format("{}: image", what));
    checkImageShape(reference, fmt::format("{}: reference", what));
    if (a.width != reference.width || a.height != reference.height) {
        fail("{}: image is {}x{} but reference is {}x{}", what, a.width, a.height, reference.width,
             reference.height);
    }
    if (a.channels != reference.channels) {
        fail("{}: image has channels [{}] but reference has [{}]", what,
             fmt::join(a.channels, ", "), fmt::join(reference.channels, ", "));
    }
}

}  // namespace

ImageDiff compareImages(const FloatImage& a, const FloatImage& reference,
                        std::span<const uint8_t> mask) {
    checkComparable(a, reference, "compareImages");
    const size_t pixels = static_cast<size_t>(a.width) * a.height;
    if (!mask.empty() && mask.size() != pixels) {
        fail("compareImages: the mask has {} entries but the {}x{} image has {} pixels",
             mask.size(), a.width, a.height, pixels);
    }
    const size_t channels = a.channels.size();

    ImageDiff diff;
    double sumAbsDiff = 0.0;
    double sumAbsReference = 0.0;
    double sumSquaredDiff = 0.0;
    bool haveWorst = false;
    bool haveNonFinite = false;
    const auto setWorst = [&](size_t p, size_t c) {
        diff.worstX = static_cast<uint32_t>(p % a.width);
        diff.worstY = static_cast<uint32_t>(p / a.width);
        diff.worstChannel = static_cast<uint32_t>(c);
    };
    for (size_t p = 0; p < pixels; ++p) {
        if (!mask.empty() && mask[p] == 0) {
            continue;
        }
        for (size_t c = 0; c < channels; ++c) {
            const size_t i = p * channels + c;
            const double va = a.data[i];
            const double vr = reference.data[i];
            const bool finiteA = std::isfinite(va);
            const bool finiteR = std::isfinite(vr);
            ++diff.comparedSamples;
            diff.nonFiniteA += finiteA ? 0 : 1;
            diff.nonFiniteR += finiteR ? 0 : 1;
            if (!finiteA || !finiteR) {
                // The first non-finite sample is where a developer should look.
                if (!haveNonFinite) {
                    setWorst(p, c);
                    haveNonFinite = true;
                }
                continue;
            }
            const double d = std::abs(va - vr);
            sumAbsDiff += d;
            sumAbsReference += std::abs(vr);
            sumSquaredDiff += d * d;
            if (!haveNonFinite && (!haveWorst || d > diff.maxAbs)) {
                diff.maxAbs = d;
                setWorst(p, c);
                haveWorst = true;
            }
        }
    }

    if (haveNonFinite) {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        diff.relativeL1 = kInf;
        diff.maxAbs = kInf;
        diff.rmse = kInf;
        return diff;
    }
    if (sumAbsReference > 0.0) {
        diff.relativeL1 = sumAbsDiff / sumAbsReference;
    } else {
        diff.relativeL1 = sumAbsDiff == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
    }
    if (diff.comparedSamples > 0) {
        diff.rmse = std::sqrt(sumSquaredDiff / static_cast<double>(diff.comparedSamples));
    }
    return diff;
}

FloatImage diffImage(const FloatImage& a, const FloatImage& reference) {
    checkComparable(a, reference, "diffImage");
    FloatImage diff = FloatImage::make(a.width, a.height, a.channels);
    for (size_t i = 0; i < a.data.size(); ++i) {
        diff.data[i] = std::abs(a.data[i] - reference.data[i]);
    }
    return diff;
}

}  // namespace vs
