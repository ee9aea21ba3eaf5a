// The one frame path: FrameProcessor applies the user's corrections before the observers see the
// frame and reports which identities changed; FrameMessages makes every stream message of the
// frame in its documented order, the control message stamped with the frame's seq and t; the
// recorded topics are those a replay reproduces; FramePath runs the processor, the control step,
// the messages and their finishing, then every sink in order; with a ModelFeed a trained model reaches the
// pipeline only between frames, and the first frame recognised with it says so.
#include <gtest/gtest.h>

#include <algorithm>

#include <minder/server/frame_messages.hpp>
#include <minder/server/frame_path.hpp>
#include <minder/server/frame_processor.hpp>

namespace minder::server {
namespace {

using nlohmann::json;

// A stage standing in for perception: one confirmed track, id 7, a vote for person 42 from the
// second frame on.
class OneFace final : public core::Stage {
 public:
  std::string_view name() const override { return "one_face"; }
  void process(const core::Frame& frame, core::FrameResult& r) override {
    core::Track t;
    t.id = 7;
    t.box = cv::Rect2f(10.f, 10.f, 40.f, 40.f);
    t.state = core::TrackState::confirmed;
    if (frame.seq >= 2) t.identity.person_id = 42, t.identity.window = 5;
    r.tracks.push_back(t);
  }
};

core::Pipeline one_face() {
  core::Pipeline p;
  p.add(std::make_unique<OneFace>());
  return p;
}

core::Frame frame(std::uint64_t seq) { return core::Frame{seq, 0.1 * static_cast<double>(seq), cv::Mat(48, 64, CV_8UC3)}; }

std::vector<std::string> topics(const std::vector<StreamMessage>& ms) {
  std::vector<std::string> out;
  for (const auto& m : ms) out.push_back(m.topic);
  return out;
}

TEST(FrameProcessor, CorrectionsReachTheObserversAndIdentityChangesAreReported) {
  TrackCorrections corrections;
  std::vector<std::optional<std::int64_t>> seen;
  FrameProcessor processor(one_face(), &corrections,
                           {[&](const core::Frame&, const core::FrameResult& r) { seen.push_back(r.tracks[0].identity.person_id); }});
  EXPECT_TRUE(processor.process(frame(1)).identity_changed.empty());  // no vote yet
  const auto voted = processor.process(frame(2));
  ASSERT_EQ(voted.identity_changed.size(), 1u);
  EXPECT_EQ(voted.result.tracks[voted.identity_changed[0]].id, 7);
  EXPECT_TRUE(processor.process(frame(3)).identity_changed.empty());  // the same answer
  corrections.correct(7, std::nullopt);  // "not this person"
  const auto corrected = processor.process(frame(4));
  EXPECT_EQ(corrected.identity_changed.size(), 1u);
  EXPECT_FALSE(corrected.result.tracks[0].identity.person_id.has_value());
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[2], 42);
  EXPECT_FALSE(seen[3].has_value());  // the observers saw the corrected answer
}

TEST(FrameMessages, EveryMessageOfTheFrameInOrderWithTheControlStamped) {
  FrameProcessor processor(one_face());
  FrameMessages messages;
  (void)messages.of(processor.process(frame(1)), nullptr);
  const json control = {{"type", "control"}, {"state", "following"}, {"mode", "auto"}, {"reason", ""}};
  const auto ms = messages.of(processor.process(frame(2)), control);
  const auto t = topics(ms);
  ASSERT_GE(t.size(), 4u);
  EXPECT_EQ(t[0], "tracks");
  EXPECT_EQ(t[1], "identities");
  EXPECT_EQ(t[2], "control");
  EXPECT_EQ(ms[2].body["seq"], 2);
  EXPECT_DOUBLE_EQ(ms[2].body["t"].get<double>(), 0.2);
  EXPECT_EQ(ms[2].body["state"], "following");
  bool identity_event = false;
  for (const auto& m : ms) {
    EXPECT_EQ(m.body["seq"], 2) << m.topic;
    if (m.topic == "events" && m.body["kind"] == "identity") identity_event = m.body["person_id"] == 42;
  }
  EXPECT_TRUE(identity_event);
  // Without a control loop there is no control message.
  const auto without = topics(messages.of(processor.process(frame(3)), nullptr));
  EXPECT_EQ(std::count(without.begin(), without.end(), "control"), 0);
  EXPECT_EQ(without.front(), "tracks");
}

TEST(FrameMessages, RecordedTopicsAreThoseAReplayReproduces) {
  for (const char* topic : {"tracks", "identities", "attention", "control"}) EXPECT_TRUE(recorded_topic(topic)) << topic;
  for (const char* topic : {"events", "frames", "devices", "status"}) EXPECT_FALSE(recorded_topic(topic)) << topic;
}

// What the recognition stage would read on each frame: the pipeline's holder, read from a stage.
class ModelReader final : public core::Stage {
 public:
  explicit ModelReader(std::shared_ptr<const core::recognize::ModelHolder> m, std::vector<const void*>& seen)
      : models_(std::move(m)), seen_(seen) {}
  std::string_view name() const override { return "model_reader"; }
  void process(const core::Frame&, core::FrameResult&) override { seen_.push_back(models_->load().get()); }

