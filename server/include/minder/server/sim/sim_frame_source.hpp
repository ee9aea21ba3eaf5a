// SimFrameSource — the head camera of the simulated robot as a core::FrameSource. Each next()
// advances the simulation by one frame period (the deterministic simulated clock: runs can go as
// fast as the pipeline allows) and renders the view from the robot's pose, the head's pan/tilt
// (read from the VISCA simulator) and the people: walls and floor, bodies, and real faces —
// frontal face crops cut at start-up from photographs installed by a Debian package (dlib's
// example faces), one per person, chosen by `seed`; a person facing away shows the back of the
// head. What the robot does changes what it sees.
//
// Thread-safety: like every FrameSource, one thread at a time.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <minder/core/source/frame_source.hpp>
#include <minder/server/sim/sim_robot.hpp>

namespace minder::server::sim {

inline constexpr const char* kDefaultFaceDir = "/usr/share/doc/libdlib19.1/examples/faces";

struct SimCameraParams {
  CameraModel camera{};
  double fps = 20.0;
  std::string face_dir = kDefaultFaceDir;  // photographs the face crops are cut from
  unsigned seed = 1;
};

// Frontal face crops (square, BGR) found with OpenCV's Haar cascade in every image of `dir`,
// sorted by file name. Throws std::runtime_error when none is found.
[[nodiscard]] std::vector<cv::Mat> load_face_crops(const std::string& dir);

class SimFrameSource final : public core::FrameSource {
 public:
  // `robot` must outlive the source. Throws std::runtime_error without face crops.
  SimFrameSource(SimRobot& robot, SimCameraParams params);

  [[nodiscard]] std::optional<core::Frame> next() override;
  [[nodiscard]] double fps() const override { return params_.fps; }
  [[nodiscard]] bool live() const override { return false; }
  [[nodiscard]] std::string description() const override { return "sim"; }

  // The face crop person `i` wears (for automatic enrolment of the master).
  [[nodiscard]] const cv::Mat& face_of(std::size_t person) const;
  // Renders the current view without advancing time.
  [[nodiscard]] cv::Mat render() const;

 private:
  SimRobot& robot_;
  SimCameraParams params_;
  std::vector<cv::Mat> crops_;
  std::vector<std::size_t> assignment_;  // crop per person index
  std::uint64_t seq_ = 0;
};

}  // namespace minder::server::sim
