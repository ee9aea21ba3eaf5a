// Tracking scores used by minder-eval: the single-target scores of OTB and the multimodal paper
// against one ground-truth box per frame, and Fahn & Wang's track cardinality measures (Eq.
// 34-36) against several. Only tracks in state confirmed or occluded count as reported (a
// tentative track is not yet believed, a lost one is no longer followed). Value types; not thread-safe.
#pragma once

#include <minder/core/detect/grouping.hpp>  // iou
#include <minder/core/track/box_geometry.hpp>  // centre, centre_distance
#include <minder/core/types.hpp>

#include <map>
#include <optional>
#include <vector>

namespace minder::core::track {

[[nodiscard]] bool is_reported(const Track& t);

struct SingleTargetResult {
  int frames = 0;
  int annotated = 0;
  double success_rate_iou50 = 0.0;  // share of annotated frames with IoU >= 0.5
  double auc = 0.0;                 // mean success over IoU thresholds 0, 0.05, ..., 1 (OTB)
  double precision_20px = 0.0;      // share of annotated frames with centre error <= 20 px
  double mean_iou = 0.0;
  int lost_frames = 0;              // annotated frames with no reported track
  int off_frames = 0;               // a reported answer whose centre lies outside the GT box
  double paper2_success_rate = 0.0; // (annotated - (lost + off)) / annotated, multimodal Eq. (12)
  int id_switches = 0;              // the answer's id changed between annotated frames
};

// Per frame: the reported track that overlaps the GT best is the answer (without overlap, the
// nearest centre). Frames with no GT (`gt` empty) only count in `frames`.
class SingleTargetScore {
 public:
  void add(const std::optional<cv::Rect2f>& gt, const std::vector<Track>& tracks);
  [[nodiscard]] SingleTargetResult result() const;

 private:
  int frames_ = 0;
  std::vector<double> ious_;     // per annotated frame, 0 when lost
  std::vector<double> errors_;   // centre error, infinity when lost
  int lost_ = 0;
  int off_ = 0;
  int switches_ = 0;
  std::optional<int> last_id_;
};

struct GroundTruthFace {
  int id = 0;          // the true face's identity
  cv::Rect2f box;
  bool visible = true; // false: hidden (mostly occluded) on this frame; not an actual track
};

// One true face's share of the cardinality counts.
struct FaceCardinality {
  long long visible = 0;  // its visible frames (its share of A)
  long long matched = 0;  // of those, frames with a corresponding reported track (its share of A')
  int id_switches = 0;
};

struct CardinalityResult {
  long long A = 0;        // actual face-frames (visible GT faces)
  long long R = 0;        // reported track-frames
  long long A_prime = 0;  // actual face-frames with a corresponding reported track
  long long R_prime = 0;  // reported track-frames corresponding to no face
  // R' by kind: a second track on a face another track already answers for, a track near a
  // face whose box is too far off (0 < best IoU < min_iou), and a track on no face at all.
  long long R_prime_duplicate = 0;
  long long R_prime_off = 0;
  long long R_prime_ghost = 0;
  double mc = 0.0;        // A'/A, Eq. (34)
  double fc = 0.0;        // R'/A, Eq. (35)
  double md = 0.0;        // 1 - R/A, Eq. (36)
  int id_switches = 0;    // a visible face's corresponding track id changed since it was last seen
  std::map<int, FaceCardinality> faces;  // by GroundTruthFace::id
};

// Correspondence per frame: a visible face keeps last frame's track while it still overlaps at
// min_iou (CLEAR MOT), then a global assignment of the other reported tracks to the other visible
// GT faces with IoU >= min_iou, then of the tracks left over to the hidden faces (so a track coasting over a
// hidden face is not a false alarm, and a hidden face never takes the track of the face in
// front of it). Identity switches are counted on visible frames only: a face's track id when
// it is seen differs from the one it had when it was last seen.
class CardinalityScore {
 public:
  explicit CardinalityScore(double min_iou = 0.5) : min_iou_(min_iou) {}
  void add(const std::vector<GroundTruthFace>& gt, const std::vector<Track>& tracks);
  [[nodiscard]] CardinalityResult result() const;

 private:
  double min_iou_;
  CardinalityResult r_;
  std::map<int, int> last_track_of_face_;
};

}  // namespace minder::core::track
