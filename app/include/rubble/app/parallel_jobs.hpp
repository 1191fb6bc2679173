// J runs at once on one process's threads, as `rubble campaign` and `rubble convergence` run them:
// each job a thread with its own TBB arena of its share of the threads, taking the next item until
// there is none; the first exception stops every job after its current item and is rethrown.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>

namespace rubble::app {

/// Runs `work(k)` inside its job's arena for each k that `next()` hands out (next is called from
/// several threads) until it returns empty, with `jobs` jobs sharing `threads` (the remainder to
/// the first jobs, at least one each).
void runParallelJobs(int jobs, int threads, const std::function<std::optional<std::size_t>()>& next,
                     const std::function<void(std::size_t)>& work);

}  // namespace rubble::app
