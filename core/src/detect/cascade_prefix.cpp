#include "cascade_prefix.hpp"

#include <stdexcept>

namespace minder::core::detail {

namespace {

cv::FileNode cascade_root(const cv::FileStorage& fs, const std::string& path) {
  const cv::FileNode root = fs.getFirstTopLevelNode();
  if (root.empty() || !root.isMap() || !root["stages"].isSeq() || root["stages"].size() == 0)
    throw std::invalid_argument("not a new-format cascade (no stages): " + path);
  return root;
}

// Writes the value of `node` (not its name) to `out`: OpenCV has no node copy, and the cascade
// holds only maps, sequences, numbers and strings.
void write_value(cv::FileStorage& out, const cv::FileNode& node) {
  if (node.isMap()) {
    out << "{";
    for (const cv::FileNode child : node) {
      out << child.name();
      write_value(out, child);
    }
    out << "}";
  } else if (node.isSeq()) {
    out << "[";
    for (const cv::FileNode child : node) write_value(out, child);
    out << "]";
  } else if (node.isInt()) {
    out << static_cast<int>(node);
  } else if (node.isReal()) {
    out << static_cast<double>(node);
  } else {
    out << static_cast<std::string>(node);
  }
}

}  // namespace

int cascade_stage_count(const std::string& path) {
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception&) {
    throw std::invalid_argument("not a readable cascade: " + path);
  }
  if (!fs.isOpened()) throw std::invalid_argument("not a readable cascade: " + path);
  return static_cast<int>(cascade_root(fs, path)["stages"].size());
}

cv::CascadeClassifier load_cascade_prefix(const std::string& path, int stages) {
  const int total = cascade_stage_count(path);
  if (stages < 1 || stages > total)
    throw std::invalid_argument("cascade prefix: stages must be in 1.." + std::to_string(total));
  const cv::FileStorage in(path, cv::FileStorage::READ);
  const cv::FileNode root = cascade_root(in, path);
  // Rewritten in memory: the same cascade with `stages` stages (the features are all kept, the
  // stages index them).
  cv::FileStorage out(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  out << "cascade" << "{";
  for (const cv::FileNode child : root) {
    const std::string key = child.name();
    out << key;
    if (key == "stageNum") {
      out << stages;
    } else if (key == "stages") {
      out << "[";
      int i = 0;
      for (auto it = child.begin(); it != child.end() && i < stages; ++it, ++i) write_value(out, *it);
      out << "]";
    } else {
      write_value(out, child);
    }
  }
  out << "}";
  const cv::FileStorage prefix(out.releaseAndGetString(), cv::FileStorage::READ | cv::FileStorage::MEMORY);
  cv::CascadeClassifier cascade;
  if (!cascade.read(prefix.getFirstTopLevelNode()) || cascade.empty())
    throw std::invalid_argument("cascade prefix: OpenCV refused the cut cascade of " + path);
  return cascade;
}

}  // namespace minder::core::detail
