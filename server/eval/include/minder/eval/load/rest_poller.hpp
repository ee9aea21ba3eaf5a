// The REST share of `minder-eval load`: GETs of /api/v1/people, /api/v1/config, /api/v1/health
// and /metrics in turn, at a fixed total rate, each on a fresh connection. The rate is split over
// one worker thread per 12.5 requests/s (independent clients: one slow answer does not hold up the
// others); a worker's request due while its previous one still runs waits for it, and a worker
// more than a second behind skips ahead (counted as `late`) rather than bursting.
//
// Thread-safety: the constructor starts the workers, stop() (or the destructor) joins them;
// report() and errors() after stop().
#pragma once

#include <boost/asio/ip/tcp.hpp>

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace minder::eval::load {

class RestPoller {
 public:
  RestPoller(boost::asio::ip::tcp::endpoint ep, double per_s);
  ~RestPoller();
  RestPoller(const RestPoller&) = delete;
  RestPoller& operator=(const RestPoller&) = delete;

  void stop();
  // {"requests","per_s","not_2xx","transport_errors","late","ms_p50","ms_p99","ms_max"}.
  [[nodiscard]] nlohmann::json report() const;
  [[nodiscard]] std::uint64_t errors() const { return not_2xx_ + transport_errors_; }

 private:
  void loop(std::size_t worker, std::size_t workers, double per_s);

  boost::asio::ip::tcp::endpoint ep_;
  double per_s_;
  std::atomic<bool> running_{true};
  std::chrono::steady_clock::time_point started_;
  std::mutex mutex_;  // the figures below
  std::uint64_t not_2xx_ = 0, transport_errors_ = 0, late_ = 0;
  std::vector<double> ms_;
  double seconds_ = 0;
  std::vector<std::thread> workers_;
};

}  // namespace minder::eval::load
