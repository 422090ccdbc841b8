// The validator's parallel pass over one axis's values, reporting the lowest failing one.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sweep {

// Runs `chunk(begin, end, go_on)` over values 1..n-1, in chunks of 16 claimed by `threads`
// threads. `chunk` checks its values in order while go_on(k) says to and throws at the first bad
// one. The exception rethrown is the lowest value's, as a serial loop would find it, whatever the
// threads or their timing. Plain threads for this one-off section: ThreadSanitizer sees them whole
// (TBB's partitioner, inlined here, reports races with the uninstrumented libtbb).
template <class Chunk>
void check_in_parallel(unsigned threads, std::size_t n, Chunk&& chunk) {
    constexpr std::size_t chunk_size = 16;
    std::mutex mutex;  // guards `failure` and the stores to lowest_failure
    std::exception_ptr failure;
    std::atomic<std::size_t> lowest_failure{n};
    std::atomic<std::size_t> next{1};
    auto work = [&] {
        for (;;) {
            const std::size_t begin = next.fetch_add(chunk_size);
            if (begin >= n || begin >= lowest_failure.load()) return;
            std::size_t current = begin;
            auto go_on = [&](std::size_t k) {
                current = k;
                return k < lowest_failure.load();  // values past a known failure need no check
            };
            try {
                chunk(begin, std::min(n, begin + chunk_size), go_on);
            } catch (...) {
                std::lock_guard lock(mutex);
                if (current < lowest_failure.load()) {
                    failure = std::current_exception();
                    lowest_failure.store(current);
                }
            }
        }
    };
    const std::size_t chunks = n > 1 ? (n - 2) / chunk_size + 1 : 0;
    std::vector<std::thread> helpers;
    for (std::size_t t = 1; t < std::min<std::size_t>(threads, chunks); ++t) helpers.emplace_back(work);
    work();
    for (auto& helper : helpers) helper.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace sweep
