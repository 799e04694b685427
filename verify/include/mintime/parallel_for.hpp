#pragma once
// Independent jobs spread over threads; results land by index, so they do not depend on the
// number of threads or on which thread ran which job.

#include <cstddef>
#include <functional>

namespace mintime {

/// Called after each finished job with the number finished so far and the total (serialized).
using ProgressCallback = std::function<void(std::size_t done, std::size_t total)>;

/// Threads to use for `requested` (0: the machine's hardware concurrency), at most `jobs`, at
/// least 1.
unsigned thread_count(unsigned requested, std::size_t jobs);

/// Runs body(i) for i in [0, count) on thread_count(threads, count) threads. The first exception
/// a job throws stops the remaining jobs from starting and is rethrown here.
void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& body,
                  const ProgressCallback& progress = {});

}  // namespace mintime
