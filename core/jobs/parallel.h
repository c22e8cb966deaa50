#pragma once
// Deterministic parallel loop: work items are independent and each writes only its own
// output, so the result is identical for any thread count.
//
//   hl::parallelFor(rows, threads, [&](int r) { renderRow(r); });

#include <functional>

namespace hl {

// Number of worker threads to use when the caller passes 0 (hardware concurrency, >= 1).
int defaultThreadCount();

// Calls fn(i) for i in [0, n) on `threads` threads (0 = default). Exceptions thrown by fn
// are rethrown on the calling thread (the first one, by index).
void parallelFor(int n, int threads, const std::function<void(int)>& fn);

}  // namespace hl
