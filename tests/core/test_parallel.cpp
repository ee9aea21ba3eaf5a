// run_concurrently and parallel_for_each_index: every task and every loop item runs exactly once,
// a loop started inside one task is shared with the thread whose task has ended, failures come
// back to the caller, and one thread runs everything in order on the caller.
#include <minder/core/parallel.hpp>

#include "support/opencv_threads.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace mc = minder::core;
using Threads = minder::test::OpenCvThreads;

namespace {

// Waits (at most 10 s) until `flag` is set; true if it was.
bool wait_for(const std::atomic<bool>& flag) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!flag && std::chrono::steady_clock::now() < until) std::this_thread::yield();
  return flag;
}

}  // namespace

TEST(RunConcurrently, EveryTaskAndEveryLoopItemRunsOnce) {
  const Threads two(2);
  std::vector<std::atomic<int>> runs(3 * 50);
  std::vector<std::function<void()>> tasks;
  for (int t = 0; t < 3; ++t)
    tasks.push_back([&, t] { mc::parallel_for_each_index(50, [&](std::size_t i) { ++runs[t * 50 + i]; }); });
  mc::run_concurrently(tasks);
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
}

TEST(RunConcurrently, AThreadWhoseTaskEndedRunsItemsOfAnotherTasksLoop) {
  const Threads two(2);
  std::atomic<bool> second_item_ran{false}, first_item_saw_it{false};
  std::thread::id loop_owner, second_item_thread;
  const std::vector<std::function<void()>> tasks{
      [&] {
        loop_owner = std::this_thread::get_id();
        // The owner claims item 0 first and blocks in it: item 1 can only run on the other thread.
        mc::parallel_for_each_index(2, [&](std::size_t i) {
          if (i == 0) {
            first_item_saw_it = wait_for(second_item_ran);
          } else {
            second_item_thread = std::this_thread::get_id();
            second_item_ran = true;
          }
        });
      },
      [] {}};
  mc::run_concurrently(tasks);
  EXPECT_TRUE(first_item_saw_it);
  EXPECT_NE(second_item_thread, loop_owner);
}

TEST(RunConcurrently, FailuresReachTheCallerAfterEverythingFinished) {
  const Threads two(2);
  std::atomic<int> items{0};
  bool loop_failure_seen = false;
  const std::vector<std::function<void()>> tasks{
      [&] {
        try {
          mc::parallel_for_each_index(8, [&](std::size_t i) {
            ++items;
            if (i == 3) throw std::runtime_error("item 3");
          });
        } catch (const std::runtime_error& e) {
          loop_failure_seen = std::string(e.what()) == "item 3";
        }
      },
      [] { throw std::logic_error("task"); }};
  EXPECT_THROW(mc::run_concurrently(tasks), std::logic_error);
  EXPECT_EQ(items.load(), 8);
  EXPECT_TRUE(loop_failure_seen);
}

TEST(RunConcurrently, OneThreadRunsTheTasksInOrderOnTheCaller) {
  const Threads one(1);
  std::vector<int> order;
  const auto caller = std::this_thread::get_id();
  bool all_on_caller = true;
  std::vector<std::function<void()>> tasks;
  for (int t = 0; t < 3; ++t)
    tasks.push_back([&, t] {
      mc::parallel_for_each_index(2, [&](std::size_t i) {
        order.push_back(t * 10 + static_cast<int>(i));
        all_on_caller = all_on_caller && std::this_thread::get_id() == caller;
      });
    });
  mc::run_concurrently(tasks);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 10, 11, 20, 21}));
  EXPECT_TRUE(all_on_caller);
}
