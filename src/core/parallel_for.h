// parallel_for.h — dynamic scheduling of index ranges over a few std::threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace sensorsim {

/// Calls body(begin, end) on consecutive chunks of [0, n) of at most `chunk` items, handed out
/// in order to `threads` workers (the caller is one of them) as each finishes its last chunk.
/// body must not throw. Which thread runs which chunk varies; results must not depend on it.
template <typename Body>
void parallel_for(size_t n, int threads, size_t chunk, const Body& body) {
    if (n == 0) return;
    chunk = std::max<size_t>(chunk, 1);
    const size_t chunks = (n + chunk - 1) / chunk;
    const int workers = static_cast<int>(std::min<size_t>(static_cast<size_t>(std::max(threads, 1)), chunks));
    std::atomic<size_t> next{0};
    auto work = [&]() {
        for (;;) {
            const size_t c = next.fetch_add(1, std::memory_order_relaxed);
            if (c >= chunks) return;
            const size_t begin = c * chunk;
            body(begin, std::min(n, begin + chunk));
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(static_cast<size_t>(workers > 0 ? workers - 1 : 0));
    for (int i = 1; i < workers; ++i) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
}

}  // namespace sensorsim
