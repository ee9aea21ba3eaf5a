#include <minder/server/background_queue.hpp>

#include <minder/core/thread_priority.hpp>

#include "../../server/src/routes/gallery_routes.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <future>
#include <mutex>
#include <thread>
#include <vector>

namespace {

using minder::server::BackgroundQueue;

// Holds the queue's thread in its first job until released, so what waits is known exactly.
struct Blocker {
  std::promise<void> started, release;
  std::shared_future<void> released{release.get_future().share()};
  std::function<void()> job() {
    return [this] {
      started.set_value();
      released.wait();
    };
  }
};

TEST(BackgroundQueue, RunsJobsOneAtATimeInOrderOnOneThread) {
  BackgroundQueue queue(16, 0);
  std::mutex mu;
  std::vector<int> order;
  std::vector<std::thread::id> threads;
  for (int i = 0; i < 10; ++i)
    ASSERT_TRUE(queue.try_post([&, i] {
      std::lock_guard lock(mu);
      order.push_back(i);
      threads.push_back(std::this_thread::get_id());
    }));
  queue.join();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  for (const auto& t : threads) EXPECT_EQ(t, threads.front());
  EXPECT_NE(threads.front(), std::this_thread::get_id());
}

TEST(BackgroundQueue, RefusesJobsBeyondItsCapacityUntilOneFinishes) {
  BackgroundQueue queue(3, 0);
  Blocker blocker;
  ASSERT_TRUE(queue.try_post(blocker.job()));
  blocker.started.get_future().wait();
  int ran = 0;
  EXPECT_TRUE(queue.try_post([&] { ++ran; }));
  EXPECT_TRUE(queue.try_post([&] { ++ran; }));
  EXPECT_EQ(queue.pending(), 3U);
  EXPECT_FALSE(queue.try_post([&] { ran += 100; }));  // refused: never runs
  blocker.release.set_value();
  std::promise<void> fourth;
  for (;;) {  // a slot frees as soon as the running job ends
    if (queue.try_post([&] { fourth.set_value(); })) break;
    std::this_thread::yield();
  }
  fourth.get_future().wait();
  queue.join();
  EXPECT_EQ(ran, 2);
  EXPECT_EQ(queue.pending(), 0U);
}

TEST(BackgroundQueue, RunsItsJobsAtTheGivenNiceValue) {
  const int target = std::max(minder::core::this_thread_nice(), 10);
  BackgroundQueue queue(4, target);
  int nice = -100;
  ASSERT_TRUE(queue.try_post([&] { nice = minder::core::this_thread_nice(); }));
  queue.join();
  EXPECT_EQ(nice, target);
  EXPECT_LT(minder::core::this_thread_nice(), target + 1);  // the poster keeps its own
}

TEST(BackgroundQueue, AFullGalleryQueueIsAnswered503GalleryBusyAtOnce) {
  BackgroundQueue queue(1, 0);
  Blocker blocker;
  ASSERT_TRUE(queue.try_post(blocker.job()));
  blocker.started.get_future().wait();
  std::optional<minder::api::Response> answer;
  bool worked = false;
  minder::server::gallery_routes::on_queue(queue, [&](minder::api::Response r) { answer = std::move(r); },
                                           [&] {
                                             worked = true;
                                             return minder::api::Response::json({});
                                           });
  ASSERT_TRUE(answer);  // on the caller's thread, before the queue moves
  EXPECT_EQ(answer->status, boost::beast::http::status::service_unavailable);
  EXPECT_EQ(nlohmann::json::parse(answer->body)["error"]["code"], "gallery_busy") << answer->body;
  EXPECT_NE(std::find(answer->headers.begin(), answer->headers.end(), std::pair<std::string, std::string>{"Retry-After", "1"}),
            answer->headers.end());
  blocker.release.set_value();
  queue.join();
  EXPECT_FALSE(worked);
}

TEST(BackgroundQueue, GalleryWorkRepliesFromTheQueueWithItsResponseOrItsError) {
  BackgroundQueue queue(4, 0);
  std::promise<minder::api::Response> ok, failed;
  minder::server::gallery_routes::on_queue(queue, [&](minder::api::Response r) { ok.set_value(std::move(r)); },
                                           [] { return minder::api::Response::json({{"done", true}}); });
  minder::server::gallery_routes::on_queue(queue, [&](minder::api::Response r) { failed.set_value(std::move(r)); },
                                           []() -> minder::api::Response {
                                             throw minder::api::ApiError(boost::beast::http::status::not_found, "not_found", "no one");
                                           });
  EXPECT_EQ(ok.get_future().get().status, boost::beast::http::status::ok);
  EXPECT_EQ(failed.get_future().get().status, boost::beast::http::status::not_found);
}

}  // namespace
