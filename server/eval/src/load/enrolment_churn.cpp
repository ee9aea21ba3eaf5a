#include <minder/eval/load/enrolment_churn.hpp>

#include <minder/core/source/drawn_face.hpp>

#include <opencv2/imgcodecs.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>

namespace minder::eval::load {

namespace http = boost::beast::http;
using nlohmann::json;

namespace {

constexpr const char* kBoundary = "minder-load-photos-5c1b";

std::string jpeg(const cv::Mat& img) {
  std::vector<uchar> buf;
  cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, 92});
  return {buf.begin(), buf.end()};
}

std::vector<std::string> drawn_faces(std::size_t n) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    cv::Mat img(360, 480, CV_8UC3, cv::Scalar(90 + 10.0 * static_cast<double>(i % 5), 120, 60));
    core::draw_face(img, cv::Point(200 + 10 * static_cast<int>(i % 7), 180), 110 + 5 * static_cast<int>(i % 4));
    out.push_back(jpeg(img));
  }
  return out;
}

}  // namespace

std::vector<std::string> load_face_photos(const std::filesystem::path& dir, std::size_t limit) {
  if (dir.empty()) return drawn_faces(limit);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<std::string> out;
  for (const auto& f : files) {
    if (out.size() >= limit) break;
    const cv::Mat img = cv::imread(f.string(), cv::IMREAD_COLOR);
    if (!img.empty()) out.push_back(jpeg(img));
  }
  return out;
}

std::string multipart_photos(const std::vector<const std::string*>& photos, std::string& body) {
  body.clear();
  for (std::size_t i = 0; i < photos.size(); ++i) {
    body += std::string("--") + kBoundary + "\r\nContent-Disposition: form-data; name=\"image\"; filename=\"photo" +
            std::to_string(i + 1) + ".jpg\"\r\nContent-Type: image/jpeg\r\n\r\n";
    body += *photos[i];
    body += "\r\n";
  }
  body += std::string("--") + kBoundary + "--\r\n";
  return std::string("multipart/form-data; boundary=") + kBoundary;
}

std::vector<std::string> screen_photos(const boost::asio::ip::tcp::endpoint& ep, const std::vector<std::string>& photos) {
  const auto person = http_call(ep, http::verb::post, "/api/v1/people",
                                json{{"name", "load-probe-" + std::to_string(::getpid())}, {"role", "known"}}.dump(),
                                "application/json");
  if (person.status != 201) throw std::runtime_error("cannot create the probe person: " + std::to_string(person.status) + " " + person.body);
  const std::string id = std::to_string(json::parse(person.body)["id"].get<std::int64_t>());
  std::vector<std::string> accepted;
  for (const auto& p : photos) {
    std::string body;
    const std::string type = multipart_photos({&p}, body);
    if (http_call(ep, http::verb::post, "/api/v1/people/" + id + "/samples", body, type, std::chrono::seconds(60)).status == 201)
      accepted.push_back(p);
  }
  (void)http_call(ep, http::verb::delete_, "/api/v1/people/" + id);
  return accepted;
}

void enrol_resident_people(const boost::asio::ip::tcp::endpoint& ep, const std::vector<std::string>& photos,
                           std::size_t people, std::size_t photos_each) {
  for (std::size_t k = 0; k < people && !photos.empty(); ++k) {
    const auto person = http_call(ep, http::verb::post, "/api/v1/people",
                                  json{{"name", "load-resident-" + std::to_string(k)}, {"role", "known"}}.dump(),
                                  "application/json");
    if (person.status != 201) throw std::runtime_error("cannot create a resident person: " + std::to_string(person.status) + " " + person.body);
    std::vector<const std::string*> picked;
    for (std::size_t i = 0; i < photos_each; ++i) picked.push_back(&photos[(k * photos_each + i) % photos.size()]);
    std::string body;
    const std::string type = multipart_photos(picked, body);
    const auto id = std::to_string(json::parse(person.body)["id"].get<std::int64_t>());
    const auto up = http_call(ep, http::verb::post, "/api/v1/people/" + id + "/samples", body, type, std::chrono::seconds(60));
    if (up.status != 201) throw std::runtime_error("cannot enrol a resident person: " + std::to_string(up.status) + " " + up.body);
  }
}

EnrolmentChurn::EnrolmentChurn(boost::asio::ip::tcp::endpoint ep, std::vector<std::string> photos, ChurnParams params)
    : ep_(ep), photos_(std::move(photos)), params_(params), thread_([this] { loop(); }) {}

EnrolmentChurn::~EnrolmentChurn() { stop(); }

void EnrolmentChurn::stop() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
}

bool EnrolmentChurn::call(http::verb verb, const std::string& target, const std::string& body, const std::string& type,
                          std::string* answer) {
  try {
    auto a = http_call(ep_, verb, target, body, type, std::chrono::seconds(60));
    if (a.status >= 200 && a.status < 300) {
      if (answer) *answer = std::move(a.body);
      return true;
    }
    if (failures_ < 5) std::cerr << "load: " << http::to_string(verb) << " " << target << " answered " << a.status << " " << a.body << "\n";
  } catch (const std::exception& e) {
    if (failures_ < 5) std::cerr << "load: " << http::to_string(verb) << " " << target << ": " << e.what() << "\n";
  }
  ++failures_;
  return false;
}

void EnrolmentChurn::cycle(std::size_t k) {
  std::string answer;
  const std::string name = "load-" + std::to_string(::getpid()) + "-" + std::to_string(k);
  if (!call(http::verb::post, "/api/v1/people", json{{"name", name}, {"role", "known"}}.dump(), "application/json", &answer))
    return;
  const auto id = json::parse(answer)["id"].get<std::int64_t>();
  people_.push_back(id);
  const std::string person = "/api/v1/people/" + std::to_string(id);

  std::vector<const std::string*> picked;
  for (std::size_t i = 0; i < params_.photos_per_upload; ++i) picked.push_back(&photos_[(k * params_.photos_per_upload + i) % photos_.size()]);
  std::string body;
  const std::string type = multipart_photos(picked, body);
  const auto t0 = std::chrono::steady_clock::now();
  const bool uploaded = call(http::verb::post, person + "/samples", body, type, &answer);
  upload_ms_max_ = std::max(upload_ms_max_, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  if (uploaded) {
    ++uploads_;
    photos_uploaded_ += picked.size();
    const json samples = json::parse(answer)["samples"];
    if (k % 2 == 1 && !samples.empty() &&
        call(http::verb::delete_, person + "/samples/" + std::to_string(samples[0]["id"].get<std::int64_t>()), {}, {}))
      ++samples_deleted_;
  }
  while (people_.size() > params_.keep) {
    if (call(http::verb::delete_, "/api/v1/people/" + std::to_string(people_.front()), {}, {})) ++people_deleted_;
    people_.pop_front();
  }
}

void EnrolmentChurn::loop() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / params_.cycles_per_s));
  auto next = std::chrono::steady_clock::now();
  for (std::size_t k = 0; running_ && !photos_.empty(); ++k) {
    std::this_thread::sleep_until(next);
    if (!running_) break;
    ++cycles_;
    cycle(k);
    next = std::max(next + period, std::chrono::steady_clock::now());
  }
}

json EnrolmentChurn::report() const {
  return {{"cycles", cycles_},
          {"uploads", uploads_},
          {"photos_uploaded", photos_uploaded_},
          {"samples_deleted", samples_deleted_},
          {"people_deleted", people_deleted_},
          {"failures", failures_},
          {"upload_ms_max", std::round(upload_ms_max_ * 10) / 10}};
}

}  // namespace minder::eval::load
