#include "visemelab/common/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace vl {

TEST(WorkerPool, EveryItemRunsExactlyOnce) {
  std::vector<std::atomic<int>> runs(1000);
  parallel_for(runs.size(), 3, [&](std::size_t i) { ++runs[i]; });
  for (const auto& r : runs) ASSERT_EQ(r.load(), 1);
}

TEST(WorkerPool, UsesAtMostTheThreadsAskedForAndTheCallingThread) {
  std::mutex m;
  std::set<std::thread::id> ids;
  run_workers(2, 50, [&](const NextItem& next) {
    while (next()) {
      std::lock_guard lock(m);
      ids.insert(std::this_thread::get_id());
    }
  });
  EXPECT_LE(ids.size(), 2u);
  int workers = 0;
  run_workers(8, 3, [&](const NextItem&) { std::lock_guard lock(m); ++workers; });
  EXPECT_EQ(workers, 3);  // never more threads than items
  workers = 0;
  run_workers(4, 0, [&](const NextItem& next) { std::lock_guard lock(m); ++workers; EXPECT_FALSE(next()); });
  EXPECT_EQ(workers, 1);
}

TEST(WorkerPool, FirstErrorIsRethrownAndStopsNewItems) {
  std::atomic<int> started{0};
  try {
    parallel_for(1000, 1, [&](std::size_t i) {
      ++started;
      if (i == 4) throw std::runtime_error("item 4 is bad");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 4 is bad");
  }
  EXPECT_EQ(started.load(), 5);
  // With several threads every thread may finish the item it holds, no more.
  started = 0;
  EXPECT_THROW(parallel_for(1000, 2, [&](std::size_t) {
                 ++started;
                 throw std::logic_error("each item fails");
               }),
               std::logic_error);
  EXPECT_LE(started.load(), 2);
}

}  // namespace vl
