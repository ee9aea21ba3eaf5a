// Finding a learned torso in a frame without its face: torso-shaped windows (TorsoGeometry) at
// the scales a person's torso takes between the nearest and farthest face sizes are scored by
// back-projecting the model's stripe histograms (the mean model weight of the window's pixels,
// from integral images, so every window costs four look-ups per stripe); the best-scoring
// windows, one per place, are then compared with the model by their own histograms
// (similarity()), and those alike enough are the sightings. Each gets its bearing from the camera
// model and the head's pan (camera_bearing_deg).
//
// Pure; thread-safe (no shared state).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include <minder/core/people/body_appearance.hpp>

namespace minder::core::people {

// The head camera when the frame was taken.
struct CameraView {
  int width = 320;          // pixels (the frame's)
  double hfov_deg = 48.8;   // the camera model's horizontal field of view
  double pan_deg = 0.0;     // the head's pan, positive = right (as the PTZ reports it)
};

struct BodySearchParams {
  // The face sizes (pixels) the torso windows are scaled from: a person 0.5–5 m away in the
  // default 320-pixel camera.
  double min_face_px = 12.0;
  double max_face_px = 96.0;
  double scale_step = 1.2;
  double stride = 0.2;           // window step, share of the window's width (and height)
  double min_inside = 0.6;       // share of a window that must lie inside the image
  int verified = 12;             // the best back-projection windows compared by histogram
  double overlap = 0.3;          // IoU above which a lower-scoring window is the same place
  double min_similarity = 0.7;   // a sighting's similarity to the model, at least
};

struct BodySighting {
  cv::Rect2f box;        // the torso
  double similarity = 0.0;
  double bearing_deg = 0.0;  // of the box's centre (camera_bearing_deg)
};

// The sightings of `model` in `image`, most similar first, at most one per place (overlap).
// Empty when the model has no stripe or nothing is alike enough.
[[nodiscard]] std::vector<BodySighting> find_bodies(const BinnedImage& image, const BodyAppearance& model,
                                                    const CameraView& camera, const BodySearchParams& search = {},
                                                    const AppearanceParams& appearance = {},
                                                    const TorsoGeometry& geometry = {});

}  // namespace minder::core::people
