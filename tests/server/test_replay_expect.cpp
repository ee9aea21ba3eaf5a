// The --expect comparison: what the tolerances forgive and what they catch.
#include <gtest/gtest.h>

#include <minder/server/replay/expect.hpp>

namespace {

using nlohmann::json;
using minder::server::compare_messages;
using minder::server::Tolerances;

std::vector<json> session() {
  std::vector<json> m;
  for (int seq = 0; seq < 3; ++seq) {
    const double t = seq / 15.0;
    m.push_back({{"type", "tracks"}, {"seq", seq}, {"t", t}, {"tracks", {{{"id", 1}, {"box", {10.0 + seq, 20.0, 40.0, 50.0}}, {"state", "confirmed"}}}}});
    m.push_back({{"type", "attention"}, {"seq", seq}, {"t", t}, {"track_id", 1}, {"yaw", 12.0}, {"dwell_ms", 66.7 * seq}});
    m.push_back({{"type", "control"}, {"seq", seq}, {"t", t}, {"state", "following"},
                 {"wheels", {{"command", "forward"}, {"left", 0.3}, {"right", 0.3}}},
                 {"ptz", {{"command", "none"}, {"pan_speed", 0.0}, {"pan_deg", 4.0}}}});
  }
  m.push_back({{"type", "identity"}, {"seq", 1}, {"t", 1 / 15.0}, {"track_id", 1}, {"person_id", nullptr}, {"role", "stranger"}});
  return m;
}

TEST(ReplayExpect, IdenticalOutputMatchesEveryFrame) {
  const auto r = compare_messages(session(), session());
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.frames, 3u);
  EXPECT_EQ(r.matched, 3u);
  EXPECT_EQ(r.identity_changes_expected, 1u);
  EXPECT_EQ(r.identity_changes_got, 1u);
}

TEST(ReplayExpect, DifferencesInsideTheTolerancesMatch) {
  auto got = session();
  got[0]["tracks"][0]["box"][0] = 11.5;   // 1.5 px < 2 px
  got[0]["t"] = got[0]["t"].get<double>() + 0.0005;  // 0.5 ms < 1 ms
  got[1]["yaw"] = 12.4;                   // 0.4° < 0.5°
  got[4]["dwell_ms"] = 66.7 + 0.9;        // < 1 ms
  got[2]["wheels"]["left"] = 0.30001;     // relative 1e-5 < 1e-4
  const auto r = compare_messages(session(), got);
  EXPECT_TRUE(r.ok()) << r.to_json().dump(2);
}

TEST(ReplayExpect, DifferencesBeyondTheTolerancesAreNamed) {
  auto got = session();
  got[3]["tracks"][0]["box"][1] = 23.0;  // 3 px off, frame 1
  const auto r = compare_messages(session(), got);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.matched, 2u);
  ASSERT_EQ(r.mismatches.size(), 1u);
  EXPECT_EQ(r.mismatches[0]["seq"], 1);
  EXPECT_EQ(r.mismatches[0]["type"], "tracks");
  EXPECT_EQ(r.mismatches[0]["path"], "/tracks/0/box/1");
  EXPECT_EQ(r.commands_mismatched, 0u);

  Tolerances loose;
  loose.box_px = 5.0;
  EXPECT_TRUE(compare_messages(session(), got, loose).ok());
}

TEST(ReplayExpect, CommandAndIdentityDifferencesAreCounted) {
  auto got = session();
  got[8]["ptz"]["pan_speed"] = 10.0;  // frame 2's control
  got.erase(got.begin() + 9);         // the identity change is gone
  const auto r = compare_messages(session(), got);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.commands_mismatched, 1u);
  EXPECT_EQ(r.identity_changes_expected, 1u);
  EXPECT_EQ(r.identity_changes_got, 0u);
  EXPECT_EQ(r.matched, 1u);  // frames 1 (identity missing) and 2 (command) differ
}

TEST(ReplayExpect, MissingAndExtraFramesDoNotMatch) {
  auto got = session();
  got.push_back({{"type", "tracks"}, {"seq", 7}, {"t", 0.5}, {"tracks", json::array()}});
  std::erase_if(got, [](const json& m) { return m["seq"] == 0; });
  const auto r = compare_messages(session(), got);
  EXPECT_EQ(r.frames, 4u);
  EXPECT_EQ(r.matched, 2u);
  EXPECT_FALSE(r.ok());
}

TEST(ReplayExpect, MessageOrderWithinAFrameDoesNotMatter) {
  auto got = session();
  std::swap(got[0], got[2]);
  EXPECT_TRUE(compare_messages(session(), got).ok());
}

}  // namespace
