#pragma once
// The 4D operations' tasks (sec. 4.15.2: one per target item, in parallel): count tasks on up to
// a number of worker threads, with a progress callback on the calling thread every 20 ms. The
// first failure, or an exception from the callback (a Cancel), sets the cancel flag the other
// tasks read and is rethrown once all have ended, so that the caller commits nothing.

#include "MeshSegLogicExport.h"

#include <atomic>
#include <cstddef>
#include <functional>

namespace meshseg {

/// Runs task(i, cancel) for every i below \p count on up to \p threads workers (0: the cores).
/// \p progress runs on the calling thread every 20 ms while tasks run. Rethrows the failure that
/// stopped the others (not the OperationCancelled they then saw), or the callback's exception.
MESHSEGLOGIC_EXPORT void RunItemTasks(size_t count, int threads, const std::function<void()>& progress,
                                      const std::function<void(size_t, const std::atomic<bool>&)>& task);

} // namespace meshseg
