#pragma once
// Long work from Python: run with the GIL released, on a worker thread, while the calling
// thread wakes every 50 ms to let Python check its signals. Ctrl-C (or any handler that
// raises) cancels the work through its JobContext and the Python exception propagates once
// the work has stopped; the work's own exceptions are rethrown with the GIL held, so pybind11
// turns them into Python exceptions with the same messages.
//
//   auto rows = hl::py::cancellable([&](const hl::JobContext& ctx) { return computeGridField(..., ctx); });
#include <pybind11/pybind11.h>

#include <chrono>
#include <exception>
#include <future>
#include <optional>
#include <thread>

#include "jobs/progress.h"

namespace hl::py {

template <class F>
auto cancellable(F&& work) -> decltype(work(std::declval<const JobContext&>())) {
  using R = decltype(work(std::declval<const JobContext&>()));
  CancelFlag cancel{false};
  const JobContext ctx(&cancel, nullptr);
  std::packaged_task<R()> task([&] { return work(ctx); });
  std::future<R> result = task.get_future();
  bool interrupted = false;
  {
    pybind11::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (result.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      pybind11::gil_scoped_acquire acquire;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;  // the KeyboardInterrupt stays set until we return
        cancel.store(true);
      }
    }
    worker.join();
  }
  if (interrupted) throw pybind11::error_already_set();
  return result.get();
}

}  // namespace hl::py
