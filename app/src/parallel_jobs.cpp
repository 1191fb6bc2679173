// J jobs, each a thread with its own TBB arena of threads / J (parallel_jobs.hpp).
#include "rubble/app/parallel_jobs.hpp"

#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rubble::app {

void runParallelJobs(int jobs, int threads, const std::function<std::optional<std::size_t>()>& next,
                     const std::function<void(std::size_t)>& work) {
    std::vector<std::thread> workers;
    std::mutex failure_mutex;
    std::exception_ptr failure;
    for (int j = 0; j < jobs; ++j) {
        const int share = std::max(1, threads / jobs + (j < threads % jobs ? 1 : 0));
        workers.emplace_back([&, share] {
            tbb::task_arena arena(share);
            try {
                for (auto k = next(); k; k = next()) {
                    arena.execute([&] { work(*k); });
                    std::lock_guard lock(failure_mutex);
                    if (failure) break;
                }
            } catch (...) {
                std::lock_guard lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
        });
    }
    for (auto& w : workers) w.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace rubble::app
