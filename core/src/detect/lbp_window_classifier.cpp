#include "lbp_window_classifier.hpp"

#include <algorithm>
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

LbpWindowClassifier::Bound LbpWindowClassifier::bind(const cv::Mat& sum) const {
  CV_Assert(sum.type() == CV_32SC1);
  const int step = static_cast<int>(sum.step1());
  std::vector<std::array<int, 16>> offsets(features_.size());
  for (std::size_t k = 0; k < features_.size(); ++k) {
    const cv::Rect& f = features_[k];
    // The 4 x 4 corner points of the feature's 3 x 3 blocks, row by row.
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        offsets[k][static_cast<std::size_t>(j * 4 + i)] = (f.y + j * f.height) * step + f.x + i * f.width;
  }
  return Bound(sum, stages_, std::move(offsets));
}

int LbpWindowClassifier::Bound::stages_passed(cv::Point corner, int max_stages) const {
  const int* origin = sum_.ptr<int>(corner.y) + corner.x;
  const auto code = [origin](const std::array<int, 16>& o) {
    const auto block = [&](std::size_t k) { return origin[o[k]] - origin[o[k + 1]] - origin[o[k + 4]] + origin[o[k + 5]]; };
    const int c = block(5);
    // Clockwise from the top-left block, most significant bit first, as OpenCV numbers them.
    return (block(0) >= c ? 128 : 0) | (block(1) >= c ? 64 : 0) | (block(2) >= c ? 32 : 0) |
           (block(6) >= c ? 16 : 0) | (block(10) >= c ? 8 : 0) | (block(9) >= c ? 4 : 0) |
           (block(8) >= c ? 2 : 0) | (block(4) >= c ? 1 : 0);
  };
  const int n = max_stages > 0 ? std::min(max_stages, stage_count()) : stage_count();
  for (int si = 0; si < n; ++si) {
    const Stage& stage = (*stages_)[static_cast<std::size_t>(si)];
    float total = 0.f;
    for (const Stump& s : stage.stumps) {
      const int c = code(offsets_[static_cast<std::size_t>(s.feature)]);
      total += (s.subset[static_cast<std::size_t>(c >> 5)] & (1 << (c & 31))) ? s.left : s.right;
    }
    if (total < stage.threshold) return si;
  }
  return n;
}

}  // namespace minder::core::detail
