#pragma once
// Deterministic parallel loop: work items are independent and each writes only its own
// output, so the result is identical for any thread count. Loops run on TBB, the scheduler
// OpenCV's own parallel loops use, so nesting OpenCV inside a loop shares one worker pool
// instead of stacking threads; ThreadBudget caps the whole process (our loops and OpenCV's).
//
//   hl::parallelFor(rows, threads, [&](int r) { renderRow(r); });
//   const hl::ThreadBudget budget(options.threads);   // a command's --threads, for its lifetime

#include <functional>
#include <memory>

namespace hl {

// Number of worker threads to use when the caller passes 0 (hardware concurrency, >= 1).
int defaultThreadCount();

// Calls fn(i) for i in [0, n) on `threads` threads (0 = default). Exceptions thrown by fn
// are rethrown on the calling thread (the first one, by index).
void parallelFor(int n, int threads, const std::function<void(int)>& fn);

// While alive, at most `threads` threads compute at once in the whole process, OpenCV's
// included (0: no cap beyond the cores). The tightest of several live budgets applies.
class ThreadBudget {
 public:
  explicit ThreadBudget(int threads);
  ~ThreadBudget();
  ThreadBudget(const ThreadBudget&) = delete;
  ThreadBudget& operator=(const ThreadBudget&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hl
