// Ordered parallel work with a bounded window: the render loop of `knot render`.
// Workers compute items in any order; the calling thread consumes them in
// index order; at most `window` items are claimed but not yet consumed, so the
// memory held does not grow with the number of items.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

namespace knot::cli {

// Computes item `index` on worker thread `worker` (0..jobs-1) and returns its bytes.
using PipelineWork = std::function<std::vector<std::uint8_t>(int worker, std::int64_t index)>;
// Receives item `index` on the calling thread, in order 0, 1, 2, ...
using PipelineSink = std::function<void(std::int64_t index, std::vector<std::uint8_t>& bytes)>;

// Runs work for every index in [0, count) on `jobs` threads (jobs >= 1,
// window >= 1). The first exception thrown by work or sink stops the run and
// is rethrown here after every thread has joined; items after it are skipped.
void run_ordered(int jobs, std::int64_t count, int window, const PipelineWork& work,
                 const PipelineSink& sink);

} // namespace knot::cli
