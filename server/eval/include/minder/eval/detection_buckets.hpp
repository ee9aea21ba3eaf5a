// Where a face detector fails: detection rates of `minder-eval detection` split by face size and,
// for sets that carry them (WIDER FACE's flags.csv), by the annotators' attribute flags.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core/types.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace minder::eval {

// One ground-truth face: its box and its attribute flags (flag name -> code; empty when the set
// has no flags file).
struct TruthFace {
  cv::Rect2f box;
  std::map<std::string, int> flags;
};

// The attribute columns read from a flags file, in output order.
inline constexpr std::array<const char*, 5> kFlagNames{"pose", "occlusion", "blur", "illumination", "expression"};

// The comma-separated cells of one CSV line (no quoting, as the evaluation sets write them).
[[nodiscard]] std::vector<std::string> split_csv(const std::string& line);

// Reads WIDER FACE's flags.csv (`split,image,face,x,y,w,h,blur,expression,illumination,
// occlusion,pose,invalid`; header required, columns found by name) into `faces` (image ->
// faces, as read from the ground-truth boxes): row `face` of an image gives the flags of that
// image's face number `face`. Throws UsageError naming the file and row when a column is
// missing, a cell is not a number, or a row names a face the ground truth lacks or a box that
// differs from it. Images the flags do not name keep empty flags.
void read_flags(const std::filesystem::path& file, std::map<std::string, std::vector<TruthFace>>& faces);

// Per-bucket counts. Size buckets use the box width in pixels: < 24, 24-40, 40-80, 80-160,
// >= 160 (the lower bound inclusive).
class BucketCounts {
 public:
  // One ground-truth face and whether a detection matched it.
  void add_face(const TruthFace& face, bool detected);
  // One reported box that matched no face, in the size bucket of its own width.
  void add_false_positive(const cv::Rect2f& box);
  // {"by_size": [{"bucket", "faces", "detected", "detection_rate", "false_positives"}...],
  //  "by_flag": {"pose": {"0": {"faces", "detected", "detection_rate"}, ...}, ...}}
  // ("by_flag" is empty when no face carried flags).
  [[nodiscard]] nlohmann::json to_json() const;

  static constexpr std::array<float, 4> kSizeEdges{24.f, 40.f, 80.f, 160.f};

 private:
  struct Count {
    int faces = 0;
    int detected = 0;
    int false_positives = 0;
  };
  static std::size_t size_bucket(float width);
  std::array<Count, kSizeEdges.size() + 1> by_size_{};
  std::map<std::string, std::map<int, Count>> by_flag_;
};

}  // namespace minder::eval
