// Runs a DeviceModel on the master side of a pty, on its own thread: bytes from the driver go to
// the model, its output goes back, and every `tick` the model advances to `clock()`.
// path() is a symlink that stays valid across unplug()/replug(), so a driver pointed at it sees a
// USB adapter being pulled and plugged back in.
//
// Thread-safety: every public member may be called from any thread; model access goes through
// Simulator::with() (or mutex()), which serialises with the host thread.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include <minder/hardware/sim/clock.hpp>
#include <minder/hardware/sim/device_model.hpp>

namespace minder::hw::sim {

struct SimHostParams {
  SimClock clock = steady_clock();
  std::chrono::milliseconds tick{5};     // real time between model advances
  std::string link_path;                 // empty: a fresh temporary directory's "tty"
  std::size_t max_pending_output = 1 << 16;  // bytes; output beyond (no reader) is dropped
};

class SimHost {
 public:
  SimHost(DeviceModel& model, SimHostParams params);  // throws std::system_error (no pty)
  ~SimHost();
  SimHost(const SimHost&) = delete;
  SimHost& operator=(const SimHost&) = delete;

  [[nodiscard]] std::string path() const;      // the stable symlink
  [[nodiscard]] std::string pty_path() const;  // the current /dev/pts/N ("" while unplugged)
  void unplug();  // closes the master and removes the link; blocks until done
  void replug();  // a new pty behind the same link; the model's on_replug() runs
  [[nodiscard]] bool plugged() const;
  // A hung device: while muted, input is ignored and nothing is sent (the line stays up).
  void set_muted(bool muted);
  [[nodiscard]] std::mutex& mutex();
  [[nodiscard]] std::uint64_t bytes_received() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A model and its host, the model constructed from its Params.
template <class Model>
class Simulator {
 public:
  explicit Simulator(typename Model::Params params = {}, SimHostParams host = {})
      : model_(std::move(params)), host_(model_, std::move(host)) {}

  [[nodiscard]] std::string path() const { return host_.path(); }
  [[nodiscard]] std::string pty_path() const { return host_.pty_path(); }
  void unplug() { host_.unplug(); }
  void replug() { host_.replug(); }
  [[nodiscard]] bool plugged() const { return host_.plugged(); }
  void set_muted(bool muted) { host_.set_muted(muted); }
  [[nodiscard]] SimHost& host() { return host_; }

  // Runs f(model) under the host's lock: read state, change the world, inject faults.
  template <class F>
  auto with(F&& f) {
    std::lock_guard lock(host_.mutex());
    return f(model_);
  }

 private:
  Model model_;  // before host_: the host thread uses it and stops before it is destroyed
  SimHost host_;
};

}  // namespace minder::hw::sim
