// Enrolment: turning uploaded photos and live track crops into gallery samples, and keeping the
// recognition model in step with the gallery.
//
// A sample must show exactly one face, large enough (min_face_px) and sharp enough (variance of
// the Laplacian of the face crop ≥ min_sharpness); the normalised crop is made with the
// recogniser's normalisation (eye-aligned when it says so and the landmarks fit) so training sees
// what recognition will see. After every change
// that matters to the model, retrain() hands the whole gallery to the Retrainer, which trains
// off the frame path and swaps the model atomically into the shared ModelHolder.
//
// Thread-safety: check_upload() uses one detector and must be called from one thread at a time
// (the routes run it on one strand); crop_from_frame(), retrain(), set_seen_strangers() and
// gallery() are thread-safe.
#pragma once

#include <minder/core/attention/landmark_detector.hpp>
#include <minder/core/detect/params.hpp>
#include <minder/core/face_detector.hpp>
#include <minder/core/recognize/model_holder.hpp>
#include <minder/core/recognize/params.hpp>
#include <minder/core/recognize/retrainer.hpp>
#include <minder/server/gallery/gallery.hpp>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <variant>
#include <vector>

namespace minder::server {

struct EnrolmentParams {
  core::recognize::RecognizerParams recognizer;
  core::DetectorParams detector;
  int min_face_px = 40;          // smaller faces are refused as samples
  double min_sharpness = 12.0;   // variance of the Laplacian of the 64-px-wide grey face crop
  int max_image_side = 4096;     // larger uploads are refused before decoding
  // Eye alignment of the crops when recognizer.normalize.align_eyes; null = crops from the box.
  // Shared with the perception strand: it must allow concurrent fits.
  std::shared_ptr<core::attention::LandmarkDetector> landmarks;
  // Normalised faces of people nobody enrolled (the background cohort), by person; every
  // retraining trains with them (Recognizer::train).
  std::vector<core::recognize::LabelledFace> background;
  // The retraining thread's nice value (core::lower_this_thread_priority): training yields the
  // CPU to the frame path.
  int retrain_nice = 0;
};

// Why an image or crop cannot become a sample: a stable code and a sentence.
struct Rejection {
  std::string code;  // not_an_image, image_too_large, no_face, several_faces, face_too_small, too_blurred
  std::string message;
};

class Enrolment {
 public:
  using TrainedCallback = std::function<void(const core::recognize::TrainingOutcome&)>;

  Enrolment(const std::filesystem::path& database, std::shared_ptr<core::recognize::ModelHolder> models,
            EnrolmentParams params, TrainedCallback on_trained = {});

  [[nodiscard]] gallery::Gallery& gallery() { return gallery_; }

  // Decodes, detects and checks an uploaded image.
  [[nodiscard]] std::variant<gallery::NewSample, Rejection> check_upload(const std::string& bytes,
                                                                         const std::string& content_type);
  // Checks and normalises the face at `box` of a live frame (a track's box).
  [[nodiscard]] std::variant<cv::Mat, Rejection> crop_from_frame(const cv::Mat& image, const cv::Rect2f& box) const;
  // Retrains from the gallery's current state (latest wins; returns at once), with the
  // background cohort and the strangers seen.
  void retrain();
  // Where faces of people seen but not enrolled come from; each source replaces only its own.
  enum class SeenSource {
    given,  // handed in by a tool or scenario (the simulated household's unworn faces)
    kept,   // the strangers the StrangerBook keeps (recognition.strangers, opted in)
  };
  // Replaces `source`'s faces of people seen but not enrolled (normalised crops, by person) that
  // train with every gallery from the next retrain() on: strangers from the robot's own camera,
  // which set the stranger thresholds better than a generic cohort (docs/recognition.md).
  void set_seen_strangers(std::vector<core::recognize::LabelledFace> faces, SeenSource source = SeenSource::given);
  // Blocks until no retraining is waiting or running (tests, shutdown).
  void wait_idle() { retrainer_.wait_idle(); }

 private:
  [[nodiscard]] std::optional<Rejection> check_face(const cv::Mat& image, const cv::Rect2f& box) const;
  [[nodiscard]] cv::Mat normalized(const cv::Mat& image, const cv::Rect2f& box) const;

  EnrolmentParams params_;
  gallery::Gallery gallery_;
  std::mutex seen_mu_;
  std::array<std::vector<core::recognize::LabelledFace>, 2> seen_strangers_;  // by SeenSource; guarded by seen_mu_
  std::unique_ptr<core::FaceDetector> detector_;
  core::recognize::Retrainer retrainer_;
};

}  // namespace minder::server
