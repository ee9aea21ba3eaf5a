#include <minder/core/recognize/retrainer.hpp>
#include <minder/core/thread_priority.hpp>

#include "support/face_patterns.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <thread>

namespace {

namespace rec = minder::core::recognize;
using minder::core::lower_this_thread_priority;
using minder::core::this_thread_nice;

TEST(ThreadPriority, LowersOnlyTheCallingThread) {
  const int before = this_thread_nice();
  int in_thread = -100;
  std::thread t([&] {
    EXPECT_FALSE(lower_this_thread_priority(before + 5));
    in_thread = this_thread_nice();
  });
  t.join();
  EXPECT_EQ(in_thread, std::min(before + 5, 19));
  EXPECT_EQ(this_thread_nice(), before);
}

TEST(ThreadPriority, NeverRaisesAPriority) {
  std::thread t([] {
    ASSERT_FALSE(lower_this_thread_priority(12));
    EXPECT_FALSE(lower_this_thread_priority(3));  // asked for more: left where it is, no error
    EXPECT_EQ(this_thread_nice(), 12);
  });
  t.join();
}

TEST(Retrainer, TrainsAtTheWorkersNiceValue) {
  auto holder = std::make_shared<rec::ModelHolder>();
  std::optional<int> nice_of_worker;
  rec::Retrainer trainer(holder, rec::RecognizerParams{}, [&](const rec::TrainingOutcome&) { nice_of_worker = this_thread_nice(); },
                         std::max(this_thread_nice(), 9));
  rec::TrainingJob job;
  for (int id = 1; id <= 2; ++id)
    for (int m = 0; m < 4; ++m) job.faces.push_back({minder::test::noisy_copy(minder::test::face_pattern(id), id * 10 + m), id});
  job.people = {{1, {1, "Ann", minder::core::Role::master}}, {2, {2, "Bob", minder::core::Role::known}}};
  trainer.submit(job);
  trainer.wait_idle();
  ASSERT_TRUE(nice_of_worker);
  EXPECT_EQ(*nice_of_worker, std::max(this_thread_nice(), 9));
  EXPECT_TRUE(holder->load()->recognizer);
}

}  // namespace
