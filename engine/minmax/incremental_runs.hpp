#pragma once
// The maximal lit runs of one slice's columns while columns turn from lit to shadowed one at a
// time: what incremental integration keeps for a directional light, whose per-column integral
// depends on the camera ray (exp(-sigma_t h / sin beta)), so that no fixed per-column weight
// can sit in a partial-sum tree; the closed form is summed per run instead (algorithm.md 7).
// A removal costs O(log runs); listing the runs below a column costs O(runs listed).

#include <cstddef>
#include <cstdint>
#include <map>

namespace vs::minmax {

class LitRuns {
public:
    /// Columns [0, columns), all lit: one run (none when columns is 0).
    explicit LitRuns(uint32_t columns);

    /// Column `column` (lit until now) turns shadowed: its run shrinks or splits in two.
    void remove(uint32_t column);

    /// Calls onRun(start, stop) for each maximal lit run clipped to [0, end), in order.
    template <typename OnRun>
    void forEachBefore(uint32_t end, OnRun&& onRun) const {
        for (auto it = runs_.begin(); it != runs_.end() && it->first < end; ++it) {
            onRun(it->first, it->second < end ? it->second : end);
        }
    }

    size_t size() const { return runs_.size(); }

private:
    std::map<uint32_t, uint32_t> runs_;  ///< start -> stop (exclusive), disjoint, not adjacent
};

}  // namespace vs::minmax
