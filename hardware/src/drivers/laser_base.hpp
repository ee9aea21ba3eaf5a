// What both laser drivers share: publishing the latest scan for other threads.
#pragma once

#include <memory>
#include <mutex>

#include <minder/hardware/laser.hpp>

#include "link_engine.hpp"

namespace minder::hw::detail {

class LaserBase : public LaserDriver, public LinkEngine {
 public:
  std::shared_ptr<const LaserScan> last_scan() const override {
    std::lock_guard lock(mu_);
    return scan_;
  }
  std::uint64_t scans_received() const override {
    std::lock_guard lock(mu_);
    return count_;
  }

 protected:
  using LinkEngine::LinkEngine;

  void publish_scan(LaserScan scan) {
    scan.stamp = std::chrono::system_clock::now();
    auto shared = std::make_shared<const LaserScan>(std::move(scan));
    std::lock_guard lock(mu_);
    scan_ = std::move(shared);
    ++count_;
  }

 private:
  mutable std::mutex mu_;
  std::shared_ptr<const LaserScan> scan_;
  std::uint64_t count_ = 0;
};

}  // namespace minder::hw::detail
