#include <minder/eval/detection_buckets.hpp>

#include <minder/eval/command.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace minder::eval {

namespace {

int to_int(const std::string& cell, const std::string& where) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(cell, &used);
    if (used == cell.size()) return v;
  } catch (const std::exception&) {
  }
  throw UsageError(where + ": '" + cell + "' is not an integer");
}

// A flags box equals the ground truth's up to the rounding of either file.
bool same_box(const cv::Rect2f& a, const cv::Rect2f& b) {
  return std::abs(a.x - b.x) < 1.f && std::abs(a.y - b.y) < 1.f && std::abs(a.width - b.width) < 1.f &&
         std::abs(a.height - b.height) < 1.f;
}

// The labels of BucketCounts' size buckets, in order (its kSizeEdges).
constexpr std::array<const char*, BucketCounts::kSizeEdges.size() + 1> kSizeLabels{"<24", "24-40", "40-80", "80-160",
                                                                                    ">=160"};

double rate(int part, int whole) { return whole > 0 ? static_cast<double>(part) / whole : 0.0; }

}  // namespace

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  return out;
}

void read_flags(const std::filesystem::path& file, std::map<std::string, std::vector<TruthFace>>& faces) {
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read flags file " + file.string());
  std::string line;
  if (!std::getline(in, line)) throw UsageError(file.string() + ": empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::vector<std::string> header = split_csv(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw UsageError(file.string() + ": no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t image = column("image"), face = column("face");
  const std::array<std::size_t, 4> box{column("x"), column("y"), column("w"), column("h")};
  std::vector<std::size_t> flag_columns;
  for (const char* name : kFlagNames) flag_columns.push_back(column(name));
  for (int row = 2; std::getline(in, line); ++row) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::string where = file.string() + ":" + std::to_string(row);
    const std::vector<std::string> cells = split_csv(line);
    if (cells.size() != header.size()) throw UsageError(where + ": expected " + std::to_string(header.size()) + " columns");
    const auto it = faces.find(cells[image]);
    const int index = to_int(cells[face], where);
    if (it == faces.end() || index < 0 || static_cast<std::size_t>(index) >= it->second.size())
      throw UsageError(where + ": no such face in the ground truth: " + cells[image] + " #" + cells[face]);
    TruthFace& truth = it->second[static_cast<std::size_t>(index)];
    const cv::Rect2f flagged(static_cast<float>(to_int(cells[box[0]], where)), static_cast<float>(to_int(cells[box[1]], where)),
                             static_cast<float>(to_int(cells[box[2]], where)), static_cast<float>(to_int(cells[box[3]], where)));
    if (!same_box(flagged, truth.box)) throw UsageError(where + ": box differs from the ground truth's");
    for (std::size_t k = 0; k < kFlagNames.size(); ++k) truth.flags[kFlagNames[k]] = to_int(cells[flag_columns[k]], where);
  }
}

std::size_t BucketCounts::size_bucket(float width) {
  return static_cast<std::size_t>(std::upper_bound(kSizeEdges.begin(), kSizeEdges.end(), width) - kSizeEdges.begin());
}

void BucketCounts::add_face(const TruthFace& face, bool detected) {
  Count& s = by_size_[size_bucket(face.box.width)];
  ++s.faces;
  s.detected += detected ? 1 : 0;
  for (const auto& [name, code] : face.flags) {
    Count& f = by_flag_[name][code];
    ++f.faces;
    f.detected += detected ? 1 : 0;
  }
}

void BucketCounts::add_false_positive(const cv::Rect2f& box) { ++by_size_[size_bucket(box.width)].false_positives; }

nlohmann::json BucketCounts::to_json() const {
  nlohmann::json sizes = nlohmann::json::array();
  for (std::size_t i = 0; i < by_size_.size(); ++i) {
    const Count& c = by_size_[i];
    sizes.push_back({{"bucket", kSizeLabels[i]},
                     {"faces", c.faces},
                     {"detected", c.detected},
                     {"detection_rate", rate(c.detected, c.faces)},
                     {"false_positives", c.false_positives}});
  }
  nlohmann::json flags = nlohmann::json::object();
  for (const auto& [name, codes] : by_flag_)
    for (const auto& [code, c] : codes)
      flags[name][std::to_string(code)] = {
          {"faces", c.faces}, {"detected", c.detected}, {"detection_rate", rate(c.detected, c.faces)}};
  return {{"by_size", sizes}, {"by_flag", flags}};
}

}  // namespace minder::eval
