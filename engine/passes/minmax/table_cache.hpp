#pragma once
// The SVD tables of recent frames, keyed on exactly what they depend on (minmax::TableInputs
// and whether the light is coloured, which decides the packing). A frame whose inputs match
// a cached entry takes its tables without recomputing them: with a still camera and light,
// or frames in flight that alternate between the same inputs, the SVD runs once.

#include <cstddef>
#include <list>
#include <memory>

#include "minmax/scattering_tables.hpp"
#include "passes/minmax/gpu_tables.hpp"

namespace vs::passes {

struct TableKey {
    minmax::TableInputs inputs;
    bool colouredLight = false;  ///< a projector texture: the sums keep three channels
    bool operator==(const TableKey&) const = default;
};

/// The tables as computed and as the GPU reads them. Immutable once made: slots share them.
struct TableSet {
    TableKey key;
    minmax::ScatteringTables tables;
    GpuTables gpu;
};

class TableCache {
public:
    /// Keeps the `capacity` most recently used entries (a few frames in flight, each with
    /// its own inputs, plus one to spare).
    explicit TableCache(size_t capacity = 4);

    struct Lookup {
        std::shared_ptr<const TableSet> set;
        bool computed = false;  ///< not cached: made by this call
    };
    Lookup get(const TableKey& key);

    /// Table sets made so far (cache misses), for reports and tests.
    size_t computations() const { return computations_; }

private:
    size_t capacity_;
    size_t computations_ = 0;
    std::list<std::shared_ptr<const TableSet>> entries_;  ///< most recently used first
};

}  // namespace vs::passes