 private:
  std::shared_ptr<const core::recognize::ModelHolder> models_;
  std::vector<const void*>& seen_;
};

TEST(FrameProcessor, HandsATrainedModelToThePipelineBetweenFramesAndNamesTheFirstFrameUsingIt) {
  auto trained = std::make_shared<core::recognize::ModelHolder>();
  auto pipeline_models = std::make_shared<core::recognize::ModelHolder>();
  std::vector<const void*> seen;
  core::Pipeline p;
  p.add(std::make_unique<ModelReader>(pipeline_models, seen));
  FrameProcessor processor(std::move(p), nullptr, {}, ModelFeed{trained, pipeline_models});

  const auto first = trained->load();
  EXPECT_EQ(processor.process(frame(0)).new_model, first);  // the first frame always carries its model
  EXPECT_EQ(processor.process(frame(1)).new_model, nullptr);
  auto next = std::make_shared<const core::recognize::RecognitionModel>();
  trained->store(next);
  EXPECT_EQ(pipeline_models->load(), first);  // not within a frame: at the next one
  EXPECT_EQ(processor.process(frame(2)).new_model, next);
  EXPECT_EQ(processor.process(frame(3)).new_model, nullptr);
  EXPECT_EQ(seen, (std::vector<const void*>{first.get(), first.get(), next.get(), next.get()}));
}

TEST(FramePath, DecidesOnTheProcessedFrameThenHandsTheFinishedMessagesToEverySinkInOrder) {
  FrameProcessor processor(one_face());
  std::vector<std::string> calls;
  std::vector<json> controls;
  FunctionSink first([&](const ProcessedFrame& f) {
    calls.push_back("first");
    controls.push_back(control_message(f.messages));
    EXPECT_EQ(f.frame.seq, f.outcome.result.seq);
    for (const auto& m : f.messages) {
      if (m.topic != "events") continue;
      EXPECT_TRUE(m.body.contains("id")) << "a sink saw an event before the finishing step";
    }
  });
  FunctionSink second([&](const ProcessedFrame&) { calls.push_back("second"); });
  FramePath path(
      processor, {&first, &second},
      [&](const core::Frame& f, const FrameOutcome& o) {
        calls.push_back("control");
        EXPECT_EQ(o.result.tracks.size(), 1u);  // decides on the processed frame
        return f.seq == 2 ? json{{"type", "control"}, {"state", "following"}} : json(nullptr);
      },
      [&](std::vector<StreamMessage>& ms) {
        calls.push_back("finish");
        for (auto& m : ms)
          if (m.topic == "events") m.body["id"] = 1;
      });
  (void)path.run(frame(1));
  const FrameOutcome out = path.run(frame(2));
  EXPECT_EQ(out.identity_changed.size(), 1u);
  EXPECT_EQ(calls, (std::vector<std::string>{"control", "finish", "first", "second", "control", "finish", "first", "second"}));
  ASSERT_EQ(controls.size(), 2u);
  EXPECT_TRUE(controls[0].is_null());  // no decision, no control message
  EXPECT_EQ(controls[1]["state"], "following");
  EXPECT_EQ(controls[1]["seq"], 2);
}

}  // namespace
}  // namespace minder::server
