#include "lbp_window_classifier.hpp"

#include <array>
#include <stdexcept>

namespace minder::core::detail {

namespace {
// OpenCV lowers every stage threshold by this when it reads a cascade.
constexpr float kThresholdEps = 1e-5f;
}  // namespace

LbpWindowClassifier::LbpWindowClassifier(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
    throw std::invalid_argument("not a readable cascade: " + path);
  }
  const cv::FileNode root = fs.isOpened() ? fs.getFirstTopLevelNode() : cv::FileNode();
  if (root.empty() || !root.isMap() || static_cast<std::string>(root["featureType"]) != "LBP" ||
      static_cast<int>(root["featureParams"]["maxCatCount"]) != 256)
    throw std::invalid_argument("not an LBP cascade: " + path);
  window_ = cv::Size(static_cast<int>(root["width"]), static_cast<int>(root["height"]));
  for (const cv::FileNode f : root["features"]) {
    const cv::FileNode r = f["rect"];
    if (r.size() != 4) throw std::invalid_argument("bad LBP feature in " + path);
    features_.emplace_back(static_cast<int>(r[0]), static_cast<int>(r[1]), static_cast<int>(r[2]),
                           static_cast<int>(r[3]));
  }
  for (const cv::FileNode s : root["stages"]) {
    Stage stage{static_cast<float>(s["stageThreshold"]) - kThresholdEps, {}};
    for (const cv::FileNode w : s["weakClassifiers"]) {
      const cv::FileNode nodes = w["internalNodes"], leaves = w["leafValues"];
      // A stump: left, right, feature index, 8 subset words; two leaves.
      if (nodes.size() != 11 || leaves.size() != 2) throw std::invalid_argument("not a stump cascade: " + path);
      Stump stump{static_cast<int>(nodes[2]), static_cast<float>(leaves[0]), static_cast<float>(leaves[1]), {}};
      if (stump.feature < 0 || stump.feature >= static_cast<int>(features_.size()))
        throw std::invalid_argument("bad feature index in " + path);
      for (int i = 0; i < 8; ++i) stump.subset[static_cast<std::size_t>(i)] = static_cast<int>(nodes[3 + i]);
      stage.stumps.push_back(stump);
    }
    stages_.push_back(std::move(stage));
  }
  if (stages_.empty()) throw std::invalid_argument("cascade without stages: " + path);
}

bool LbpWindowClassifier::accepts(const cv::Mat& sum, cv::Point corner) const {
  const auto code = [&](const cv::Rect& f) {
    // The 4 x 4 corner points of the 3 x 3 blocks; block (i, j) = its four corners combined.
    std::array<int, 16> p{};
    for (int j = 0; j < 4; ++j) {
      const int* row = sum.ptr<int>(corner.y + f.y + j * f.height);
      for (int i = 0; i < 4; ++i) p[static_cast<std::size_t>(j * 4 + i)] = row[corner.x + f.x + i * f.width];
    }
    const auto block = [&](int i, int j) {
      const auto k = static_cast<std::size_t>(j * 4 + i);
      return p[k] - p[k + 1] - p[k + 4] + p[k + 5];
    };
    const int c = block(1, 1);
    // Clockwise from the top-left block, most significant bit first, as OpenCV numbers them.
    return (block(0, 0) >= c ? 128 : 0) | (block(1, 0) >= c ? 64 : 0) | (block(2, 0) >= c ? 32 : 0) |
           (block(2, 1) >= c ? 16 : 0) | (block(2, 2) >= c ? 8 : 0) | (block(1, 2) >= c ? 4 : 0) |
           (block(0, 2) >= c ? 2 : 0) | (block(0, 1) >= c ? 1 : 0);
  };
  for (const Stage& stage : stages_) {
    float total = 0.f;
    for (const Stump& s : stage.stumps) {
      const int c = code(features_[static_cast<std::size_t>(s.feature)]);
      total += (s.subset[static_cast<std::size_t>(c >> 5)] & (1 << (c & 31))) ? s.left : s.right;
    }
    if (total < stage.threshold) return false;
  }
  return true;
}

}  // namespace minder::core::detail
