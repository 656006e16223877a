#include "minmax/incremental_tree.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace vs::minmax {

namespace {

uint32_t lowestBit(uint32_t n) {
    return n & (~n + 1u);
}

}  // namespace

PartialSumTree::PartialSumTree(std::span<const double> weights, uint32_t columns, uint32_t width)
    : columns_(columns), width_(width), weights_(weights.begin(), weights.end()) {
    if (weights.size() != size_t{columns} * width) {
        fail("PartialSumTree: {} weights for {} columns x {}", weights.size(), columns, width);
    }
    nodes_.assign(size_t{columns + 1} * width, 0.0);
    std::copy(weights.begin(), weights.end(), nodes_.begin() + width);
    // Each node adds itself into its parent: node n's sum is complete when n is reached.
    for (uint32_t n = 1; n <= columns; ++n) {
        const uint32_t parent = n + lowestBit(n);
        if (parent <= columns) {
            for (uint32_t k = 0; k < width; ++k) {
                nodes_[size_t{parent} * width + k] += nodes_[size_t{n} * width + k];
            }
        }
    }
}

void PartialSumTree::remove(uint32_t column) {
    const double* w = weights_.data() + size_t{column} * width_;
    for (uint32_t n = column + 1; n <= columns_; n += lowestBit(n)) {
        double* node = nodes_.data() + size_t{n} * width_;
        for (uint32_t k = 0; k < width_; ++k) {
            node[k] -= w[k];
        }
    }
}

void PartialSumTree::prefix(uint32_t end, std::span<double> out) const {
    std::fill(out.begin(), out.begin() + width_, 0.0);
    for (uint32_t n = std::min(end, columns_); n > 0; n -= lowestBit(n)) {
        const double* node = nodes_.data() + size_t{n} * width_;
        for (uint32_t k = 0; k < width_; ++k) {
            out[k] += node[k];
        }
    }
}

}  // namespace vs::minmax
