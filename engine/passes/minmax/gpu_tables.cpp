#include "passes/minmax/gpu_tables.hpp"

#include <algorithm>
#include <cmath>

namespace vs::passes {

namespace {

size_t texel(uint32_t width, uint32_t x, uint32_t y) {
    return (static_cast<size_t>(y) * width + x) * 4;
}

// Rewrites a (width x terms, RGB per term) table as (width x kernelChannels * groups, four
// terms per texel), channel `source[c]` of term i scaled by `factor[c]`.
std::vector<float> pack(const std::vector<float>& table, uint32_t width, uint32_t terms,
                        uint32_t groups, uint32_t channels, const glm::ivec3& source,
                        const glm::vec3& factor) {
    std::vector<float> out(size_t{4} * width * channels * groups, 0.0f);
    for (uint32_t c = 0; c < channels; ++c) {
        for (uint32_t i = 0; i < terms; ++i) {
            const uint32_t row = c * groups + i / 4;
            for (uint32_t x = 0; x < width; ++x) {
                out[texel(width, x, row) + i % 4] =
                    table[texel(width, x, i) + source[int(c)]] * factor[int(c)];
            }
        }
    }
    return out;
}

}  // namespace

GpuTables packTables(const minmax::ScatteringTables& tables, bool colouredLight) {
    GpuTables out;
    out.groups = (tables.terms + 3) / 4;
    out.kernelChannels = tables.sharedKernel ? 1 : 3;
    out.sumChannels = sumChannelsFor(tables.sharedKernel, colouredLight);
    out.betaTableSize = tables.betaTableSize;
    out.columns = tables.columns;
    // B of each stored channel is normalised to a largest magnitude of 1 and its factor moves
    // into `scale`: in dense media (sigma_t D = 80) B is of the order e^-80 ~ 1e-35, near the
    // end of float's normal range, where lavapipe flushes to zero.
    const auto largest = [&](int c) {
        double m = 0.0;
        for (size_t i = size_t(c); i < tables.b.size(); i += 4) {
            m = std::max(m, std::abs(double(tables.b[i])));
        }
        return m > 0.0 ? m : 1.0;
    };
    glm::ivec3 source(0, 1, 2);
    glm::vec3 bFactor(1.0f);
    if (tables.sharedKernel) {
        // B of the channel with the largest sigma_s I0 serves all three; the sums are scaled
        // back per channel. A channel with no scattering has scale 0 and stays dark.
        int c = 0;
        for (int k = 1; k < 3; ++k) {
            if (std::abs(tables.scale[k]) > std::abs(tables.scale[c])) {
                c = k;
            }
        }
        source = glm::ivec3(c);
        const double m = largest(c);
        const double s = tables.scale[c];
        bFactor = glm::vec3(float(1.0 / m));
        out.scale = s != 0.0 ? glm::vec3(tables.scale / s * m) : glm::vec3(0.0f);
    } else {
        for (int c = 0; c < 3; ++c) {
            const double m = largest(c);
            bFactor[c] = float(1.0 / m);
            out.scale[c] = float(m);
        }
    }
    out.b = pack(tables.b, tables.betaTableSize, tables.terms, out.groups, out.kernelChannels,
                 source, bFactor);
    out.p = pack(tables.p, tables.columns + 1, tables.terms, out.groups, out.kernelChannels, source,
                 glm::vec3(1.0f));
    out.gammaColumn = pack(tables.gammaColumn, tables.columns, tables.terms, out.groups,
                           out.kernelChannels, source, glm::vec3(1.0f));
    return out;
}

}  // namespace vs::passes
