// images: source — a directory of images in name order, or a printf-style pattern
// (DIR/img%05d.png) in numeric order.
#include "sources.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <stdexcept>

namespace minder::core::detail {
namespace {

namespace fs = std::filesystem;

bool is_image_file(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".pbm", ".tif", ".tiff", ".webp"})
    if (ext == e) return true;
  return false;
}

// "img%05d.png" -> regex "img(\d+)\.png"; the number orders the files.
std::regex pattern_regex(const std::string& name) {
  static const std::regex conv(R"(%0?\d*d)");
  std::smatch m;
  if (!std::regex_search(name, m, conv)) throw std::invalid_argument("pattern has no %d field: " + name);
  auto escape = [](const std::string& s) {
    static const std::regex special(R"([.^$|()\[\]{}*+?\\])");
    return std::regex_replace(s, special, R"(\$&)");
  };
  return std::regex(escape(m.prefix().str()) + R"((\d+))" + escape(m.suffix().str()));
}

std::vector<fs::path> list_images(const std::string& target) {
  std::vector<fs::path> files;
  const bool is_pattern = target.find('%') != std::string::npos;
  const fs::path dir = is_pattern ? fs::path(target).parent_path() : fs::path(target);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("images: not a directory: " + dir.string());
  if (is_pattern) {
    const std::regex re = pattern_regex(fs::path(target).filename().string());
    std::vector<std::pair<long long, fs::path>> numbered;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      std::smatch m;
      if (e.is_regular_file() && std::regex_match(name, m, re)) numbered.emplace_back(std::stoll(m[1].str()), e.path());
    }
    std::sort(numbered.begin(), numbered.end());
    for (auto& [n, p] : numbered) files.push_back(std::move(p));
  } else {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && is_image_file(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
  }
  if (files.empty()) throw std::runtime_error("images: no image files in " + target);
  return files;
}

class ImageSequence final : public FrameSource {
 public:
  explicit ImageSequence(const SourceSpec& spec)
      : spec_(spec), files_(list_images(spec.target)), fps_(spec.fps.value_or(30.0)) {}

  std::optional<Frame> next() override {
    // An undecodable file is skipped rather than ending the sequence; a whole pass with no
    // readable file ends it.
    for (std::size_t tried = 0; tried < files_.size(); ++tried) {
      if (index_ == files_.size()) {
        if (!spec_.loop) return std::nullopt;
        index_ = 0;
      }
      cv::Mat image = cv::imread(files_[index_++].string(), cv::IMREAD_UNCHANGED);
      if (image.empty()) continue;
      if (image.channels() == 4) cv::cvtColor(image, image, cv::COLOR_BGRA2BGR);
      if (image.depth() != CV_8U) image.convertTo(image, CV_8U, 255.0 / 65535.0);
      Frame f;
      f.seq = seq_++;
      f.t = fps_ > 0 ? static_cast<double>(f.seq) / fps_ : 0.0;
      f.image = std::move(image);
      return f;
    }
    return std::nullopt;
  }

  double fps() const override { return fps_; }
  bool live() const override { return false; }
  std::string description() const override {
    return "images:" + spec_.target + " (" + std::to_string(files_.size()) + " files)";
  }

 private:
  SourceSpec spec_;
  std::vector<fs::path> files_;
  double fps_;
  std::size_t index_ = 0;
  std::uint64_t seq_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_image_sequence(const SourceSpec& spec) {
  return std::make_unique<ImageSequence>(spec);
}

}  // namespace minder::core::detail
