#pragma once
// The partial-sum tree of incremental integration (Baran et al. 2010): a Fenwick tree (binary
// indexed tree) over the columns of one slice, each column holding `width` values (SVD terms x
// colour channels). Both operations cost O(log columns * width): the prefix sum of the
// columns still in the tree, and the removal of one column (it turned from lit to shadowed).
// Sums are kept in double, so what the tree adds to float inputs is rounding far below
// theirs.

#include <cstdint>
#include <span>
#include <vector>

namespace vs::minmax {

class PartialSumTree {
public:
    /// `weights`: columns x width values, column j's at [j * width, (j + 1) * width). Every
    /// column starts in the tree. Linear time.
    PartialSumTree(std::span<const double> weights, uint32_t columns, uint32_t width);

    /// Takes column `column`'s weights out of every sum; each column is removed at most once.
    void remove(uint32_t column);

    /// out[k] = sum of value k over the columns in [0, end) still in the tree (end <= columns).
    void prefix(uint32_t end, std::span<double> out) const;

    uint32_t columns() const { return columns_; }
    uint32_t width() const { return width_; }

private:
    uint32_t columns_ = 0;
    uint32_t width_ = 0;
    std::vector<double> weights_;  ///< what remove() subtracts
    std::vector<double> nodes_;    ///< (columns + 1) x width; node n covers (n - lowbit(n), n]
};

}  // namespace vs::minmax
