#include <minder/server/enrolment.hpp>

#include <minder/server/image_header.hpp>

#include <minder/core/detect/factory.hpp>
#include <minder/core/recognize/eye_finder.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace minder::server {

Enrolment::Enrolment(const std::filesystem::path& database, std::shared_ptr<core::recognize::ModelHolder> models,
                     EnrolmentParams params, TrainedCallback on_trained)
    : params_(std::move(params)),
      gallery_(database),
      detector_(core::create_face_detector(params_.detector)),
      retrainer_(std::move(models), params_.recognizer, std::move(on_trained), params_.retrain_nice) {}

std::optional<Rejection> Enrolment::check_face(const cv::Mat& image, const cv::Rect2f& box) const {
  if (std::min(box.width, box.height) < static_cast<float>(params_.min_face_px))
    return Rejection{"face_too_small", "the face is " + std::to_string(static_cast<int>(std::min(box.width, box.height))) +
                                           " px; samples need at least " + std::to_string(params_.min_face_px) + " px"};
  // Sharpness is judged at one scale (64 px wide) so large and small faces compare fairly.
  const cv::Rect r = cv::Rect(box) & cv::Rect(0, 0, image.cols, image.rows);
  if (r.empty()) return Rejection{"no_face", "the face lies outside the image"};
  cv::Mat grey, small, lap;
  if (image.channels() == 3) cv::cvtColor(image(r), grey, cv::COLOR_BGR2GRAY);
  else grey = image(r);
  cv::resize(grey, small, cv::Size(64, std::max(1, 64 * r.height / r.width)), 0, 0, cv::INTER_AREA);
  cv::Laplacian(small, lap, CV_64F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(lap, mean, stddev);
  const double sharpness = stddev[0] * stddev[0];
  if (sharpness < params_.min_sharpness)
    return Rejection{"too_blurred", "the face is too blurred (sharpness " + std::to_string(static_cast<int>(sharpness)) +
                                        ", needs " + std::to_string(static_cast<int>(params_.min_sharpness)) + ")"};
  return std::nullopt;
}

std::variant<gallery::NewSample, Rejection> Enrolment::check_upload(const std::string& bytes,
                                                                    const std::string& content_type) {
  // The size comes from the header, before decoding: a few kilobytes can declare a gigapixel.
  const auto size = image_size_from_header(bytes);
  if (!size) return Rejection{"not_an_image", "the body is not a JPEG or PNG image"};
  if (std::max(size->width, size->height) > params_.max_image_side)
    return Rejection{"image_too_large", "images may be at most " + std::to_string(params_.max_image_side) + " px on a side"};
  const std::vector<uchar> buf(bytes.begin(), bytes.end());
  cv::Mat image;
  try {
    image = cv::imdecode(buf, cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    image.release();
  }
  if (image.empty()) return Rejection{"not_an_image", "the image could not be decoded (corrupt or truncated)"};
  const auto faces = detector_->detect(image);
  if (faces.empty()) return Rejection{"no_face", "no face was found in the image"};
  if (faces.size() > 1)
    return Rejection{"several_faces", std::to_string(faces.size()) + " faces were found; a sample must show exactly one"};
  if (auto why = check_face(image, faces[0].box)) return *why;
  gallery::NewSample s;
  s.image = bytes;
  s.content_type = content_type;
  s.crop = normalized(image, faces[0].box);
  s.source = "upload";
  return s;
}

std::variant<cv::Mat, Rejection> Enrolment::crop_from_frame(const cv::Mat& image, const cv::Rect2f& box) const {
  if (auto why = check_face(image, box)) return *why;
  return normalized(image, box);
}

cv::Mat Enrolment::normalized(const cv::Mat& image, const cv::Rect2f& box) const {
  const auto& np = params_.recognizer.normalize;
  const auto eyes = np.align_eyes && params_.landmarks ? core::recognize::find_eyes(image, box, *params_.landmarks)
                                                       : std::nullopt;
  return core::recognize::normalize_face(image, box, eyes, np);
}

void Enrolment::retrain() {
  auto job = gallery_.training_job();
  job.background = params_.background;
  {
    std::lock_guard lk(seen_mu_);
    // Each source is labelled apart from the cohort's people and the other source's (labels are
    // non-negative and only group a person).
    for (const auto& source : seen_strangers_) {
      int next = 0;
      for (const auto& b : job.background) next = std::max(next, b.label + 1);
      for (const auto& f : source) job.background.push_back({f.face, next + f.label});
    }
  }
  retrainer_.submit(std::move(job));
}

void Enrolment::set_seen_strangers(std::vector<core::recognize::LabelledFace> faces, SeenSource source) {
  std::lock_guard lk(seen_mu_);
  seen_strangers_[static_cast<std::size_t>(source)] = std::move(faces);
}

}  // namespace minder::server
