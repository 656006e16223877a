#include "reference/lit_intervals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace vs::reference {

std::vector<Interval> mergeIntervals(std::vector<Interval> intervals, double lo, double hi) {
    std::vector<Interval> out;
    for (Interval& i : intervals) {
        i.begin = std::max(i.begin, lo);
        i.end = std::min(i.end, hi);
    }
    std::erase_if(intervals, [](const Interval& i) { return !(i.end > i.begin); });
    std::sort(intervals.begin(), intervals.end(),
              [](const Interval& a, const Interval& b) { return a.begin < b.begin; });
    for (const Interval& i : intervals) {
        if (!out.empty() && i.begin <= out.back().end) {
            out.back().end = std::max(out.back().end, i.end);
        } else {
            out.push_back(i);
        }
    }
    return out;
}

std::vector<Interval> complementIntervals(std::vector<Interval> covered, double lo, double hi) {
    std::vector<Interval> out;
    double start = lo;
    for (const Interval& i : mergeIntervals(std::move(covered), lo, hi)) {
        if (i.begin > start) {
            out.push_back({start, i.begin});
        }
        start = i.end;
    }
    if (hi > start) {
        out.push_back({start, hi});
    }
    return out;
}

LitSearch searchLitIntervals(const Visibility& visibility, const glm::dvec3& origin,
                             const glm::dvec3& dir, double distance,
                             const std::optional<glm::dvec3>& lightPosition,
                             const LitSearchOptions& options) {
    if (options.minSamples == 0 || options.maxSamples < options.minSamples) {
        fail("lit interval search: sample counts min {} max {} are not 0 < min <= max",
             options.minSamples, options.maxSamples);
    }
    LitSearch out;
    if (!(distance > 0.0)) {
        return out;
    }
    const auto at = [&](double s) { return origin + s * dir; };
    const auto litAt = [&](double s) {
        ++out.samples;
        return visibility.lit(at(s));
    };
    const double baseStep = distance / options.minSamples;
    const double minStep = distance / options.maxSamples;
    // The integrand peaks like 1 / r^2 near a point light, so a bracket's width must be small
    // relative to r there, not only to the ray.
    const auto bracketWidth = [&](double a, double b) {
        double scale = distance;
        if (lightPosition) {
            scale = std::min(
                {scale, glm::length(at(a) - *lightPosition), glm::length(at(b) - *lightPosition)});
        }
        const double ulps = 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, b);
        return std::max(options.transitionTolerance * scale, ulps);
    };

    double s = 0.0;
    bool state = litAt(0.0);
    double openedAt = 0.0;
    while (s < distance) {
        double step = std::min(baseStep, visibility.sampleSpacing(at(s)));
        step = std::max(step, minStep);
        const double next = (s + step >= distance * (1.0 - 1e-12)) ? distance : s + step;
        const bool nextState = litAt(next);
        if (nextState != state) {
            double lo = s;
            double hi = next;
            while (hi - lo > bracketWidth(lo, hi)) {
                const double mid = 0.5 * (lo + hi);
                if (mid <= lo || mid >= hi) {
                    break;  // no double between: the bracket is as small as it gets
                }
                (litAt(mid) == state ? lo : hi) = mid;
            }
            const double t = 0.5 * (lo + hi);
            out.brackets.push_back({lo, hi});
            if (state) {
                out.lit.push_back({openedAt, t});
            } else {
                openedAt = t;
            }
            state = nextState;
        }
        s = next;
    }
    if (state) {
        out.lit.push_back({openedAt, distance});
    }
    out.lit = mergeIntervals(std::move(out.lit), 0.0, distance);
    return out;
}

}  // namespace vs::reference
