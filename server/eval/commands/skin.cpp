// `minder-eval skin`: pixel-level precision and recall of the multimodal paper's four skin rules
// on colour photos labelled automatically from 68-point landmarks (gt_landmarks68.csv, iBUG order):
//  - skin: inside the face outline (jaw 0-16 closed over the brows 26..17), minus the eyes
//    (36-41, 42-47), the mouth (48-59) and the brows (17-21, 22-26, drawn 1/12 face wide),
//    eroded by 2 pixels so that no boundary pixel is labelled;
//  - not skin: every pixel farther than one face width from every face box, and outside each
//    face's "body column" (1.5 face widths either side, from the chin to the image bottom), so
//    necks, shoulders and most hands are left unlabelled; pixels in between are not counted.
// Deterministic: the labels come from the CSV alone. The winner is the rule with the best F1.
#include <minder/eval/command.hpp>

#include <minder/core/detect/skin_rules.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace {

namespace fs = std::filesystem;
namespace mc = minder::core;
using minder::eval::UsageError;

struct Face {
  cv::Rect box;
  std::vector<cv::Point> points;  // 68
};

std::map<std::string, std::vector<Face>> read_landmarks(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw UsageError("cannot read --landmarks " + file.string());
  std::map<std::string, std::vector<Face>> faces;
  std::string line;
  std::getline(in, line);  // header: split,image,face_idx,box_x,box_y,box_w,box_h,x0,y0,...
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::stringstream ss(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() != 7 + 136) throw UsageError(file.string() + ":" + std::to_string(row) + ": expected 143 columns");
    Face f;
    f.box = cv::Rect(std::stoi(c[3]), std::stoi(c[4]), std::stoi(c[5]), std::stoi(c[6]));
    for (int i = 0; i < 68; ++i) f.points.emplace_back(std::stoi(c[7 + 2 * i]), std::stoi(c[8 + 2 * i]));
    faces[c[1]].push_back(std::move(f));
  }
  return faces;
}

std::vector<cv::Point> span(const Face& f, int from, int to) {
  return {f.points.begin() + from, f.points.begin() + to + 1};
}

// 255 = skin, 128 = not skin, 0 = unlabelled.
cv::Mat label(cv::Size size, const std::vector<Face>& faces) {
  cv::Mat skin = cv::Mat::zeros(size, CV_8UC1);
  cv::Mat near = cv::Mat::zeros(size, CV_8UC1);
  for (const Face& f : faces) {
    std::vector<cv::Point> outline = span(f, 0, 16);
    for (int i = 26; i >= 17; --i) outline.push_back(f.points[static_cast<std::size_t>(i)]);
    cv::Mat one = cv::Mat::zeros(size, CV_8UC1);
    cv::fillPoly(one, std::vector<std::vector<cv::Point>>{outline}, 255);
    cv::fillPoly(one, std::vector<std::vector<cv::Point>>{span(f, 36, 41), span(f, 42, 47), span(f, 48, 59)}, 0);
    const int brow = std::max(2, f.box.width / 12);
    cv::polylines(one, std::vector<std::vector<cv::Point>>{span(f, 17, 21), span(f, 22, 26)}, false, 0, brow);
    cv::erode(one, one, cv::getStructuringElement(cv::MORPH_RECT, {5, 5}));
    skin |= one;
    const int w = f.box.width;
    cv::rectangle(near, cv::Rect(f.box.x - w, f.box.y - w, 3 * w, 3 * w), 255, cv::FILLED);
    cv::rectangle(near, cv::Rect(f.box.x - 3 * w / 2, f.box.y, 4 * w, size.height), 255, cv::FILLED);
  }
  cv::Mat labels(size, CV_8UC1, cv::Scalar(128));
  labels.setTo(0, near);
  labels.setTo(255, skin);
  return labels;
}

struct Counts {
  long tp = 0, fp = 0, fn = 0, tn = 0;
};

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

nlohmann::json run(const minder::eval::Args& args) {
  const fs::path dir = args.str("images");
  const auto faces = read_landmarks(args.str("landmarks"));
  std::map<mc::SkinRule, Counts> counts;
  std::vector<double> us, vs;
  long skin_pixels = 0, other_pixels = 0;
  for (const auto& [name, list] : faces) {
    const cv::Mat img = cv::imread((dir / name).string(), cv::IMREAD_COLOR);
    if (img.empty()) throw UsageError("cannot read image " + (dir / name).string());
    const cv::Mat labels = label(img.size(), list);
    std::map<mc::SkinRule, cv::Mat> masks;
    for (mc::SkinRule rule : mc::kSkinRules) masks[rule] = mc::skin_mask(img, rule);
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        const uchar l = labels.at<uchar>(y, x);
        if (l == 0) continue;
        const bool truth = l == 255;
        if (truth) {
          const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
          const mc::Yuv c = mc::bgr_to_yuv(p[0], p[1], p[2]);
          us.push_back(c.u);
          vs.push_back(c.v);
        }
        (truth ? skin_pixels : other_pixels)++;
        for (auto& [rule, mask] : masks) {
          const bool said = mask.at<uchar>(y, x) != 0;
          Counts& k = counts[rule];
          (said ? (truth ? k.tp : k.fp) : (truth ? k.fn : k.tn))++;
        }
      }
    std::cerr << name << ": " << list.size() << " faces labelled\n";
  }
  nlohmann::json rules = nlohmann::json::object();
  std::string best;
  double best_f1 = -1.0;
  for (const auto& [rule, k] : counts) {
    const double precision = k.tp + k.fp > 0 ? static_cast<double>(k.tp) / static_cast<double>(k.tp + k.fp) : 0.0;
    const double recall = k.tp + k.fn > 0 ? static_cast<double>(k.tp) / static_cast<double>(k.tp + k.fn) : 0.0;
    const double f1 = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
    const double fpr = k.fp + k.tn > 0 ? static_cast<double>(k.fp) / static_cast<double>(k.fp + k.tn) : 0.0;
    rules[std::string(mc::to_string(rule))] = {
        {"precision", precision}, {"recall", recall}, {"f1", f1}, {"false_positive_rate", fpr}};
    if (f1 > best_f1) best_f1 = f1, best = std::string(mc::to_string(rule));
  }
  return {{"images", faces.size()},
          {"skin_pixels", skin_pixels},
          {"non_skin_pixels", other_pixels},
          {"skin_u_percentiles_5_50_95", {percentile(us, 0.05), percentile(us, 0.5), percentile(us, 0.95)}},
          {"skin_v_percentiles_5_50_95", {percentile(vs, 0.05), percentile(vs, 0.5), percentile(vs, 0.95)}},
          {"rules", rules},
          {"best_by_f1", best}};
}

const minder::eval::Registration kSkin{{
    "skin",
    "--images DIR --landmarks FILE (gt_landmarks68.csv: split,image,face_idx,box_x,box_y,box_w,box_h,x0,y0,...)",
    {"images", "landmarks"},
    {},
    run,
}};

}  // namespace
