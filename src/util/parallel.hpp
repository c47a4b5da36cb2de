// SPDX-License-Identifier: Apache-2.0
// Independent jobs 0..count-1 on `threads` threads (0: every core), each job taken once from a
// shared counter. Each job writes only its own result, so the outcome does not depend on the
// thread count; the first exception a job throws is rethrown here after all threads end.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace asmplan {

template <class Job>
void parallel_for(std::size_t count, int threads, const Job& job) {
    const int workers = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&] {
        for (std::size_t k = next++; k < count; k = next++) {
            try {
                job(k);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failure_mutex);
                if (!failure) failure = std::current_exception();
                next = count;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < workers && static_cast<std::size_t>(t) < count; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace asmplan
