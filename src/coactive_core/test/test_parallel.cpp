// parallelFor: every index once, worker ids in range, and an exception from any call reaching the caller.
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

#include "coactive_core/parallel.h"

namespace coactive {
namespace {

TEST(ParallelFor, CallsEveryIndexOnceWithWorkerIdsInRange) {
  for (int threads : {0, 1, 2, 5}) {
    std::vector<std::atomic<int>> calls(103);
    std::mutex mutex;
    std::set<int> workers;
    parallelFor(calls.size(), threads, [&](std::size_t i, int worker) {
      ++calls[i];
      std::lock_guard<std::mutex> lock(mutex);
      workers.insert(worker);
    });
    for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
    EXPECT_GE(*workers.begin(), 0);
    EXPECT_LT(*workers.rbegin(), std::max(threads, 1));
  }
  parallelFor(0, 4, [](std::size_t, int) { FAIL() << "no index to call"; });
}

TEST(ParallelFor, RethrowsTheFirstExceptionAfterJoining) {
  for (int threads : {1, 3}) {
    std::atomic<int> finished{0};
    try {
      parallelFor(1000, threads, [&](std::size_t i, int) {
        if (i == 7) throw std::runtime_error("index 7 failed");
        ++finished;
      });
      FAIL() << "the exception was swallowed";
    } catch (const std::runtime_error& error) {
      EXPECT_STREQ(error.what(), "index 7 failed");
    }
    EXPECT_LE(finished.load(), 999);
    if (threads == 1) EXPECT_EQ(finished.load(), 7) << "one thread stops handing out indices at the failure";
  }
}

}  // namespace
}  // namespace coactive
