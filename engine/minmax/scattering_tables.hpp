#pragma once
// The separable approximation of the scattering kernel (algorithm.md sections 3, 5 and 8):
//   Itilde(beta, gamma) = sigma_s I0 rho(beta + gamma)
//                         * exp(-sigma_t D (sin beta + sin gamma) / sin(beta + gamma))
//                      ~= sum_i B_i(beta) Gamma_i(gamma)          (truncated SVD, per channel)
// and the tables the traversal reads: B_i over beta, and the prefix sums
// P_i(gamma_j) = integral_0^gamma_j Gamma_i at the rectified map's column edges. A lit run
// [ga, gb] of a pixel then contributes (1 / (D sin beta)) sum_i B_i(beta) (P_i(gb) - P_i(ga)).
//
// Texture layouts (RGBA32F, texel (x, y) at ((y * width + x) * 4), R, G, B = channels, A = 0):
//   b:           width betaTableSize, height terms. Texel (k, i) = B_i(beta_k),
//                beta_k = betaStart + k (betaEnd - betaStart) / (betaTableSize - 1).
//   p:           width columns + 1, height terms. Texel (j, i) = P_i(columnMap.end(j)).
//   gammaColumn: width columns, height terms. Texel (j, i) = P_i(j + 1) - P_i(j), the integral
//                of Gamma_i over column j: what the GPU multiplies by T to build textured sums.
//   TexturedPrefix::p: terms layers, each width columns + 1, height slices. Layer i, texel
//                (j, r) = P_i(row r, edge j) = sum_{m < j} T(r, m) gammaColumn(m, i).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "minmax/epipolar_setup.hpp"
#include "minmax/minmax_settings.hpp"
#include "scene/scene.hpp"

