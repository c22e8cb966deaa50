// parallelFor (core/jobs/parallel.h): every index once at any thread count, errors rethrown,
// and one thread budget for our loops and the OpenCV loops run inside them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "jobs/parallel.h"

namespace hl {
namespace {

TEST(ParallelFor, EveryIndexOnceAtAnyThreadCount) {
  for (int threads : {0, 1, 2, 7}) {
    std::vector<std::atomic<int>> seen(1000);
    parallelFor(1000, threads, [&](int i) { ++seen[static_cast<size_t>(i)]; });
    for (const auto& s : seen) ASSERT_EQ(s.load(), 1) << threads << " threads";
  }
  parallelFor(0, 2, [](int) { FAIL() << "no index in an empty loop"; });
}

TEST(ParallelFor, AnErrorReachesTheCaller) {
  for (int threads : {1, 2}) {
    try {
      parallelFor(50, threads, [](int i) {
        if (i == 17) throw std::runtime_error("item 17");
      });
      FAIL() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "item 17");
    }
  }
}

// OpenCV's own loops (SIFT, batchDistance, ...) run inside our work items. With parallelFor on
// std::thread beside OpenCV's TBB pool, 2 items each with a nested OpenCV loop kept 3 threads
// busy on 2 cores; now both share TBB's pool and a budget caps the two together.
TEST(ParallelFor, OurLoopsAndOpenCvsShareOneThreadBudget) {
  const ThreadBudget budget(2);
  std::mutex m;
  std::set<std::thread::id> threads;
  std::atomic<int> busy{0}, most{0};
  const auto enter = [&] {
    {
      std::lock_guard<std::mutex> lock(m);
      threads.insert(std::this_thread::get_id());
    }
    const int now = ++busy;
    for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
    }
  };
  parallelFor(8, 2, [&](int) {
    cv::parallel_for_(cv::Range(0, 16), [&](const cv::Range& r) {
      for (int k = r.start; k < r.end; ++k) {
        enter();
        std::this_thread::sleep_for(std::chrono::microseconds(300));
        --busy;
      }
    });
  });
  EXPECT_LE(most.load(), 2);
  EXPECT_LE(threads.size(), 2u);
}

}  // namespace
}  // namespace hl
