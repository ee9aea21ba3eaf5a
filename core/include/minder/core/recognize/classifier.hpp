// The swappable recognition method: a trained, immutable closed-set classifier that measures
// how far a normalised face crop is from each enrolled class. DCV and OpenCV's Eigenfaces,
// Fisherfaces and LBPH implement it; Recognizer (recognizer.hpp) adds the open-set thresholds.
// Thread-safety: a trained Classifier is immutable; distances() may be called concurrently.
#pragma once

#include <minder/core/recognize/params.hpp>

#include <opencv2/core.hpp>

#include <memory>
#include <vector>

namespace minder::core::recognize {

// A normalised crop (8UC1, NormalizeParams::size) and its class label.
struct LabelledFace {
  cv::Mat face;
  int label = 0;
};

struct ClassDistance {
  int label = 0;
  double distance = 0.0;
};

class Classifier {
 public:
  virtual ~Classifier() = default;
  [[nodiscard]] virtual Method method() const = 0;
  // Distance from `face` to every trained class, nearest first. Smaller = more alike; the
  // unit is the method's own (Euclidean in DCV space, chi-square for LBPH, ...).
  [[nodiscard]] virtual std::vector<ClassDistance> distances(const cv::Mat& face) const = 0;
  // The model's own distance unit, so thresholds learnt on models trained with fewer samples
  // (calibration folds) transfer to this one. 1 for methods whose distances do not shrink
  // with the training set (nearest neighbour over samples).
  [[nodiscard]] virtual double distance_scale() const { return 1.0; }
  // The trained state, as one FileStorage map node (read back by read_classifier).
  virtual void write(cv::FileStorage& fs) const = 0;
};

// Trains params.method on `faces` (at least two classes; classes may have different sample
// counts). Throws std::invalid_argument on unusable input (one class, mismatched crop sizes).
[[nodiscard]] std::unique_ptr<const Classifier> train_classifier(
    const RecognizerParams& params, const std::vector<LabelledFace>& faces);

// Restores a classifier written by Classifier::write. Throws std::runtime_error when malformed.
[[nodiscard]] std::unique_ptr<const Classifier> read_classifier(Method method,
                                                                const cv::FileNode& node);

}  // namespace minder::core::recognize
