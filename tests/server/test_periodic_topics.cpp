// When the devices and status topics publish: a 1 s beat of frame time, devices also on a link
// status change, and a rewound clock (a restarted source) starts the beat again.
#include <minder/server/periodic_topics.hpp>

#include <gtest/gtest.h>

namespace {

using minder::hw::LinkState;
using minder::hw::LinkStatus;
using minder::server::PeriodicTopics;

std::vector<LinkState> links(LinkStatus ptz) {
  LinkState l;
  l.name = "ptz";
  l.status = ptz;
  return {l};
}

TEST(PeriodicTopics, BothOnTheFirstFrameThenOnceASecondOfFrameTime) {
  PeriodicTopics p;
  const auto up = links(LinkStatus::connected);
  int devices = 0, status = 0;
  for (int i = 0; i <= 90; ++i) {  // 3 s at 30 fps: t = 0, 1, 2, 3 are due
    const auto due = p.on_frame(i / 30.0, up);
    devices += due.devices;
    status += due.status;
    if (i % 30 == 0) {
      EXPECT_TRUE(due.status) << "frame " << i;
    }
  }
  EXPECT_EQ(status, 4);
  EXPECT_EQ(devices, 4);
}

TEST(PeriodicTopics, ALinkStatusChangePublishesDevicesAtOnceButNotStatus) {
  PeriodicTopics p;
  (void)p.on_frame(0.0, links(LinkStatus::connected));
  const auto down = p.on_frame(0.1, links(LinkStatus::reconnecting));
  EXPECT_TRUE(down.devices);
  EXPECT_FALSE(down.status);
  EXPECT_FALSE(p.on_frame(0.2, links(LinkStatus::reconnecting)).devices);
  EXPECT_TRUE(p.on_frame(0.3, {}).devices);  // the device set went away
}

TEST(PeriodicTopics, ARewoundClockIsDue) {
  PeriodicTopics p;
  (void)p.on_frame(5.0, {});
  EXPECT_FALSE(p.on_frame(5.5, {}).status);
  EXPECT_TRUE(p.on_frame(0.0, {}).status);
  EXPECT_FALSE(p.on_frame(0.5, {}).status);
  EXPECT_TRUE(p.on_frame(1.0, {}).status);
}

}  // namespace
