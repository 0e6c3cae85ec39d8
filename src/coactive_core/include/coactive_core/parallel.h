#pragma once
// One small parallel loop for the stack (the sampler's slots, the features of a candidate set, the evaluation's
// jobs), so that thread handling and exception propagation are written once.

#include <cstddef>
#include <functional>

namespace coactive {

/// Calls body(index, worker) for every index in [0, count) on min(threads, count) threads, the calling thread among
/// them. Indices are handed out in increasing order from a shared counter, so earlier indices start first; `worker`
/// (0 .. threads - 1) names the calling thread, for per-thread state (worker 0 is the caller). Returns when every call
/// has returned. The first exception a call throws stops the hand-out of further indices and is rethrown here after
/// all threads have joined. threads < 1 counts as 1.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t index, int worker)>& body);

}  // namespace coactive
