#include "minmax/incremental_runs.hpp"

#include <iterator>

#include "core/error.hpp"

namespace vs::minmax {

LitRuns::LitRuns(uint32_t columns) {
    if (columns > 0) {
        runs_.emplace(0u, columns);
    }
}

void LitRuns::remove(uint32_t column) {
    auto it = runs_.upper_bound(column);
    if (it == runs_.begin() || std::prev(it)->second <= column) {
        fail("LitRuns::remove: column {} is not lit", column);
    }
    --it;
    const uint32_t start = it->first;
    const uint32_t stop = it->second;
    if (start == column) {
        runs_.erase(it);
    } else {
        it->second = column;
    }
    if (column + 1 < stop) {
        runs_.emplace(column + 1, stop);
    }
}

}  // namespace vs::minmax
