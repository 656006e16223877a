#include "reference/ray_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/error.hpp"
#include "reference/gauss_kronrod.hpp"
#include "reference/lit_intervals.hpp"

namespace vs::reference {

namespace {

// Where along the ray the spot's falloff has a kink: it is clamp(cd * scale + offset, 0, 1)^2
// with cd the cosine to the spot axis, so the kinks are at cd = cosOuter (value 0) and
// cd = cosOuter + 1 / scale (value 1). On the ray, with the light-relative point
// hvec + t dir (hvec perpendicular to dir, |hvec| = h), cd = c means
// (a0 + a1 t)^2 = c^2 (h^2 + t^2) with a0 + a1 t of the sign of c.
void addConeCrossings(const glm::dvec3& axis, const glm::dvec3& hvec, const glm::dvec3& dir,
                      double h, double c, std::vector<double>& ts) {
    if (!(c > -1.0 && c < 1.0)) {
        return;
    }
    const double a0 = glm::dot(axis, hvec);
    const double a1 = glm::dot(axis, dir);
    const double qa = a1 * a1 - c * c;
    const double qb = 2.0 * a0 * a1;
    const double qc = a0 * a0 - c * c * h * h;
    std::vector<double> roots;
    if (std::abs(qa) <= 1e-14 * (std::abs(qb) + std::abs(qc))) {
        if (qb != 0.0) {
            roots.push_back(-qc / qb);
        }
    } else {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc >= 0.0) {
            // The numerically stable pair of roots.
            const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
            if (q != 0.0) {
                roots.push_back(q / qa);
                roots.push_back(qc / q);
            } else {
                roots.push_back(0.0);
            }
        }
    }
    for (const double t : roots) {
        if (std::isfinite(t) && (c == 0.0 || (a0 + a1 * t) * c >= 0.0)) {
            ts.push_back(t);
        }
    }
}

}  // namespace

RayIntegrator::RayIntegrator(const scene::Scene& scene, const IntegratorOptions& options)
    : light_(scene), options_(options) {
    if (!(options_.relativeTolerance > 0.0 || options_.absoluteTolerance > 0.0) ||
        !(options_.relativeTolerance >= 0.0) || !(options_.absoluteTolerance >= 0.0)) {
        fail(
            "reference integrator: tolerances relative {} absolute {} must be >= 0 and not "
            "both 0",
            options_.relativeTolerance, options_.absoluteTolerance);
    }
    if (!(options_.transitionTolerance > 0.0 && options_.transitionTolerance < 1.0)) {
        fail("reference integrator: transition tolerance {} is not in (0, 1)",
             options_.transitionTolerance);
    }
    if (scene.medium) {
        const scene::Medium& m = *scene.medium;
        sigmaS_ = m.sigmaS;
        sigmaT_ = m.sigmaT();
        g_ = m.g;
        if (!glm::all(glm::greaterThanEqual(m.sigmaS, glm::dvec3(0.0))) ||
            !glm::all(glm::greaterThanEqual(m.sigmaA, glm::dvec3(0.0)))) {
            fail("{}: medium coefficients must be >= 0", scene.source);
        }
        if (!(g_ > -1.0 && g_ < 1.0)) {
            fail("{}: Henyey-Greenstein g = {} is not in (-1, 1)", scene.source, g_);
        }
    }
}

