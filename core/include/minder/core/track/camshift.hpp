// CAMSHIFT face tracking (the multimodal paper, section II-C) as a TargetTracker.
//
// reset() learns a hue histogram from the skin pixels of the face box (HSV; skin = the multimodal
// paper's UV nonlinear rule, Eq. 9-11); step() back-projects it around the last window and
// runs cv::CamShift. The track continues while at least `min_skin_share` of the window's inner
// ellipse still satisfies the UV nonlinear rule; otherwise step() returns nullopt and the face
// is handed back to detection.
// Grey frames carry no hue and every grey pixel passes the UV rules, so there the histogram is
// of intensity and the hand-back test is the back-projection mass: the window's mean
// probability falling below `min_grey_mass_ratio` of what it was on the detection.
// The box keeps the detection's size (CamShift's window grows onto the neck and hair on skin-
// coloured surroundings); CamShift supplies the centre. Not thread-safe.
#pragma once

#include <minder/core/track/target.hpp>

#include <memory>

namespace minder::core::track {

struct CamshiftParams {
  int hue_bins = 30;
  int grey_bins = 32;
  int min_saturation = 30;        // hue is meaningless below this saturation or value
  int min_value = 30;
  double search_scale = 3.0;      // back-projection window around the last box
  int max_iterations = 10;
  double epsilon_px = 1.0;
  double min_skin_share = 0.3;
  double min_grey_mass_ratio = 0.4;
  double detection_adapt = 0.3;   // histogram learning rate from an associated detection

  bool operator==(const CamshiftParams&) const = default;
};

[[nodiscard]] std::unique_ptr<TargetTracker> make_camshift_tracker(const CamshiftParams& params);

}  // namespace minder::core::track
