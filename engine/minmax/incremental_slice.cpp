#include "minmax/incremental_slice.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <vector>

#include "minmax/directional.hpp"
#include "minmax/incremental_runs.hpp"
#include "minmax/incremental_tree.hpp"
#include "minmax/traversal_cpu.hpp"

namespace vs::minmax {

namespace {

constexpr uint32_t kChannels = 3;

/// The columns that turn shadowed before the last ray (S <= maxBeta), in the order they do:
/// increasing S, ties by column. The others stay lit for every ray of the slice.
std::vector<uint32_t> removalOrder(std::span<const float> s, float maxBeta) {
    // S >= 0 (an angle in [0, pi]; + 0.0f turns -0 into +0), so its bits order as the floats
    // do: one 64-bit key per column sorts faster than a comparison through the row.
    std::vector<uint64_t> keys;
    for (uint32_t j = 0; j < s.size(); ++j) {
        if (!(s[j] > maxBeta)) {
            keys.push_back(uint64_t{std::bit_cast<uint32_t>(s[j] + 0.0f)} << 32 | j);
        }
    }
    std::sort(keys.begin(), keys.end());
    std::vector<uint32_t> order(keys.size());
    for (size_t k = 0; k < keys.size(); ++k) {
        order[k] = static_cast<uint32_t>(keys[k]);
    }
    return order;
}

/// Point and spot lights: per column, GammaColumn_i (times T of the row), terms x channels,
/// or terms x 1 where every channel holds the same value (one SVD for all channels and a
/// grey T): the tree then does a third of the work for the same sums.
struct ColumnWeights {
    uint32_t channels = kChannels;
    std::vector<double> values;  ///< columns x terms x channels
};

ColumnWeights columnWeights(const ScatteringTables& tables, std::span<const float> t,
                            uint32_t columns) {
    const auto gamma = [&](uint32_t i, uint32_t j) {
        return tables.gammaColumn.data() + (size_t{i} * tables.columns + j) * 4;
    };
    bool grey = true;
    for (uint32_t j = 0; j < columns && grey; ++j) {
        const float* tj = t.empty() ? nullptr : t.data() + size_t{j} * 4;
        grey = !tj || (tj[0] == tj[1] && tj[0] == tj[2]);
        for (uint32_t i = 0; i < tables.terms && grey; ++i) {
            grey = gamma(i, j)[0] == gamma(i, j)[1] && gamma(i, j)[0] == gamma(i, j)[2];
        }
    }
    ColumnWeights w;
    w.channels = grey ? 1 : kChannels;
    const uint32_t width = tables.terms * w.channels;
    w.values.resize(size_t{columns} * width);
    for (uint32_t j = 0; j < columns; ++j) {
        const float* tj = t.empty() ? nullptr : t.data() + size_t{j} * 4;
        for (uint32_t i = 0; i < tables.terms; ++i) {
            for (uint32_t c = 0; c < w.channels; ++c) {
                // As makeTexturedPrefix forms its terms: the product in double.
                w.values[size_t{j} * width + i * w.channels + c] =
                    double(gamma(i, j)[c]) * (tj ? double(tj[c]) : 1.0);
            }
        }
    }
    return w;
}

}  // namespace

void storeRgb(std::span<float> image, size_t pixel, const glm::vec3& value) {
    for (int c = 0; c < 3; ++c) {
        image[pixel * 3 + size_t(c)] = value[c];
    }
}

SliceCounts integrateSlice(const SliceFrame& frame, uint32_t row, std::span<SliceRay> rays,
                           std::span<float> scatter) {
    SliceCounts counts;
    if (rays.empty()) {
        return counts;
    }
    std::sort(rays.begin(), rays.end(), [](const SliceRay& a, const SliceRay& b) {
        return a.beta < b.beta || (a.beta == b.beta && a.pixel < b.pixel);
    });
    const uint32_t mapColumns = frame.setup.columns;
    uint32_t columns = 0;  // the columns any ray reads: [0, largest c_end]
    for (const SliceRay& ray : rays) {
        columns = std::max(columns, RowEnd(ray.xEnd, mapColumns).end() + 1);
    }
    const bool textured = frame.scene.light.type == scene::LightType::Spot;
    std::vector<float> s(columns);
    std::vector<float> t(textured ? size_t{columns} * 4 : 0);
    rectifyRow(frame.setup, frame.shadowMap, frame.light, row, s, t);
    counts.columns = columns;
    const std::vector<uint32_t> order = removalOrder(s, rays.back().beta);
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
            const RowEnd end(ray.xEnd, mapColumns);
            const DirectionalRay closedForm =
                directionalRay(frame.scene, f.columnMap, ray.sinBeta, ray.cosBeta);
            // The maximal runs of traverseRow, in its order: lit full columns below c_end,
            // then the partial column, which joins a run that reaches c_end.
            glm::vec3 sum(0.0f);
            bool open = false;
            float a = 0.0f, b = 0.0f;
            runs.forEachBefore(end.end(), [&](uint32_t start, uint32_t stop) {
                if (open) {
                    sum += closedForm.run(a, b);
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
                        sum += closedForm.run(a, b);
                    }
                    open = true;
                    a = end.cEnd;
                    b = end.x;
                }
            }
            if (open) {
                sum += closedForm.run(a, b);
            }
            storeRgb(scatter, ray.pixel, sum);
        }
        counts.removals = removed;
        return counts;
    }

    const ScatteringTables& tables = *frame.tables;
    const ColumnWeights weights = columnWeights(tables, t, columns);
    const uint32_t channels = weights.channels;
    const uint32_t width = tables.terms * channels;
    PartialSumTree tree(weights.values, columns, width);
    std::array<double, kMaxTerms * kChannels> sums{};
    for (const SliceRay& ray : rays) {
        removeUpTo(ray.beta, [&tree](uint32_t j) { tree.remove(j); });
        const RowEnd end(ray.xEnd, mapColumns);
        tree.prefix(end.end(), sums);
        if (end.partial && s[end.last()] > ray.beta) {
            // The linear blend of the prefix sums inside column c_end, as lookupP reads it.
            const double fraction = double(end.x - end.cEnd);
            const double* w = weights.values.data() + size_t{end.end()} * width;
            for (uint32_t k = 0; k < width; ++k) {
                sums[k] += fraction * w[k];
            }
        }
        const std::array<glm::vec3, kMaxTerms> b = lookupBTerms(tables, ray.beta);
        glm::dvec3 sum(0.0);
        for (uint32_t i = 0; i < tables.terms; ++i) {
            for (uint32_t c = 0; c < kChannels; ++c) {
                sum[int(c)] += double(b[i][int(c)]) * sums[i * channels + (channels > 1 ? c : 0)];
            }
        }
        // The 1 / (D sin beta) factored out of the SVD.
        storeRgb(scatter, ray.pixel,
                 glm::vec3(sum / (double(f.lightDistance) * double(ray.sinBeta))));
    }
    counts.removals = removed;
    return counts;
}

}  // namespace vs::minmax
