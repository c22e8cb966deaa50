#include "jobs/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <optional>
#include <thread>
#include <vector>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/global_control.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/partitioner.h>
#include <oneapi/tbb/task_arena.h>

namespace hl {

int defaultThreadCount() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

void parallelFor(int n, int threads, const std::function<void(int)>& fn) {
  if (n <= 0) return;
  if (threads <= 0) threads = defaultThreadCount();
  threads = std::min(threads, n);
  if (threads == 1) {
    for (int i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::exception_ptr> errors(static_cast<size_t>(n));
  std::atomic<bool> failed{false};
  // An arena of `threads` slots (this thread is one): the loop never uses more, and OpenCV's
  // loops inside take their workers from the same TBB pool rather than adding threads.
  oneapi::tbb::task_arena arena(threads);
  arena.execute([&] {
    oneapi::tbb::parallel_for(
        oneapi::tbb::blocked_range<int>(0, n, 1),
        [&](const oneapi::tbb::blocked_range<int>& r) {
          for (int i = r.begin(); i < r.end(); ++i) {
            if (failed.load(std::memory_order_relaxed)) return;
            try {
              fn(i);
            } catch (...) {
              errors[static_cast<size_t>(i)] = std::current_exception();
              failed = true;
            }
          }
        },
        oneapi::tbb::simple_partitioner());
  });
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

struct ThreadBudget::Impl {
  std::optional<oneapi::tbb::global_control> limit;
};

ThreadBudget::ThreadBudget(int threads) : impl_(std::make_unique<Impl>()) {
  if (threads > 0)
    impl_->limit.emplace(oneapi::tbb::global_control::max_allowed_parallelism, static_cast<size_t>(threads));
}

ThreadBudget::~ThreadBudget() = default;

}  // namespace hl
