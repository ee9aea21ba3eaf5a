#include <minder/server/frame_capture.hpp>
#include <minder/server/log.hpp>

#include <chrono>
#include <exception>

namespace minder::server {

const char* to_string(FrameCapture::State s) {
  switch (s) {
    case FrameCapture::State::running: return "running";
    case FrameCapture::State::ended: return "ended";
    case FrameCapture::State::stopped: return "stopped";
    case FrameCapture::State::failed: return "failed";
  }
  return "unknown";
}

FrameCapture::FrameCapture(std::unique_ptr<core::FrameSource> source, Sink sink)
    : source_(std::move(source)), sink_(std::move(sink)), description_(source_->description()) {}

FrameCapture::~FrameCapture() { stop(); }

void FrameCapture::start() {
  stop_requested_ = false;
  state_ = State::running;
  thread_ = std::thread([this] { run(); });
}

void FrameCapture::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
  if (state_ == State::running) state_ = State::stopped;
}

std::string FrameCapture::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

void FrameCapture::run() {
  using clock = std::chrono::steady_clock;
  const double fps = source_->fps();
  const bool paced = !source_->live() && fps > 0;
  const auto interval = paced ? std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(1.0 / fps))
                              : clock::duration::zero();
  auto due = clock::now();
  std::uint64_t n = 0;
  try {
    while (!stop_requested_) {
      auto frame = source_->next();
      if (!frame) {
        MINDER_LOG(info, "capture") << description_ << " ended after " << n << " frames";
        state_ = State::ended;
        return;
      }
      sink_({std::move(*frame), clock::now()});
      captured_.fetch_add(1, std::memory_order_relaxed);
      ++n;
      if (paced) {
        // Sleep to the ideal time of the next frame, in short steps so stop() is prompt. After a
        // stall of more than a frame the schedule restarts from now rather than bursting to
        // catch up.
        due += interval;
        if (clock::now() > due + interval) due = clock::now();
        while (!stop_requested_ && clock::now() < due)
          std::this_thread::sleep_for(std::min<clock::duration>(due - clock::now(), std::chrono::milliseconds(20)));
      }
    }
  } catch (const std::exception& e) {
    {
      std::lock_guard lock(error_mutex_);
      error_ = e.what();
    }
    MINDER_LOG(error, "capture") << description_ << " failed: " << e.what();
    state_ = State::failed;
  }
}

}  // namespace minder::server
