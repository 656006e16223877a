#include "passes/minmax/table_cache.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace vs::passes {

TableCache::TableCache(size_t capacity) : capacity_(capacity) {
    if (capacity_ == 0) {
        fail("TableCache: capacity 0 would recompute every frame's tables");
    }
}

TableCache::Lookup TableCache::get(const TableKey& key) {
    const auto hit = std::find_if(entries_.begin(), entries_.end(),
                                  [&key](const auto& entry) { return entry->key == key; });
    if (hit != entries_.end()) {
        entries_.splice(entries_.begin(), entries_, hit);
        return {entries_.front(), false};
    }
    auto set = std::make_shared<TableSet>();
    set->key = key;
    set->tables = minmax::makeScatteringTables(key.inputs);
    set->gpu = packTables(set->tables, key.colouredLight);
    ++computations_;
    entries_.push_front(std::move(set));
    if (entries_.size() > capacity_) {
        entries_.pop_back();
    }
    return {entries_.front(), true};
}

}  // namespace vs::passes
