#include <minder/eval/load/rest_poller.hpp>

#include <minder/eval/load/http_call.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

namespace minder::eval::load {

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(static_cast<double>(v.size() - 1), std::floor(q * static_cast<double>(v.size()))))];
}

double round2(double x) { return std::round(x * 100) / 100; }

}  // namespace

RestPoller::RestPoller(boost::asio::ip::tcp::endpoint ep, double per_s)
    : ep_(ep), per_s_(per_s), started_(std::chrono::steady_clock::now()) {
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(per_s / 12.5)));
  for (std::size_t i = 0; i < n; ++i) workers_.emplace_back([this, i, n] { loop(i, n, per_s_ / static_cast<double>(n)); });
}

RestPoller::~RestPoller() { stop(); }

void RestPoller::stop() {
  running_ = false;
  for (auto& w : workers_)
    if (w.joinable()) w.join();
  seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

void RestPoller::loop(std::size_t worker, std::size_t workers, double per_s) {
  using Clock = std::chrono::steady_clock;
  static constexpr std::array<const char*, 4> kTargets{"/api/v1/people", "/api/v1/config", "/api/v1/health", "/metrics"};
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / per_s));
  Clock::time_point next = started_ + period * static_cast<Clock::rep>(worker) / static_cast<Clock::rep>(workers);  // staggered
  for (std::size_t i = worker; running_; ++i) {
    std::this_thread::sleep_until(next);
    const char* target = kTargets[i % kTargets.size()];
    const auto t0 = Clock::now();
    std::string failure;
    bool transport = false;
    try {
      const auto answer = http_call(ep_, boost::beast::http::verb::get, target);
      if (answer.status < 200 || answer.status >= 300) failure = "answered " + std::to_string(answer.status);
    } catch (const std::exception& e) {
      failure = e.what();
      transport = true;
    }
    const auto t1 = Clock::now();
    next += period;
    std::lock_guard lock(mutex_);
    ms_.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (!failure.empty() && not_2xx_ + transport_errors_ < 5) std::cerr << "load: GET " << target << ": " << failure << "\n";
    if (!failure.empty()) ++(transport ? transport_errors_ : not_2xx_);
    if (t1 - next > std::chrono::seconds(1)) {
      ++late_;
      next = t1;
    }
  }
}

nlohmann::json RestPoller::report() const {
  return {{"requests", ms_.size()},
          {"per_s", seconds_ > 0 ? round2(static_cast<double>(ms_.size()) / seconds_) : 0.0},
          {"not_2xx", not_2xx_},
          {"transport_errors", transport_errors_},
          {"late", late_},
          {"ms_p50", round2(quantile(ms_, 0.5))},
          {"ms_p99", round2(quantile(ms_, 0.99))},
          {"ms_max", round2(ms_.empty() ? 0 : *std::max_element(ms_.begin(), ms_.end()))}};
}

}  // namespace minder::eval::load
