// SimFrameSource — the head camera of the simulated robot as a core::FrameSource. Each next()
// advances the simulation by one frame period (the deterministic simulated clock: runs can go as
// fast as the pipeline allows) and renders the view from the robot's pose, the head's pan/tilt
// (read from the VISCA simulator) and the people: walls and floor, bodies, and real faces —
// frontal face crops cut at start-up from photographs installed by a Debian package (dlib's
// example faces), those the default detector finds at the follow distances, one per person,
// chosen by `seed`; a person facing away shows the back of the
// head. What the robot does changes what it sees.
//
// Thread-safety: like every FrameSource, one thread at a time.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <minder/core/source/frame_source.hpp>
#include <minder/server/sim/clothing.hpp>
#include <minder/server/sim/sim_robot.hpp>

namespace minder::server::sim {

// A face crop (the cascade's box plus a quarter of it on every side) spans this in the world: a
// box of 18 cm, as a face detector frames a real head. Its centre is half of it below the top.
inline constexpr double kFaceCropM = 0.27;
inline constexpr double kFaceBoxShareOfCrop = 2.0 / 3.0;
[[nodiscard]] inline double face_centre_height(const Person& p) { return p.height_m - kFaceCropM / 2; }

inline constexpr const char* kDefaultFaceDir = "/usr/share/doc/libdlib19.1/examples/faces";

struct SimCameraParams {
  CameraModel camera{};
  double fps = 20.0;
  std::string face_dir = kDefaultFaceDir;  // photographs the face crops are cut from
  unsigned seed = 1;

  bool operator==(const SimCameraParams&) const = default;
};

// Runs between a frame's world step and its rendering (the rig's lockstep with the devices).
using AfterStep = std::function<void()>;

// Frontal face crops (square, BGR) found with OpenCV's Haar cascade in every image of `dir`,
// sorted by file name. Throws std::runtime_error when none is found.
[[nodiscard]] std::vector<cv::Mat> load_face_crops(const std::string& dir);

// Where render_view() draws person `p` whose face centre projects to `face`, in pixels: the
// head (the face crop) and the body below it. Nearer people are drawn over farther ones, so a
// face whose centre falls inside a nearer person's silhouette is hidden.
struct Silhouette {
  cv::Rect head, body;
  [[nodiscard]] bool covers(double u, double v) const {
    const cv::Point2d pt(u, v);
    return cv::Rect2d(head).contains(pt) || cv::Rect2d(body).contains(pt);
  }
};
[[nodiscard]] Silhouette silhouette(const Person& p, const Projection& face);

// The view of the head camera of `world`'s robot with the head at `head`: floor and wall, the
// people present (far to near) with face `faces[i]` on person i (a face turned more than 100°
// away shows the back of the head) and the clothes `wardrobe.outfits[i]`, lit as the wardrobe's
// room light lights them where they stand. Pure.
[[nodiscard]] cv::Mat render_view(const World& world, const HeadPose& head, const CameraModel& cam,
                                  const std::vector<cv::Mat>& faces, const Wardrobe& wardrobe);

// A person wearing `face` (and the default Outfit, in full light) standing `distance_m` in front of the robot (body to front edge),
// `side_m` to its left, facing it, the head tilted to the face: the view and the face's box.
struct StandingView {
  cv::Mat image;
  cv::Rect2f face;
};
[[nodiscard]] StandingView standing_view(const cv::Mat& face, double height_m, double distance_m, double side_m,
                                         const CameraModel& camera);

// The crops the default face detector (fused) finds, as the only face, in the standing views at
// 0.9 and 1.2 m — the follow distances: the simulated people wear only these.
[[nodiscard]] std::vector<cv::Mat> detectable_faces(std::vector<cv::Mat> crops, const CameraModel& camera);

class SimFrameSource final : public core::FrameSource {
 public:
  // `robot` must outlive the source. Throws std::runtime_error without face crops.
  SimFrameSource(SimRobot& robot, SimCameraParams params, AfterStep after_step = {});

  [[nodiscard]] std::optional<core::Frame> next() override;
  [[nodiscard]] double fps() const override { return params_.fps; }
  [[nodiscard]] bool live() const override { return false; }
  [[nodiscard]] std::string description() const override { return "sim"; }

  // The face crop person `i` wears (for automatic enrolment of the master), and the crops nobody
  // in the scenario wears (enrolled as people who are not in the room).
  [[nodiscard]] const cv::Mat& face_of(std::size_t person) const;
  [[nodiscard]] const std::vector<cv::Mat>& unworn_faces() const { return unworn_; }
  [[nodiscard]] const CameraModel& camera() const { return params_.camera; }
  // The people's clothes and the room's light (dress() of the seed).
  [[nodiscard]] const Wardrobe& wardrobe() const { return wardrobe_; }
  // Renders the current view without advancing time.
  [[nodiscard]] cv::Mat render() const;

 private:
  SimRobot& robot_;
  SimCameraParams params_;
  AfterStep after_step_;
  std::vector<cv::Mat> faces_;   // per person index
  std::vector<cv::Mat> unworn_;
  Wardrobe wardrobe_;
  std::uint64_t seq_ = 0;
};

}  // namespace minder::server::sim
