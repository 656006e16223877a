#include "minmax/scattering_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Dense>
#include <Eigen/SVD>

#include "core/error.hpp"
#include "reference/light_model.hpp"

namespace vs::minmax {

namespace {

// Filled in by one SVD: the normalised kernel's factors on the grid.
struct ChannelSvd {
    Eigen::MatrixXd u;  ///< gridBeta x r, columns scaled by their singular values
    Eigen::MatrixXd v;  ///< gridGamma x r
    std::vector<double> singular;
};

// The grid's value at (beta, gamma) (see KernelGrid for the fill).
double normalisedKernel(const KernelGrid& k, double beta, double gamma) {
    if (!k.clampedFill && beta + gamma >= reference::kPi) {
        return 0.0;
    }
    double limit = (reference::kPi - beta) * (1.0 - 1e-6);
    if (std::isfinite(k.reach)) {
        limit =
            std::min(limit, std::atan2(k.reach * std::sin(beta), 1.0 - k.reach * std::cos(beta)));
    }
    const double gc = std::min(gamma, std::max(limit, 0.0));
    const double theta = beta + gc;
    const double phase = reference::henyeyGreenstein(k.g, std::cos(theta));
    if (k.sigmaTD == 0.0) {
        return phase;
    }
    // (sin beta + sin gamma) / sin(beta + gamma) is (s + d_l) / D; it tends to 1 at the eye
    // (beta, gamma -> 0) and grows without bound as theta -> pi.
    const double st = std::sin(theta);
    double ratio = 1.0;
    if (theta > 1e-12) {
        if (!(st > 0.0)) {
            return 0.0;
        }
        ratio = (std::sin(beta) + std::sin(gc)) / st;
    }
    return phase * std::exp(-k.sigmaTD * ratio);
}

ChannelSvd decompose(const KernelGrid& k) {
    const uint32_t nb = k.gridBeta, ng = k.gridGamma;
    Eigen::MatrixXd m(nb, ng);
    for (uint32_t i = 0; i < nb; ++i) {
        const double beta = k.betaStart + (k.betaEnd - k.betaStart) * i / double(nb - 1);
        for (uint32_t q = 0; q < ng; ++q) {
            m(i, q) = normalisedKernel(k, beta, k.gammaMax * q / double(ng - 1));
        }
    }
    Eigen::BDCSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
    ChannelSvd out;
    const Eigen::VectorXd& s = svd.singularValues();
    out.singular.assign(s.data(), s.data() + s.size());
    out.u = svd.matrixU() * s.asDiagonal();
    out.v = svd.matrixV();
    return out;
}

}  // namespace

double relativeResidual(const std::vector<double>& singular, uint32_t terms) {
    double total = 0.0, rest = 0.0;
    for (size_t i = 0; i < singular.size(); ++i) {
        const double s2 = singular[i] * singular[i];
        total += s2;
        if (i >= terms) {
            rest += s2;
        }
    }
    return total > 0.0 ? std::sqrt(rest / total) : 0.0;
}

std::vector<double> kernelSingularValues(const KernelGrid& grid) {
    return decompose(grid).singular;
}

namespace {

// integral_0^x of the linear interpolation of samples f[q] at q * h, x in [0, (n - 1) h].
double integrateLinear(const Eigen::MatrixXd& v, Eigen::Index column, double h, double x) {
    const Eigen::Index n = v.rows();
    const double cells = std::clamp(x / h, 0.0, double(n - 1));
    const auto whole = static_cast<Eigen::Index>(std::min(std::floor(cells), double(n - 2)));
    double sum = 0.0;
    for (Eigen::Index q = 0; q < whole; ++q) {
        sum += 0.5 * h * (v(q, column) + v(q + 1, column));
    }
    const double t = cells - double(whole);
    const double f0 = v(whole, column);
    const double f1 = v(whole + 1, column);
    return sum + h * (f0 * t + 0.5 * (f1 - f0) * t * t);
}

size_t texel(uint32_t width, uint32_t x, uint32_t y) {
    return (static_cast<size_t>(y) * width + x) * 4;
}

}  // namespace

glm::dvec3 scatteringKernel(const scene::Scene& scene, double lightDistance, double beta,
                            double gamma) {
    if (!scene.medium) {
        return glm::dvec3(0.0);
    }
    const scene::Medium& m = *scene.medium;
    const glm::dvec3 sigmaT = m.sigmaT();
    const double theta = beta + gamma;
    const double phase = reference::henyeyGreenstein(m.g, std::cos(theta));
    const double ratio = theta > 1e-12 ? (std::sin(beta) + std::sin(gamma)) / std::sin(theta) : 1.0;
    return m.sigmaS * scene.light.intensity * phase * glm::exp(-sigmaT * lightDistance * ratio);
}

bool sharesOneKernel(const scene::Scene& scene) {
    const glm::dvec3 st = scene.medium.value_or(scene::Medium{}).sigmaT();
    return st.x == st.y && st.y == st.z;
}

TableInputs tableInputs(const scene::Scene& scene, const EpipolarSetup& setup,
                        const MinmaxSettings& settings) {
    validateMinmaxSettings(settings);
    if (setup.directional) {
        fail("makeScatteringTables: a directional light has no scattering tables");
    }
    const scene::Medium medium = scene.medium.value_or(scene::Medium{});
    // Pixels closer to the epipole (or anti-epipole) than epipoleAngle are ray-marched, so
    // the tables need only the beta range of the traversed pixels.
    double betaStart = std::max(setup.betaMin, setup.epipoleAngle);
    double betaEnd = std::min(setup.betaMax, reference::kPi - setup.epipoleAngle);
    if (!(betaEnd > betaStart)) {
        betaStart = setup.betaMin;
        betaEnd = std::max(setup.betaMax, setup.betaMin + 1e-6);
    }
    return TableInputs{.sigmaS = medium.sigmaS,
                       .sigmaA = medium.sigmaA,
                       .g = medium.g,
                       .intensity = scene.light.intensity,
                       .lightDistance = setup.lightDistance,
                       .betaStart = betaStart,
                       .betaEnd = betaEnd,
                       .columnMax = setup.columnMax,
                       .columnMap = setup.columnMap,
                       .farDistanceMax = setup.farDistanceMax,
                       .columns = setup.columns,
                       .gridBeta = settings.gridBeta,
                       .gridGamma = settings.gridGamma,
                       .betaTableSize = settings.betaTableSize,
                       .terms = settings.terms,
                       .automaticTermsCap = settings.automaticTermsCap,
                       .errorTarget = settings.errorTarget};
}

ScatteringTables makeScatteringTables(const scene::Scene& scene, const EpipolarSetup& setup,
                                      const MinmaxSettings& settings) {
    return makeScatteringTables(tableInputs(scene, setup, settings));
}

ScatteringTables makeScatteringTables(const TableInputs& in) {
    ScatteringTables t;
    const uint32_t autoGrid = svdGridForPhase(in.g);
    t.gridBeta = in.gridBeta == 0 ? autoGrid : in.gridBeta;
    t.gridGamma = in.gridGamma == 0 ? autoGrid : in.gridGamma;
    t.betaTableSize = in.betaTableSize;
    t.columns = in.columns;
    t.gammaMax = in.columnMax;
    t.columnMap = in.columnMap;
    t.betaStart = in.betaStart;
    t.betaEnd = in.betaEnd;

    // One SVD per distinct sigma_t; sigma_s I0 is a per-channel scale of B.
    const glm::dvec3 sigmaT =
        scene::Medium{.sigmaS = in.sigmaS, .sigmaA = in.sigmaA, .g = in.g}.sigmaT();
    const glm::dvec3 scale = in.sigmaS * in.intensity;
    std::map<double, ChannelSvd> bySigma;
    std::array<const ChannelSvd*, 3> channel{};
    for (int c = 0; c < 3; ++c) {
        auto it = bySigma.find(sigmaT[c]);
        if (it == bySigma.end()) {
            KernelGrid grid;
            grid.g = in.g;
            grid.sigmaTD = sigmaT[c] * in.lightDistance;
            grid.betaStart = t.betaStart;
            grid.betaEnd = t.betaEnd;
            grid.gammaMax = t.gammaMax;
            grid.gridBeta = t.gridBeta;
            grid.gridGamma = t.gridGamma;
            grid.reach = in.farDistanceMax / in.lightDistance;
            it = bySigma.emplace(sigmaT[c], decompose(grid)).first;
        }
        channel[c] = &it->second;
        t.singularValues[c] = it->second.singular;
    }

    t.scale = scale;
    t.sharedKernel = bySigma.size() == 1;
    t.sigmaTMax = std::max({sigmaT.x, sigmaT.y, sigmaT.z});

    // The number of terms, and the residual it leaves.
    const uint32_t rank = std::min(t.gridBeta, t.gridGamma);
    const auto worst = [&](uint32_t n) {
        double r = 0.0;
        for (int c = 0; c < 3; ++c) {
            if (scale[c] != 0.0) {
                r = std::max(r, relativeResidual(channel[c]->singular, n));
            }
        }
        return r;
    };
    if (in.terms > 0) {
        t.terms = in.terms;
    } else {
        t.terms = 1;
        const uint32_t cap = std::max(1u, std::min({kMaxTerms, rank, in.automaticTermsCap}));
        while (t.terms < cap && worst(t.terms) > in.errorTarget) {
            ++t.terms;
        }
    }
    for (int c = 0; c < 3; ++c) {
        t.residual[c] = scale[c] != 0.0 ? relativeResidual(channel[c]->singular, t.terms) : 0.0;
    }
    t.maxResidual = std::max({t.residual.x, t.residual.y, t.residual.z});

    // B table: the grid's B_i = U_i s_i sigma_s I0, linearly interpolated to betaTableSize
    // samples over the same beta range.
    t.b.assign(size_t{4} * t.betaTableSize * t.terms, 0.0f);
    for (uint32_t i = 0; i < t.terms; ++i) {
        for (uint32_t k = 0; k < t.betaTableSize; ++k) {
            const double x = double(k) / double(t.betaTableSize - 1) * double(t.gridBeta - 1);
            const auto k0 =
                static_cast<Eigen::Index>(std::min(std::floor(x), double(t.gridBeta - 2)));
            const double f = x - double(k0);
            for (int c = 0; c < 3; ++c) {
                const Eigen::MatrixXd& u = channel[c]->u;
                const double value = u(k0, i) * (1.0 - f) + u(k0 + 1, i) * f;
                t.b[texel(t.betaTableSize, k, i) + c] = static_cast<float>(scale[c] * value);
            }
        }
    }

    // Prefix sums at the column edges: the exact integral of Gamma_i's linear interpolation
    // on the grid (so the per-column integrals sum exactly to the prefix sums).
    const uint32_t edges = t.columns + 1;
    t.p.assign(size_t{4} * edges * t.terms, 0.0f);
    t.gammaColumn.assign(size_t{4} * t.columns * t.terms, 0.0f);
    const double h = t.gammaMax / double(t.gridGamma - 1);
    std::vector<double> q(edges);
    for (uint32_t i = 0; i < t.terms; ++i) {
        for (int c = 0; c < 3; ++c) {
            const Eigen::MatrixXd& v = channel[c]->v;
            for (uint32_t j = 0; j < edges; ++j) {
                q[j] = integrateLinear(v, i, h, t.columnMap.end(double(j)));
                t.p[texel(edges, j, i) + c] = static_cast<float>(q[j]);
            }
            for (uint32_t j = 0; j < t.columns; ++j) {
                t.gammaColumn[texel(t.columns, j, i) + c] = static_cast<float>(q[j + 1] - q[j]);
            }
        }
    }
    return t;
}

TexturedPrefix makeTexturedPrefix(const ScatteringTables& tables, std::span<const float> t,
                                  uint32_t slices) {
    if (t.size() != size_t{4} * slices * tables.columns) {
        fail("makeTexturedPrefix: {} floats of T for {} x {} RGBA", t.size(), tables.columns,
             slices);
    }
    TexturedPrefix out;
    out.terms = tables.terms;
    out.slices = slices;
    out.columns = tables.columns;
    const uint32_t edges = tables.columns + 1;
    out.p.assign(size_t{4} * edges * slices * tables.terms, 0.0f);
    for (uint32_t i = 0; i < tables.terms; ++i) {
        float* layer = out.p.data() + size_t{4} * edges * slices * i;
        for (uint32_t r = 0; r < slices; ++r) {
            glm::dvec3 sum(0.0);
            for (uint32_t j = 0; j < tables.columns; ++j) {
                for (int c = 0; c < 3; ++c) {
                    sum[c] += double(t[texel(tables.columns, j, r) + c]) *
                              double(tables.gammaColumn[texel(tables.columns, j, i) + c]);
                    layer[texel(edges, j + 1, r) + c] = static_cast<float>(sum[c]);
                }
            }
        }
    }
    return out;
}

double tailThreshold(const ScatteringTables& tables, const MinmaxSettings& settings) {
    return settings.tailCells * tables.gammaMax / double(tables.gridGamma - 1);
}

float betaCoordinate(const ScatteringTables& tables, float beta) {
    const float start = static_cast<float>(tables.betaStart);
    const float range = static_cast<float>(tables.betaEnd - tables.betaStart);
    return std::clamp((beta - start) / range, 0.0f, 1.0f) * float(tables.betaTableSize - 1);
}

namespace {

// Linear blend of texels floor(x) and floor(x) + 1 of row `y` (x in [0, width - 1]).
glm::vec3 blendRow(const float* data, uint32_t width, uint32_t y, float x) {
    const float x0 = std::min(std::floor(x), float(width - 2));
    const float f = x - x0;
    const auto i0 = static_cast<uint32_t>(x0);
    const float* a = data + texel(width, i0, y);
    const float* b = data + texel(width, i0 + 1, y);
    return glm::vec3(a[0], a[1], a[2]) * (1.0f - f) + glm::vec3(b[0], b[1], b[2]) * f;
}

}  // namespace

glm::vec3 lookupB(const ScatteringTables& tables, uint32_t term, float coordinate) {
    return blendRow(tables.b.data(), tables.betaTableSize, term, coordinate);
}

std::array<glm::vec3, kMaxTerms> lookupBTerms(const ScatteringTables& tables, float beta) {
    const float coordinate = betaCoordinate(tables, beta);
    std::array<glm::vec3, kMaxTerms> b{};
    for (uint32_t i = 0; i < tables.terms; ++i) {
        b[i] = lookupB(tables, i, coordinate);
    }
    return b;
}

glm::vec3 lookupP(const ScatteringTables& tables, uint32_t term, float x) {
    return blendRow(tables.p.data(), tables.columns + 1, term,
                    std::clamp(x, 0.0f, float(tables.columns)));
}

glm::vec3 lookupP(const TexturedPrefix& prefix, uint32_t term, uint32_t row, float x) {
    const uint32_t edges = prefix.columns + 1;
    const float* layer = prefix.p.data() + size_t{4} * edges * prefix.slices * term;
    return blendRow(layer, edges, row, std::clamp(x, 0.0f, float(prefix.columns)));
}

glm::dvec3 tableIntegral(const ScatteringTables& tables, double beta, double gamma) {
    const float bc = betaCoordinate(tables, static_cast<float>(beta));
    const float x = static_cast<float>(tables.columnMap.coordinate(gamma));
    glm::dvec3 sum(0.0);
    for (uint32_t i = 0; i < tables.terms; ++i) {
        sum += glm::dvec3(lookupB(tables, i, bc)) * glm::dvec3(lookupP(tables, i, x));
    }
    return sum;
}

}  // namespace vs::minmax
