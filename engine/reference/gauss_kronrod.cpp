#include "reference/gauss_kronrod.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace vs::reference {

namespace {

// QUADPACK's qk15 abscissae and weights; the Gauss nodes are kXgk[1], kXgk[3], kXgk[5], 0.
constexpr std::array<double, 8> kXgk{
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr std::array<double, 8> kWgk{
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
    0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
    0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr std::array<double, 4> kWg{
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
    0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Piece {
    double a = 0.0;
    double b = 0.0;
    glm::dvec3 value{0.0};
    glm::dvec3 error{0.0};
    double priority = 0.0;
};

struct ByPriority {
    bool operator()(const Piece& x, const Piece& y) const { return x.priority < y.priority; }
};

}  // namespace

GaussKronrodRule gaussKronrod15(const std::function<glm::dvec3(double)>& f, double a, double b) {
    const double centre = 0.5 * (a + b);
    const double half = 0.5 * (b - a);
    const glm::dvec3 fc = f(centre);
    glm::dvec3 kronrod = fc * kWgk[7];
    glm::dvec3 gauss = fc * kWg[3];
    glm::dvec3 absolute = glm::abs(fc) * kWgk[7];
    for (int j = 0; j < 7; ++j) {
        const double dx = half * kXgk[j];
        const glm::dvec3 left = f(centre - dx);
        const glm::dvec3 right = f(centre + dx);
        kronrod += kWgk[j] * (left + right);
        absolute += kWgk[j] * (glm::abs(left) + glm::abs(right));
        if (j % 2 == 1) {
            gauss += kWg[j / 2] * (left + right);
        }
    }
    // Where the rules agree to the last digits, rounding in the sums (and in f) is the error
    // left: QUADPACK's floor of 50 epsilon times the integral of |f|.
    const double w = std::abs(half);
    const glm::dvec3 roundoff = 50.0 * std::numeric_limits<double>::epsilon() * absolute * w;
    return {kronrod * half, glm::max(glm::abs(kronrod - gauss) * w, roundoff)};
}

QuadratureResult integrateAdaptive(const std::function<glm::dvec3(double)>& f,
                                   std::span<const Interval> pieces,
                                   const QuadratureOptions& options) {
    QuadratureResult result;
    std::vector<Piece> work;
    work.reserve(pieces.size());
    for (const Interval& i : pieces) {
        if (!(i.end > i.begin)) {
            continue;
        }
        const GaussKronrodRule rule = gaussKronrod15(f, i.begin, i.end);
        result.evaluations += 15;
        work.push_back({i.begin, i.end, rule.value, rule.error, 0.0});
        result.value += rule.value;
        result.error += rule.error;
    }
    const auto tolerance = [&](const glm::dvec3& value) {
        return glm::max(options.relativeTolerance * glm::abs(value),
                        glm::dvec3(options.absoluteTolerance));
    };
    const auto done = [&] {
        return glm::all(glm::lessThanEqual(result.error, tolerance(result.value)));
    };
    if (done()) {
        return result;
    }
    // Priorities in units of the tolerance of the first estimate, so that channels of very
    // different magnitude compete fairly.
    const glm::dvec3 scale = 1.0 / glm::max(tolerance(result.value), glm::dvec3(1e-300));
    const auto priorityOf = [&](const glm::dvec3& error) {
        const glm::dvec3 p = error * scale;
        return std::max({p.x, p.y, p.z});
    };
    std::vector<Piece> heap;      // max-heap on priority
    std::vector<Piece> finished;  // pieces too small to split further
    for (Piece& p : work) {
        p.priority = priorityOf(p.error);
        heap.push_back(p);
    }
    std::make_heap(heap.begin(), heap.end(), ByPriority{});
    // Running sums pick up cancellation from the subtractions; recount before trusting them.
    const auto recount = [&] {
        result.value = glm::dvec3(0.0);
        result.error = glm::dvec3(0.0);
        for (const std::vector<Piece>* list : {&heap, &finished}) {
            for (const Piece& p : *list) {
                result.value += p.value;
                result.error += p.error;
            }
        }
    };
    while (!heap.empty()) {
        if (done()) {
            recount();
            if (done()) {
                break;
            }
        }
        if (result.subdivisions >= options.maxSubdivisions) {
            break;
        }
        std::pop_heap(heap.begin(), heap.end(), ByPriority{});
        const Piece worst = heap.back();
        heap.pop_back();
        const double mid = 0.5 * (worst.a + worst.b);
        const double width = worst.b - worst.a;
        if (!(mid > worst.a && mid < worst.b) ||
            width <= 8.0 * std::numeric_limits<double>::epsilon() *
                         std::max(std::abs(worst.a), std::abs(worst.b))) {
            finished.push_back(worst);
            continue;
        }
        const GaussKronrodRule left = gaussKronrod15(f, worst.a, mid);
        const GaussKronrodRule right = gaussKronrod15(f, mid, worst.b);
        result.evaluations += 30;
        ++result.subdivisions;
        result.value += left.value + right.value - worst.value;
        result.error += left.error + right.error - worst.error;
        heap.push_back({worst.a, mid, left.value, left.error, priorityOf(left.error)});
        std::push_heap(heap.begin(), heap.end(), ByPriority{});
        heap.push_back({mid, worst.b, right.value, right.error, priorityOf(right.error)});
        std::push_heap(heap.begin(), heap.end(), ByPriority{});
    }
    recount();
    result.converged = done();
    return result;
}

}  // namespace vs::reference
