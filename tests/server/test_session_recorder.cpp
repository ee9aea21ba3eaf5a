// SessionRecorder writes on its own strand: on_frame() never waits for the disk, at most
// max_queued frames wait, the rest are dropped whole and counted (the manifest says how many),
// a gallery snapshot is kept even when its frame is dropped, and finish() waits for the queue;
// after max_frames it records nothing more and calls on_full once.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <thread>

#include <boost/asio/io_context.hpp>

#include <minder/server/record/session_recorder.hpp>
#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/recording.hpp>

namespace {

namespace fs = std::filesystem;
namespace srv = minder::server;
using nlohmann::json;

struct TempDir {
  TempDir() : path(fs::temp_directory_path() / ("minder-recorder-" + std::to_string(::getpid()))) { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
};

minder::core::Frame frame(std::uint64_t seq) {
  return {seq, 0.05 * static_cast<double>(seq), cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20, static_cast<double>(seq)))};
}

std::vector<srv::StreamMessage> messages_of(std::uint64_t seq) {
  return {{"tracks", {{"type", "tracks"}, {"seq", seq}, {"t", 0.05 * static_cast<double>(seq)}, {"tracks", json::array()}}},
          {"events", {{"type", "event"}, {"seq", seq}}}};
}

TEST(SessionRecorder, AFullQueueDropsFramesWithoutWaitingAndKeepsTheirGallery) {
  TempDir dir;
  boost::asio::io_context disk;  // not running yet: the disk is "stuck"
  srv::RecordOptions options;
  options.dir = dir.path / "rec";
  options.encoding = "png";
  options.max_queued = 2;
  srv::SessionRecorder recorder(options, json::object(), disk.get_executor());

  srv::FrameOutcome plain, with_model;
  with_model.new_model = std::make_shared<minder::core::recognize::RecognitionModel>();
  for (std::uint64_t seq = 0; seq < 5; ++seq) {
    const auto f = frame(seq);
    const auto messages = messages_of(seq);
    recorder.on_frame({f, seq == 3 ? with_model : plain, messages});
  }
  EXPECT_EQ(recorder.frames(), 0u);  // nothing written: on_frame did not wait for the disk
  EXPECT_EQ(recorder.dropped(), 3u);

  std::thread writer([&] { disk.run(); });
  recorder.finish();
  writer.join();
  EXPECT_EQ(recorder.frames(), 2u);

  const auto recording = srv::open_recording(options.dir);
  ASSERT_EQ(recording.frames.size(), 2u);
  EXPECT_EQ(recording.frames[0].seq, 0u);
  EXPECT_EQ(recording.frames[1].seq, 1u);
  EXPECT_EQ(recording.manifest["dropped_frames"], 3);
  EXPECT_TRUE(recording.manifest["complete"].get<bool>());
  ASSERT_EQ(recording.gallery.size(), 1u);  // frame 3's snapshot, though frame 3 was dropped
  EXPECT_EQ(recording.gallery[0].from_seq, 3u);
  const auto recorded = srv::read_json_lines(options.dir / "messages.jsonl");
  ASSERT_EQ(recorded.size(), 2u);  // the recorded topics of the written frames only
  EXPECT_EQ(recorded[1]["seq"], 1);
}

TEST(SessionRecorder, StopsAtMaxFramesSaysSoOnceAndFinishWaitsForTheWrites) {
  TempDir dir;
  srv::RecordOptions options;
  options.dir = dir.path / "rec";
  options.max_frames = 3;
  int full = 0;
  options.on_full = [&] { ++full; };
  srv::SessionRecorder recorder(options, json::object());  // its own writer thread
  const srv::FrameOutcome plain;
  for (std::uint64_t seq = 0; seq < 5; ++seq) {
    const auto f = frame(seq);
    const auto messages = messages_of(seq);
    recorder.on_frame({f, plain, messages});
    EXPECT_EQ(full, seq < 3 ? 0 : 1) << "after frame " << seq;
  }
  recorder.finish();
  EXPECT_EQ(recorder.frames(), 3u);
  EXPECT_EQ(recorder.dropped(), 0u);
  EXPECT_EQ(srv::open_recording(options.dir).frames.size(), 3u);
}

}  // namespace
