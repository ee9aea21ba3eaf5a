#include <minder/core/recognize/classifier.hpp>
#include <minder/core/recognize/cohort.hpp>
#include <minder/core/recognize/normalize.hpp>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

namespace minder::core::recognize {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& why) {
  throw std::runtime_error("face cohort " + path.string() + ": " + why);
}

bool is_image(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".pgm" || ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

std::vector<cv::Mat> read_directory(const fs::path& dir, std::size_t first) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && is_image(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.size() > first) files.resize(first);
  std::vector<cv::Mat> out;
  for (const auto& f : files) {
    cv::Mat img = cv::imread(f.string(), cv::IMREAD_GRAYSCALE);
    if (img.empty()) fail(f, "not a readable image");
    out.push_back(std::move(img));
  }
  return out;
}

// NumPy format 1.0/2.0: magic, version, header length, a Python dict literal, then the data.
std::vector<cv::Mat> read_npy(const fs::path& path, std::size_t first) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, "\x93NUMPY", 6) != 0) fail(path, "not a .npy file");
  std::uint32_t header_len = 0;
  if (magic[6] == 1) {
    unsigned char b[2];
    in.read(reinterpret_cast<char*>(b), 2);
    header_len = b[0] | (b[1] << 8);
  } else {
    unsigned char b[4];
    in.read(reinterpret_cast<char*>(b), 4);
    header_len = b[0] | (b[1] << 8) | (b[2] << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
  }
  std::string header(header_len, '\0');
  if (!in.read(header.data(), header_len)) fail(path, "truncated header");
  std::smatch descr, shape;
  if (!std::regex_search(header, descr, std::regex("'descr':\\s*'([<|>]?)(u1|f8|f4)'")) ||
      !std::regex_search(header, shape, std::regex("'shape':\\s*\\((\\d+),\\s*(\\d+),\\s*(\\d+)\\)")))
    fail(path, "expects an N x H x W array of uint8 or float");
  if (header.find("'fortran_order': True") != std::string::npos) fail(path, "Fortran order is not supported");
  if (descr[1] == ">") fail(path, "big-endian data is not supported");
  const std::size_t n = std::stoul(shape[1]), h = std::stoul(shape[2]), w = std::stoul(shape[3]);
  if (h < 4 || w < 4 || h > 4096 || w > 4096) fail(path, "implausible image size");
  const std::string type = descr[2];
  const int cv_type = type == "u1" ? CV_8U : type == "f4" ? CV_32F : CV_64F;
  std::vector<cv::Mat> out;
  for (std::size_t i = 0; i < std::min(n, first); ++i) {
    cv::Mat raw(static_cast<int>(h), static_cast<int>(w), cv_type);
    if (!in.read(reinterpret_cast<char*>(raw.data), static_cast<std::streamsize>(raw.total() * raw.elemSize())))
      fail(path, "truncated data");
    cv::Mat grey;
    raw.convertTo(grey, CV_8U, cv_type == CV_8U ? 1.0 : 255.0);
    out.push_back(std::move(grey));
  }
  return out;
}

}  // namespace

std::vector<cv::Mat> read_face_cohort(const fs::path& path, std::size_t first) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return read_directory(path, first);
  if (!fs::is_regular_file(path, ec)) fail(path, "no such file or directory");
  return read_npy(path, first);
}

std::vector<LabelledFace> cohort_background(const std::vector<cv::Mat>& cohort, const NormalizeParams& np) {
  std::vector<LabelledFace> out;
  for (std::size_t i = 0; i < cohort.size(); ++i) {
    const cv::Mat& img = cohort[i];
    out.push_back({normalize_face(img, cv::Rect2f(0, 0, static_cast<float>(img.cols), static_cast<float>(img.rows)),
                                  std::nullopt, np),
                   static_cast<int>(i)});
  }
  return out;
}

}  // namespace minder::core::recognize
