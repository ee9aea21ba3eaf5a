#include <minder/eval/face_dataset.hpp>

#include <minder/eval/command.hpp>

#include <minder/core/recognize/eye_finder.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <iostream>
#include <optional>

namespace minder::eval {

namespace {

namespace fs = std::filesystem;
namespace rec = core::recognize;

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".pgm" || ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// The face to normalise: the whole image (a crop already), or with a detector the largest face
// it finds, if any.
std::optional<cv::Rect2f> face_box(const cv::Mat& img, core::FaceDetector* detector) {
  if (!detector) return cv::Rect2f(0, 0, static_cast<float>(img.cols), static_cast<float>(img.rows));
  std::optional<cv::Rect2f> best;
  for (const auto& d : detector->detect(img))
    if (!best || d.box.area() > best->area()) best = d.box;
  return best;
}

// The eye centres of the face at `box`, from the 68 landmarks; none without a landmark
// detector or when the fit fails.
std::optional<rec::EyeCentres> eyes_of(const cv::Mat& image, const cv::Rect2f& box,
                                       core::attention::LandmarkDetector* landmarks) {
  return landmarks ? rec::find_eyes(image, box, *landmarks) : std::nullopt;
}

// The normalised face of one image file; none (counted in `undetected`) when unreadable or faceless.
std::optional<cv::Mat> load_face(const fs::path& f, const rec::NormalizeParams& np, core::FaceDetector* detector,
                                 std::size_t& undetected, core::attention::LandmarkDetector* landmarks) {
  const cv::Mat img = cv::imread(f.string(), detector ? cv::IMREAD_COLOR : cv::IMREAD_GRAYSCALE);
  if (img.empty()) {
    std::cerr << "skipping unreadable " << f << "\n";
    return std::nullopt;
  }
  const auto box = face_box(img, detector);
  if (!box) {
    std::cerr << "no face found in " << f << "\n";
    ++undetected;
    return std::nullopt;
  }
  return rec::normalize_face(img, *box, eyes_of(img, *box, landmarks), np);
}

std::vector<fs::path> images_in(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_image(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<cv::Mat> load_faces(const fs::path& dir, const rec::NormalizeParams& np, core::FaceDetector* detector,
                                std::size_t& undetected, core::attention::LandmarkDetector* landmarks) {
  if (!fs::is_directory(dir)) throw UsageError("not a directory: " + dir.string());
  std::vector<cv::Mat> out;
  for (const auto& f : images_in(dir))
    if (auto face = load_face(f, np, detector, undetected, landmarks)) out.push_back(std::move(*face));
  return out;
}

std::vector<Subject> load_dataset(const fs::path& dir, const rec::NormalizeParams& np, core::FaceDetector* detector,
                                  std::size_t& undetected, core::attention::LandmarkDetector* landmarks,
                                  std::size_t max_per_subject) {
  if (!fs::is_directory(dir)) throw UsageError("--dataset: not a directory: " + dir.string());
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) folders.push_back(e.path());
  std::sort(folders.begin(), folders.end());
  std::vector<Subject> out;
  for (const auto& folder : folders) {
    std::vector<fs::path> files = images_in(folder);
    if (files.size() > max_per_subject) files.resize(max_per_subject);
    Subject s{folder.filename().string(), {}};
    for (const auto& f : files)
      if (auto face = load_face(f, np, detector, undetected, landmarks)) s.faces.push_back(std::move(*face));
    if (!s.faces.empty()) out.push_back(std::move(s));
  }
  return out;
}

}  // namespace minder::eval
