#include "minmax/incremental_slice.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <vector>

#include "minmax/directional.hpp"
#include "minmax/incremental_runs.hpp"
#include "minmax/incremental_tree.hpp"

namespace vs::minmax {

namespace {

constexpr uint32_t kChannels = 3;

/// Where a ray ends in the row, as traverseRow reads it: full columns [0, cEnd), then column
/// cEnd over [cEnd, x], lit iff S[cLast] > beta (cLast: the last column whose centre is not
/// beyond x; see traversal_cpu.hpp for why not cEnd's own centre).
struct RayEnd {
    float x = 0.0f;     ///< xEnd clamped to [0, columns]
    float cEnd = 0.0f;  ///< min(floor(x), columns - 1)
    float cLast = 0.0f;
    bool partial = false;  ///< x > cEnd: the partial column has a length

    RayEnd(float xEnd, uint32_t columns) {
        const float width = float(columns);
        x = std::clamp(xEnd, 0.0f, width);
        cEnd = std::min(std::floor(x), width - 1.0f);
        cLast = std::max(std::floor(x - 0.5f), 0.0f);
        partial = x > cEnd;
    }
    uint32_t end() const { return static_cast<uint32_t>(cEnd); }
    uint32_t last() const { return static_cast<uint32_t>(cLast); }
};

/// The columns of S in the order they turn shadowed: increasing S, ties by column.
std::vector<uint32_t> removalOrder(const float* s, uint32_t columns) {
    std::vector<uint32_t> order(columns);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [s](uint32_t a, uint32_t b) { return s[a] < s[b] || (s[a] == s[b] && a < b); });
    return order;
}

/// Point and spot lights: per column, GammaColumn_i (times T of the row), terms x channels.
std::vector<double> columnWeights(const ScatteringTables& tables, const RectifiedMap& map,
                                  uint32_t row, uint32_t columns) {
    const uint32_t width = tables.terms * kChannels;
    std::vector<double> weights(size_t{columns} * width);
    for (uint32_t j = 0; j < columns; ++j) {
        const float* t =
            map.textured() ? map.t.data() + (size_t{row} * map.columns + j) * 4 : nullptr;
        for (uint32_t i = 0; i < tables.terms; ++i) {
            const float* gamma = tables.gammaColumn.data() + (size_t{i} * tables.columns + j) * 4;
            for (uint32_t c = 0; c < kChannels; ++c) {
                // As makeTexturedPrefix forms its terms: the product in double.
                weights[size_t{j} * width + i * kChannels + c] =
                    double(gamma[c]) * (t ? double(t[c]) : 1.0);
            }
        }
    }
    return weights;
}

}  // namespace

SliceCounts integrateSlice(const SliceFrame& frame, uint32_t row, std::span<SliceRay> rays,
                           RectifiedMap& map, std::span<glm::vec3> scatter) {
    SliceCounts counts;
    if (rays.empty()) {
        return counts;
    }
    std::sort(rays.begin(), rays.end(), [](const SliceRay& a, const SliceRay& b) {
        return a.beta < b.beta || (a.beta == b.beta && a.pixel < b.pixel);
    });
    uint32_t columns = 0;  // the columns any ray reads: [0, largest c_end]
    for (const SliceRay& ray : rays) {
        columns = std::max(columns, RayEnd(ray.xEnd, map.columns).end() + 1);
    }
    rectifyRow(frame.setup, frame.shadowMap, frame.light, row, columns, map);
    counts.columns = columns;
    const float* s = map.s.data() + size_t{row} * map.columns;
    const std::vector<uint32_t> order = removalOrder(s, columns);
    size_t removed = 0;
    // Columns with S <= beta are shadowed for this ray and every later one.
    const auto removeUpTo = [&](float beta, auto&& remove) {
        while (removed < order.size() && !(s[order[removed]] > beta)) {
            remove(order[removed++]);
        }
    };
    const EpipolarFrame<float> f = frame.setup.frameFloat();

    if (frame.setup.directional) {
        LitRuns runs(columns);
        for (const SliceRay& ray : rays) {
            removeUpTo(ray.beta, [&runs](uint32_t j) { runs.remove(j); });
            const RayEnd end(ray.xEnd, map.columns);
            const DirectionalRay light =
                directionalRay(frame.scene, f.columnWidth, ray.sinBeta, ray.cosBeta);
            // The maximal runs of traverseRow, in its order: lit full columns below c_end,
            // then the partial column, which joins a run that reaches c_end.
            glm::vec3 sum(0.0f);
            bool open = false;
            float a = 0.0f, b = 0.0f;
            runs.forEachBefore(end.end(), [&](uint32_t start, uint32_t stop) {
                if (open) {
                    sum += light.run(a, b);
                }
                open = true;
                a = float(start);
                b = float(stop);
            });
            if (end.partial && s[end.last()] > ray.beta) {
                if (open && b == end.cEnd) {
                    b = end.x;
                } else {
                    if (open) {
                        sum += light.run(a, b);
                    }
                    open = true;
                    a = end.cEnd;
                    b = end.x;
                }
            }
            if (open) {
                sum += light.run(a, b);
            }
            scatter[ray.pixel] = sum;
        }
        counts.removals = removed;
        return counts;
    }

    const ScatteringTables& tables = *frame.tables;
    const uint32_t width = tables.terms * kChannels;
    const std::vector<double> weights = columnWeights(tables, map, row, columns);
    PartialSumTree tree(weights, columns, width);
    std::array<double, kMaxTerms * kChannels> sums{};
    for (const SliceRay& ray : rays) {
        removeUpTo(ray.beta, [&tree](uint32_t j) { tree.remove(j); });
        const RayEnd end(ray.xEnd, map.columns);
        tree.prefix(end.end(), sums);
        if (end.partial && s[end.last()] > ray.beta) {
            // The linear blend of the prefix sums inside column c_end, as lookupP reads it.
            const double fraction = double(end.x - end.cEnd);
            const double* w = weights.data() + size_t{end.end()} * width;
            for (uint32_t k = 0; k < width; ++k) {
                sums[k] += fraction * w[k];
            }
        }
        const std::array<glm::vec3, kMaxTerms> b = lookupBTerms(tables, ray.beta);
        glm::dvec3 sum(0.0);
        for (uint32_t i = 0; i < tables.terms; ++i) {
            for (uint32_t c = 0; c < kChannels; ++c) {
                sum[int(c)] += double(b[i][int(c)]) * sums[i * kChannels + c];
            }
        }
        // The 1 / (D sin beta) factored out of the SVD.
        scatter[ray.pixel] = glm::vec3(sum / (double(f.lightDistance) * double(ray.sinBeta)));
    }
    counts.removals = removed;
    return counts;
}

}  // namespace vs::minmax