namespace vs::minmax {

struct ScatteringTables {
    uint32_t terms = 0;  ///< N, as chosen (settings.terms or from the error target)
    uint32_t gridBeta = 0, gridGamma = 0;  ///< the SVD grid used
    uint32_t betaTableSize = 0;
    uint32_t columns = 0;
    double betaStart = 0.0, betaEnd = 0.0;  ///< beta range of the grid and of the B table
    double gammaMax = 0.0;                  ///< gamma range of the grid: setup.columnMax
    ColumnMapping<double> columnMap;        ///< setup.columnMap
    /// Relative truncation residual sqrt(sum_{i > N} s_i^2 / sum_i s_i^2) per channel.
    glm::dvec3 residual{0.0};
    double maxResidual = 0.0;
    /// sigma_s I0 per channel: the factor B carries (`b` below includes it).
    glm::dvec3 scale{0.0};
    /// Every channel has the same sigma_t, so one SVD serves all three: Gamma_i is the same in
    /// R, G and B, and B_i differs between channels only by `scale`.
    bool sharedKernel = false;
    double sigmaTMax = 0.0;  ///< the largest channel of sigma_t
    /// Singular values of each channel's (normalised) grid, largest first.
    std::array<std::vector<double>, 3> singularValues;
    std::vector<float> b;            ///< see the layout above
    std::vector<float> p;            ///< untextured prefix sums
    std::vector<float> gammaColumn;  ///< per-column integrals of Gamma_i
};

/// Whether one SVD serves all three channels: sigma_t is the same in each (exactly, as the
/// tables key their SVDs by it). Known before the tables are made.
bool sharesOneKernel(const scene::Scene& scene);

/// Everything the tables depend on, and nothing else: makeScatteringTables reads only these,
/// so two frames with equal TableInputs have equal tables, and a cache keyed on them (a host's
/// frame loop, passes/minmax/table_cache.hpp) is exact. The camera enters through the light's
/// distance, the beta range of the traversed pixel rays (the epipole angle trims it) and the
/// farthest ray; the light through its intensity; the medium whole.
struct TableInputs {
    glm::dvec3 sigmaS{0.0}, sigmaA{0.0};
    double g = 0.0;
    glm::dvec3 intensity{0.0};  ///< I0 per channel
    double lightDistance = 1.0;
    double betaStart = 0.0, betaEnd = 0.0;  ///< the grid's beta range
    double columnMax = 1.0;
    ColumnMapping<double> columnMap;
    double farDistanceMax = 1.0;
    uint32_t columns = 0;
    uint32_t gridBeta = 0, gridGamma = 0, betaTableSize = 0;  ///< as set (0: automatic grid)
    uint32_t terms = 0, automaticTermsCap = 0;
    double errorTarget = 0.0;
    bool operator==(const TableInputs&) const = default;
};

/// The inputs of a point or spot light's tables (a directional light needs none).
TableInputs tableInputs(const scene::Scene& scene, const EpipolarSetup& setup,
                        const MinmaxSettings& settings);

/// Point and spot lights only (a directional light needs no tables: directional.hpp).
ScatteringTables makeScatteringTables(const TableInputs& inputs);
ScatteringTables makeScatteringTables(const scene::Scene& scene, const EpipolarSetup& setup,
                                      const MinmaxSettings& settings);

/// settings.tailCells SVD grid cells in gamma (minmax_settings.hpp; 0 when tailCells is 0).
double tailThreshold(const ScatteringTables& tables, const MinmaxSettings& settings);

/// Pixels whose ray reaches into the last `threshold` of gamma before pi - beta and whose
/// medium attenuation exp(-sigma_t (s + r)) changes by more than this there are ray-marched.
inline constexpr double kTailAttenuationChange = 0.1;

/// sigma_t ((s + r) at the far end - (s + r) where the ray enters the last `threshold` of
/// gamma before pi - beta), r the distance to the light; 0 when the ray ends before. In that
/// stretch the grid's last cell interpolates linearly towards the clamped far value, which
/// a strong attenuation makes a cliff (the eye next to a spot light: -9%). Thin media have
/// no cliff there, whatever the angle.
template <typename Real>
Real tailAttenuationChange(Real lightDistance, Real sinBeta, Real cosBeta, Real gammaFar,
                           Real farDistance, Real threshold, Real sigmaT) {
    const Real pi = Real(3.14159265358979323846);
    const Real beta = std::atan2(sinBeta, cosBeta);
    if (!(threshold > Real(0)) || !(pi - beta - gammaFar < threshold)) {
        return Real(0);
    }
    // The point at remaining angle `threshold`: atan2(D sin beta, s - D cos beta) = threshold.
    const Real sCell =
        std::max(Real(0), lightDistance * cosBeta + lightDistance * sinBeta / std::tan(threshold));
    const auto pathToLight = [&](Real s) {
        const Real r2 =
            s * s + lightDistance * lightDistance - Real(2) * s * lightDistance * cosBeta;
        return s + std::sqrt(std::max(r2, Real(0)));
    };
    return sigmaT *
           std::max(Real(0), pathToLight(farDistance) - pathToLight(std::min(sCell, farDistance)));
}

/// Whether the tail criterion above marches the pixel (ray angle beta, far-plane gamma_end).
template <typename Real>
bool tailMarched(const ScatteringTables& tables, const MinmaxSettings& settings, Real lightDistance,
                 Real sinBeta, Real cosBeta, Real gammaFar, Real farDistance) {
    return tailAttenuationChange(lightDistance, sinBeta, cosBeta, gammaFar, farDistance,
                                 Real(tailThreshold(tables, settings)),
                                 Real(tables.sigmaTMax)) > Real(kTailAttenuationChange);
}

/// Per-row prefix sums for a textured light (spot falloff and projector, algorithm.md 8).
struct TexturedPrefix {
    uint32_t terms = 0, slices = 0, columns = 0;
    std::vector<float> p;  ///< terms layers of (columns + 1) x slices RGBA32F
};

/// `t`: the rectified light factor T, slices x columns RGBA32F (rectify_cpu.hpp). Built by
/// sequential sums here; the GPU's log-step passes give the same sums up to float rounding.
TexturedPrefix makeTexturedPrefix(const ScatteringTables& tables, std::span<const float> t,
                                  uint32_t slices);

/// The grid the SVD samples: the normalised kernel rho(beta + gamma) exp(-sigmaTD (sin beta +
/// sin gamma) / sin(beta + gamma)) on gridBeta x gridGamma points over [betaStart, betaEnd] x
/// [0, gammaMax], endpoints included.
///
/// Fill: gamma is clamped to the largest gamma a ray at that beta can reach: just below
/// pi - beta (algorithm.md 5), and, with a finite `reach` (the longest camera ray over D),
/// gamma_reach(beta) = atan2(reach sin beta, 1 - reach cos beta) < pi - beta. Both keep the
/// grid smooth: without the second, thin media put a cliff (exp of a huge distance) along
/// beta + gamma = pi that costs terms for a region no pixel reads. clampedFill = false fills
/// beta + gamma >= pi with zeros instead (only to show what the clamp buys).
struct KernelGrid {
    double g = 0.0;
    double sigmaTD = 0.0;  ///< sigma_t D
    double betaStart = 0.0, betaEnd = 1.0, gammaMax = 1.0;
    uint32_t gridBeta = 64, gridGamma = 64;
    double reach = std::numeric_limits<double>::infinity();
    bool clampedFill = true;
};

/// Singular values of the grid, largest first.
std::vector<double> kernelSingularValues(const KernelGrid& grid);

/// sqrt(sum_{i >= terms} s_i^2 / sum_i s_i^2) (0 for an all-zero spectrum).
double relativeResidual(const std::vector<double>& singular, uint32_t terms);

/// The kernel itself in double (sigma_s I0 rho exp(...)) for gamma in [0, pi - beta): what the
/// tables approximate. `lightDistance` is D.
glm::dvec3 scatteringKernel(const scene::Scene& scene, double lightDistance, double beta,
                            double gamma);

// Lookups, in float as the shaders do them. Coordinates are continuous texel coordinates
// whose integer values are texel centres (a hardware-filtered lookup would use
// (coordinate + 0.5) / width); the two neighbours are read and blended linearly.

/// B table coordinate of beta: clamp((beta - betaStart) / (betaEnd - betaStart), 0, 1)
/// * (betaTableSize - 1).
float betaCoordinate(const ScatteringTables& tables, float beta);
/// B_i at a B-table coordinate.
glm::vec3 lookupB(const ScatteringTables& tables, uint32_t term, float coordinate);
/// B_i(beta) of every term (the rest zero): what a pixel at beta multiplies the sums by.
std::array<glm::vec3, kMaxTerms> lookupBTerms(const ScatteringTables& tables, float beta);
/// P_i at a continuous column coordinate x = columnMap.coordinate(gamma) in [0, columns] (edges at
/// integers; between edges linear).
glm::vec3 lookupP(const ScatteringTables& tables, uint32_t term, float x);
glm::vec3 lookupP(const TexturedPrefix& prefix, uint32_t term, uint32_t row, float x);

/// sum_i B_i(beta) P_i(gamma) from the float tables (untextured): the approximation of
/// integral_0^gamma Itilde(beta, g) dg. For tests.
glm::dvec3 tableIntegral(const ScatteringTables& tables, double beta, double gamma);

}  // namespace vs::minmax