RayIntegral RayIntegrator::integrate(const glm::dvec3& origin, const glm::dvec3& dirIn,
                                     double distance, const Visibility& visibility) const {
    const double dirLength = glm::length(dirIn);
    if (!(dirLength > 0.0) || !std::isfinite(dirLength)) {
        fail("integrateRay: ray direction has length {}", dirLength);
    }
    if (!(distance >= 0.0) || !std::isfinite(distance)) {
        fail("integrateRay: ray length {} is not finite and >= 0", distance);
    }
    const glm::dvec3 dir = dirIn / dirLength;
    RayIntegral out;
    out.distance = distance;
    out.transmittance = glm::exp(-sigmaT_ * distance);
    if (distance == 0.0 || sigmaS_ == glm::dvec3(0.0) ||
        light_.light().intensity == glm::dvec3(0.0)) {
        return out;
    }

    const bool directional = light_.isDirectional();
    const scene::Light& light = light_.light();

    // 1. Where the ray is lit.
    std::vector<Interval> lit;
    std::vector<Interval> brackets;
    if (auto exact = visibility.litIntervals(origin, dir, distance)) {
        lit = mergeIntervals(std::move(*exact), 0.0, distance);
    } else {
        LitSearchOptions search;
        search.minSamples = options_.minVisibilitySamples;
        search.maxSamples = options_.maxVisibilitySamples;
        search.transitionTolerance = options_.transitionTolerance;
        LitSearch found = searchLitIntervals(
            visibility, origin, dir, distance,
            directional ? std::nullopt : std::optional<glm::dvec3>(light.position), search);
        lit = std::move(found.lit);
        brackets = std::move(found.brackets);
        out.visibilitySamples = found.samples;
    }
    out.litIntervals = static_cast<uint32_t>(lit.size());
    out.transitions = static_cast<uint32_t>(brackets.size());
    if (lit.empty()) {
        return out;
    }

    // 2. The integrand. Relative to a point light, the ray's point at s is hvec + t dir with
    // t = s - sStar, sStar the closest approach and hvec (length h) perpendicular to dir;
    // building it that way keeps the light-relative vector accurate close to the light.
    const glm::dvec3 e = origin - light.position;
    const double sStar = directional ? 0.0 : -glm::dot(e, dir);
    const glm::dvec3 hvec = directional ? glm::dvec3(0.0) : e + sStar * dir;
    const double h = glm::length(hvec);
    const double directionalPhase = henyeyGreenstein(g_, scatteringCosine(light.direction, dir));

    // Everything but the 1 / r^2 (the substitution below absorbs it).
    const auto pointIntegrand = [&](double t, double r) {
        const glm::dvec3 w = (hvec + t * dir) / r;
        const double s = sStar + t;
        const double phase = henyeyGreenstein(g_, -t / r);  // cos(theta) = dot(w, -dir)
        return sigmaS_ * glm::exp(-sigmaT_ * (s + r)) * light.intensity * light_.angularFactor(w) *
               phase;
    };
    // In s, for brackets and for a ray through the light (h = 0).
    const auto integrandS = [&](double s) -> glm::dvec3 {
        if (directional) {
            return sigmaS_ * glm::exp(-sigmaT_ * s) * light.intensity * directionalPhase;
        }
        const double t = s - sStar;
        const double r = std::sqrt(h * h + t * t);
        return pointIntegrand(t, r) / (r * r);
    };
    // s = sStar + h tan(phi): ds / r^2 = dphi / h, which turns the 1 / r^2 peak at the closest
    // approach into a bounded, smooth integrand (phi is the epipolar gamma up to an offset).
    const bool usePhi = !directional && h > 0.0;
    const auto integrandPhi = [&](double phi) -> glm::dvec3 {
        const double t = h * std::tan(phi);
        const double r = std::hypot(h, t);
        return pointIntegrand(t, r) / h;
    };

    // 3. Starting pieces: the lit intervals, cut where the integrand has a peak or a kink.
    std::vector<double> cuts;
    if (!directional) {
        cuts.push_back(sStar);
        if (light.type == scene::LightType::Spot && h > 0.0) {
            const double cosOuter = light_.cosOuter();
            const double scale = 1.0 / std::max(0.001, light_.cosInner() - cosOuter);
            std::vector<double> ts;
            addConeCrossings(light.direction, hvec, dir, h, cosOuter, ts);
            addConeCrossings(light.direction, hvec, dir, h, cosOuter + 1.0 / scale, ts);
            // The projector's kinks, where the point is inside the cone (elsewhere the
            // falloff is 0 and a kink does not matter).
            for (const glm::dvec3& n : light_.projectorKinkPlanes()) {
                const double denom = glm::dot(n, dir);
                if (denom != 0.0) {
                    const double t = -glm::dot(n, hvec) / denom;
                    const glm::dvec3 p = hvec + t * dir;
                    if (glm::dot(light.direction, p) > cosOuter * glm::length(p)) {
                        ts.push_back(t);
                    }
                }
            }
            for (const double t : ts) {
                cuts.push_back(sStar + t);
            }
        }
    }
    std::sort(cuts.begin(), cuts.end());
    std::vector<Interval> pieces;
    for (const Interval& i : lit) {
        double a = i.begin;
        for (const double c : cuts) {
            if (c > a && c < i.end) {
                pieces.push_back({a, c});
                a = c;
            }
        }
        pieces.push_back({a, i.end});
    }
    if (usePhi) {
        for (Interval& p : pieces) {
            p = {std::atan((p.begin - sStar) / h), std::atan((p.end - sStar) / h)};
        }
    }

    // 4. Adaptive Gauss-Kronrod over all pieces at once.
    QuadratureOptions quadrature;
    quadrature.relativeTolerance = options_.relativeTolerance;
    quadrature.absoluteTolerance = options_.absoluteTolerance;
    quadrature.maxSubdivisions = options_.maxSubdivisions;
    const QuadratureResult q = usePhi ? integrateAdaptive(integrandPhi, pieces, quadrature)
                                      : integrateAdaptive(integrandS, pieces, quadrature);
    out.scatter = q.value;
    out.errorEstimate = q.error;
    out.evaluations = q.evaluations;
    out.converged = q.converged;

    // 5. Each located transition lies somewhere in its bracket: at most the integrand's
    // largest value there (a bracket is tiny next to the integrand's scale, so the larger
    // endpoint value) times the width.
    for (const Interval& b : brackets) {
        const glm::dvec3 peak = glm::max(integrandS(b.begin), integrandS(b.end));
        out.errorEstimate += peak * (b.end - b.begin);
        out.evaluations += 2;
    }
    return out;
}

RayIntegral integrateRay(const scene::Scene& scene, const glm::dvec3& origin, const glm::dvec3& dir,
                         double distance, const Visibility& visibility,
                         const IntegratorOptions& options) {
    return RayIntegrator(scene, options).integrate(origin, dir, distance, visibility);
}

}  // namespace vs::reference
