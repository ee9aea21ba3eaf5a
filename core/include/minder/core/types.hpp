// Value types shared by every perception stage. Plain structs: copyable, no behaviour,
// no threading concerns (a value is owned by whoever holds it).
//
// Conventions used throughout minder:
//  - boxes are cv::Rect2f in pixels of the frame they came from, top-left origin, [x, y, w, h];
//  - `t` is seconds on the frame source's clock (the first frame of a source is near 0), so
//    replays are reproducible and never depend on the wall clock;
//  - `seq` is the frame's sequence number, strictly increasing per source.
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace minder::core {

// One camera image. `image` is BGR 8UC3 or grey 8UC1; nothing may assume colour exists.
struct Frame {
  std::uint64_t seq = 0;
  double t = 0.0;
  cv::Mat image;
};

// A face candidate from a detector. `score` is in [0, 1] where the method allows, higher = surer.
// `verified`: a second, independent test confirmed the face (the fused detector's dlib HOG
// verifier on an LBP proposal); a single-stage method's faces are not verified.
struct Detection {
  cv::Rect2f box;
  float score = 0.f;
  bool verified = false;
};

struct Ellipse {
  cv::Point2f center;
  cv::Size2f axes;  // full width and height of the ellipse, in pixels
  float angle_deg = 0.f;
};

enum class Role { master, known, stranger };

// What recognition currently believes about a track. `person_id` empty = stranger or undecided.
// What the latest match of a track's face decided: named as its nearest enrolled person, or
// refused because that person is farther than their threshold, or because a background face
// (someone nobody enrolled) is nearer still.
enum class MatchVerdict { named, beyond_threshold, nearer_stranger };

struct Identity {
  std::optional<std::int64_t> person_id;
  std::optional<std::string> name;
  Role role = Role::stranger;
  int votes = 0;        // votes behind the current answer
  int window = 0;       // votes cast so far in the window (at most the vote length)
  double share = 0.0;   // votes / window
  int dissent = 0;      // the latest results in a row against the current answer (0: the latest agreed)
  std::optional<double> distance;  // distance of the latest match, when there was one
  // Why the latest match named or refused the face (all set with `distance`): the nearest
  // enrolled person's threshold, how much farther the next enrolled person is (none with one
  // person enrolled), and the verdict.
  std::optional<double> threshold;
  std::optional<double> margin;
  std::optional<MatchVerdict> verdict;
};

enum class TrackState { tentative, confirmed, occluded, lost };

struct Track {
  int id = 0;
  cv::Rect2f box;
  Ellipse ellipse;
  float score = 0.f;
  TrackState state = TrackState::tentative;
  cv::Point2f velocity;  // pixels per second
  Identity identity;
  int age_frames = 0;
};

// Wall time one stage spent on one frame.
struct StageTiming {
  std::string stage;
  double ms = 0.0;
};

// Head pose class, in the camera image's terms: "left" = the face turned toward the image's left.
enum class PoseClass { left, front, right };

// What a person is looking at. `object_id` is the registry's stable id ("robot" for the robot).
struct AttentionTarget {
  std::string object_id;
  std::string name;
  double angle_deg = 0.0;  // angle between the head direction and the line to the target
};

// Head pose and focus of attention of one track on one frame. Angles in degrees, camera frame:
// yaw > 0 = face turned toward the image's right, pitch > 0 = up, roll > 0 = clockwise in the image.
struct TrackAttention {
  int track_id = 0;
  double yaw_deg = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  PoseClass pose_class = PoseClass::front;
  double confidence = 0.0;                // in [0, 1], from the landmark reprojection error
  std::optional<AttentionTarget> target;  // empty = looking at nothing known
  double dwell_ms = 0.0;                  // time on the current target (0 without one)
  std::vector<cv::Point2f> landmarks;     // 68 iBUG points when the stage keeps them, else empty
};

enum class AttentionEventKind { start, end };

// A person started or stopped looking at a target. `dwell_ms` is the finished dwell for `end`.
struct AttentionEvent {
  AttentionEventKind kind = AttentionEventKind::start;
  int track_id = 0;
  AttentionTarget target;
  double t = 0.0;
  double dwell_ms = 0.0;
};

// Everything the perception core says about one frame. Each stage fills its part.
struct FrameResult {
  std::uint64_t seq = 0;
  double t = 0.0;
  int width = 0;
  int height = 0;
  std::vector<Detection> detections;
  std::vector<Track> tracks;
  std::vector<TrackAttention> attention;          // one per track the attention stage saw
  std::vector<AttentionEvent> attention_events;
  std::vector<StageTiming> timings;
  std::vector<std::string> errors;  // stage failures on this frame (the frame was still delivered)
};

}  // namespace minder::core
