// minderd --replay recognises with the recording's gallery: a session of the simulated robot
// recorded by the real minderd (the household enrolled and trained during it) is replayed by
// minderd with a fresh, empty data directory, and the identities it streams over its WebSocket
// are the recorded ones — the master named by the recorded person id, nobody named before the
// frame the live run first recognised with the household's model. The replay never touches the
// user's gallery: an enrolment during it goes to a throw-away gallery, and the data directory
// holds no gallery database afterwards.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <tuple>

#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/recording.hpp>

#include "support/child_process.hpp"
#include "support/http_client.hpp"
#include "support/project_binaries.hpp"
#include "support/sim_recording.hpp"

namespace {

namespace fs = std::filesystem;
using minder::test::ChildProcess;
using minder::test::kMinderd;
using nlohmann::json;
namespace srv = minder::server;

constexpr int kFrames = 120;  // 6 s at 20 fps: the household trained and the master recognised

struct TempDir {
  TempDir() : path(fs::temp_directory_path() / ("minder-minderd-replay-" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
};

// A track's answer: person id (or -1: nobody), name and role.
using Identity = std::tuple<std::int64_t, std::string, std::string>;

Identity identity_of(const json& track) {
  const json& i = track["identity"];
  return {i["person_id"].is_null() ? -1 : i["person_id"].get<std::int64_t>(), i["name"].is_null() ? "" : i["name"].get<std::string>(),
          i["role"].get<std::string>()};
}

// Every track identity of every `tracks` message, by frame seq.
using IdentitiesBySeq = std::map<std::uint64_t, std::set<Identity>>;

void add_tracks(IdentitiesBySeq& out, const json& message) {
  if (message.value("type", "") != "tracks") return;
  auto& at = out[message["seq"].get<std::uint64_t>()];
  for (const auto& t : message["tracks"]) at.insert(identity_of(t));
}

std::set<Identity> named(const IdentitiesBySeq& by_seq) {
  std::set<Identity> out;
  for (const auto& [seq, ids] : by_seq)
    for (const auto& id : ids)
      if (std::get<0>(id) != -1) out.insert(id);
  return out;
}

TEST(MinderdReplay, StreamsTheRecordedIdentitiesFromTheRecordedGalleryAndLeavesTheUsersGalleryAlone) {
  TempDir root;
  const fs::path recorded = root.path / "session";
  ASSERT_NO_FATAL_FAILURE(minder::test::record_sim_session(recorded, root.path / "live-data", kFrames));
  const auto recording = srv::open_recording(recorded);
  // The first snapshot with a recogniser: nobody can be named before its frame.
  const auto trained = std::find_if(recording.gallery.begin(), recording.gallery.end(),
                                    [](const srv::GallerySnapshot& g) { return g.model_file.has_value(); });
  const std::uint64_t household_from = trained == recording.gallery.end() ? kFrames : trained->from_seq;
  IdentitiesBySeq live;
  for (const auto& m : srv::read_json_lines(recorded / "messages.jsonl")) add_tracks(live, m);
  const auto live_named = named(live);
  ASSERT_FALSE(live_named.empty()) << "the live run named nobody";

  // The user's data directory of the replay: empty, so its own gallery would name nobody.
  const fs::path data = root.path / "replay-data";
  ChildProcess replay({kMinderd, "--replay", recorded.string(), "--replay-speed", "recorded", "--listen", "127.0.0.1:0",
                       "--data-dir", data.string(), "--log-level", "info"});
  ASSERT_TRUE(replay.wait_for_stderr("listening on http://", std::chrono::seconds(60))) << replay.err();
  std::smatch port;
  const std::string err = replay.err();
  ASSERT_TRUE(std::regex_search(err, port, std::regex(R"(listening on http://127\.0\.0\.1:(\d+))"))) << err;
  const auto p = static_cast<unsigned short>(std::stoi(port[1].str()));

  // An enrolment during the replay is answered, on the throw-away gallery.
  minder::test::HttpClient http(p);
  const auto created = http.request(boost::beast::http::verb::post, "/api/v1/people", R"({"name":"visitor","role":"master"})");
  EXPECT_EQ(created.status, 201u) << created.body;

  IdentitiesBySeq streamed;
  {
    minder::test::WsClient ws(p);
    try {
      for (;;) {  // until minderd closes the stream at the recording's end
        const auto m = ws.read();
        if (!m.binary) add_tracks(streamed, m.json());
      }
    } catch (const std::exception&) {
    }
  }
  ASSERT_EQ(replay.wait(std::chrono::seconds(60)), 0) << replay.err();
  ASSERT_FALSE(streamed.empty()) << replay.err();

  const auto streamed_named = named(streamed);
  EXPECT_FALSE(streamed_named.empty()) << "the replay named nobody: it did not recognise with the recorded gallery";
  for (const auto& id : streamed_named)
    EXPECT_TRUE(live_named.contains(id)) << "streamed person " << std::get<0>(id) << " (" << std::get<1>(id) << ", "
                                         << std::get<2>(id) << "), which the live run never named";
  bool master = false;
  for (const auto& id : streamed_named) master = master || std::get<2>(id) == "master";
  EXPECT_TRUE(master) << "the replay did not name the recorded master";
  for (const auto& [seq, ids] : streamed) {
    if (seq >= household_from) break;
    for (const auto& id : ids) EXPECT_EQ(std::get<0>(id), -1) << "frame " << seq << " named someone before the household's model applied";
  }

  EXPECT_FALSE(fs::exists(data / "gallery.sqlite")) << "the replay wrote to the user's gallery";
}

}  // namespace
