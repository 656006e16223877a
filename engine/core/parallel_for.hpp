#pragma once
// A fixed number of std::threads working through the indices of a loop. Which thread runs
// which index is left to chance, so a caller whose result must not depend on the thread count
// writes each index's result to its own place.

#include <cstddef>
#include <cstdint>
#include <functional>

namespace vs {

/// Runs task(i) for every i in [0, count) on `threads` threads (the calling thread is one of
/// them; at least 1, at most count), each taking the next index not yet taken. The first
/// exception a task throws stops the hand-out; it is rethrown once every thread has finished.
void parallelFor(size_t count, uint32_t threads, const std::function<void(size_t)>& task);

}  // namespace vs
