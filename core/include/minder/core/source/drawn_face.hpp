// A drawn frontal face — hair, a skin-toned oval, eyes, brows, nose and mouth, lightly blurred —
// that the Debian frontal Haar cascades accept. Used by the synthetic source (so the server
// shows tracks with no camera) and by tests that need a face without shipping a photo.
// Pure; thread-safe.
#pragma once

#include <opencv2/core.hpp>

namespace minder::core {

// Draws a face about `size` pixels wide centred at `centre` into `image` (BGR 8UC3).
// `tone` is the skin colour (BGR). Blurs only the face's neighbourhood.
void draw_face(cv::Mat& image, cv::Point centre, int size, cv::Scalar tone = cv::Scalar(120, 150, 200));

}  // namespace minder::core
