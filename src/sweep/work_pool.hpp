// A fixed number of threads that take work items in order from a shared counter: the
// sweep's runs and bed preparations (each item is one single-threaded simulation, so
// threads share nothing but the counter and the callbacks' own locks).
#pragma once

#include <cstddef>
#include <functional>

namespace crater {

/// Calls work(i) for i in [0, count) on min(jobs, count) threads (jobs >= 1); the first
/// exception thrown by an item stops handing out new items and is rethrown here after
/// every thread has finished its current item.
void runWorkPool(std::size_t count, int jobs, const std::function<void(std::size_t)>& work);

}  // namespace crater
