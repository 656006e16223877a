#include "core/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace vs {

void parallelFor(size_t count, uint32_t threads, const std::function<void(size_t)>& task) {
    if (count == 0) {
        return;
    }
    std::atomic<size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex mutex;  // guards firstError
    std::exception_ptr firstError;
    const auto worker = [&] {
        try {
            for (size_t i = next++; i < count && !stop; i = next++) {
                task(i);
            }
        } catch (...) {
            const std::lock_guard lock(mutex);
            if (!firstError) {
                firstError = std::current_exception();
            }
            stop = true;
        }
    };

    const auto threadCount =
        static_cast<uint32_t>(std::clamp<size_t>(threads, 1, std::min<size_t>(count, UINT32_MAX)));
    std::vector<std::thread> started;
    started.reserve(threadCount - 1);
    const auto joinAll = [&started] {
        for (std::thread& t : started) {
            t.join();
        }
    };
    try {
        for (uint32_t i = 1; i < threadCount; ++i) {
            started.emplace_back(worker);
        }
    } catch (...) {
        stop = true;  // could not start a thread: let the started ones finish, then report
        joinAll();
        throw;
    }
    worker();  // the calling thread works too
    joinAll();
    if (firstError) {
        std::rethrow_exception(firstError);
    }
}

}  // namespace vs
