// The enrolment share of `minder-eval load`: at a fixed rate, one cycle of gallery changes on
// its own thread — create a person, upload `photos_per_upload` photos to it in one multipart
// request, delete one of its samples on every other cycle, and delete the oldest person once
// more than `keep` exist — so the gallery (and the server's memory) stays bounded while it
// keeps changing. Every answer must be 2xx: the photos were screened beforehand (screen_photos).
//
// Thread-safety: the constructor starts the thread, stop() (or the destructor) joins it;
// report() and errors() after stop().
#pragma once

#include <minder/eval/load/http_call.hpp>

#include <boost/asio/ip/tcp.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace minder::eval::load {

// JPEG photos with one face each: up to `limit` images under `dir` (any format OpenCV reads,
// sorted by path), or, with an empty `dir`, drawn faces (core/source/drawn_face.hpp).
[[nodiscard]] std::vector<std::string> load_face_photos(const std::filesystem::path& dir, std::size_t limit);

// The photos the server accepts as enrolment samples, each tried once on a probe person that is
// deleted afterwards; run before the measurement, so refusals under load are errors.
[[nodiscard]] std::vector<std::string> screen_photos(const boost::asio::ip::tcp::endpoint& ep,
                                                     const std::vector<std::string>& photos);

// Enrols `people` people of `photos_each` photos (from `photos`, screened) who stay for the whole
// run, before the alone phase: the server recognises with a trained gallery in both phases, so
// the fps compared is that of the same perception and the churn adds only its own work. Throws
// when an answer is not 2xx.
void enrol_resident_people(const boost::asio::ip::tcp::endpoint& ep, const std::vector<std::string>& photos,
                           std::size_t people, std::size_t photos_each);

// A multipart/form-data body with the photos in the field `image`; returns its content type.
std::string multipart_photos(const std::vector<const std::string*>& photos, std::string& body);

struct ChurnParams {
  double cycles_per_s = 1;
  std::size_t photos_per_upload = 2;
  std::size_t keep = 4;
};

class EnrolmentChurn {
 public:
  EnrolmentChurn(boost::asio::ip::tcp::endpoint ep, std::vector<std::string> photos, ChurnParams params);
  ~EnrolmentChurn();
  EnrolmentChurn(const EnrolmentChurn&) = delete;
  EnrolmentChurn& operator=(const EnrolmentChurn&) = delete;

  void stop();
  // {"cycles","uploads","photos_uploaded","samples_deleted","people_deleted","failures","upload_ms_max"}.
  [[nodiscard]] nlohmann::json report() const;
  [[nodiscard]] std::uint64_t errors() const { return failures_; }

 private:
  void loop();
  void cycle(std::size_t k);
  // One request; false (and a counted, logged failure) unless the answer is 2xx.
  bool call(boost::beast::http::verb verb, const std::string& target, const std::string& body,
            const std::string& type, std::string* answer = nullptr);

  boost::asio::ip::tcp::endpoint ep_;
  std::vector<std::string> photos_;
  ChurnParams params_;
  std::atomic<bool> running_{true};
  std::deque<std::int64_t> people_;  // oldest first
  std::uint64_t cycles_ = 0, uploads_ = 0, photos_uploaded_ = 0, samples_deleted_ = 0, people_deleted_ = 0,
                failures_ = 0;
  double upload_ms_max_ = 0;
  std::thread thread_;
};

}  // namespace minder::eval::load
