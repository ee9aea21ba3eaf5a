#include <minder/eval/track/face_photos.hpp>

#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace minder::core::track {

FacePhotos load_face_photos(const std::filesystem::path& dir, const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::invalid_argument("cannot read " + csv.string());
  std::map<std::string, cv::Mat> images;  // one buffer per image, shared by its faces
  FacePhotos out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string split, name, x, y, w, h;
    if (!std::getline(ss, split, ',') || !std::getline(ss, name, ',') || !std::getline(ss, x, ',') ||
        !std::getline(ss, y, ',') || !std::getline(ss, w, ',') || !std::getline(ss, h, ','))
      throw std::invalid_argument(csv.string() + ": bad line: " + line);
    auto it = images.find(name);
    if (it == images.end()) {
      cv::Mat img = cv::imread((dir / name).string(), cv::IMREAD_COLOR);
      if (img.empty()) throw std::invalid_argument("cannot read " + (dir / name).string());
      it = images.emplace(name, img).first;
    }
    try {
      out.faces.push_back({it->second, cv::Rect2f(std::stof(x), std::stof(y), std::stof(w), std::stof(h))});
    } catch (const std::logic_error&) {
      throw std::invalid_argument(csv.string() + ": bad number in line: " + line);
    }
    out.labels.push_back(name + " " + x + "," + y + "," + w + "," + h);
  }
  if (out.faces.empty()) throw std::invalid_argument("no faces in " + csv.string());
  return out;
}

}  // namespace minder::core::track
