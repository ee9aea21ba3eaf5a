#include <minder/hardware/sim/sim_host.hpp>

#include <stdlib.h>

#include <atomic>
#include <deque>
#include <filesystem>
#include <optional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include <minder/hardware/sim/pty.hpp>

#include "host_loop.hpp"

namespace minder::hw::sim {

namespace net = boost::asio;
namespace fs = std::filesystem;
using boost::system::error_code;

struct SimHost::Impl {
  Impl(DeviceModel& m, SimHostParams p) : model(m), params(std::move(p)), io(loop.io), master(io), timer(io) {
    if (params.link_path.empty()) {
      std::string tmpl = (fs::temp_directory_path() / "minder-sim-XXXXXX").string();
      if (::mkdtemp(tmpl.data()) == nullptr) throw std::system_error(errno, std::generic_category(), "mkdtemp");
      temp_dir = tmpl;
      params.link_path = (fs::path(tmpl) / "tty").string();
    }
    plug();  // on the constructing thread: the io thread is not running yet
    loop.start([this] { schedule_tick(); });
  }

  ~Impl() {
    loop.stop([this] {
      unplug_now();
      timer.cancel();
    });
    error_code ignored;
    fs::remove(params.link_path, ignored);
    if (!temp_dir.empty()) fs::remove_all(temp_dir, ignored);
  }

  // --- io thread (or constructor) ---
  void plug() {
    pty.emplace();
    slave_path = pty->slave_path();
    master.assign(pty->release_master());
    ++generation;
    // Swap the link atomically so a driver retrying open() never sees a half-made one.
    const std::string tmp = params.link_path + ".new";
    error_code ec;
    fs::remove(tmp, ec);
    fs::create_symlink(slave_path, tmp);
    fs::rename(tmp, params.link_path);
    is_plugged = true;
    do_read();
  }

  void unplug_now() {
    if (!is_plugged) return;
    is_plugged = false;
    ++generation;
    error_code ec;
    master.close(ec);
    pty.reset();
    fs::remove(params.link_path, ec);
    slave_path.clear();
    pending.clear();
    writing = false;
  }

  void do_read() {
    master.async_read_some(net::buffer(buffer), [this, gen = generation](error_code ec, std::size_t n) {
      if (gen != generation || ec) return;
      received += n;
      if (muted) return do_read();
      Bytes out;
      {
        std::lock_guard lock(mu);
        model.receive(ByteView(buffer.data(), n), params.clock(), out);
      }
      emit(std::move(out));
      do_read();
    });
  }

  void schedule_tick() {
    timer.expires_after(params.tick);
    timer.async_wait([this](error_code ec) {
      if (ec) return;
      Bytes out;
      {
        std::lock_guard lock(mu);
        model.advance(params.clock(), out);
      }
      // A device talking into an unplugged cable is not heard.
      if (is_plugged && !muted) emit(std::move(out));
      schedule_tick();
    });
  }

  void emit(Bytes out) {
    if (out.empty()) return;
    if (pending_bytes() + out.size() > params.max_pending_output) return;
    pending.push_back(std::move(out));
    if (!writing) do_write();
  }

  std::size_t pending_bytes() const {
    std::size_t n = 0;
    for (const auto& b : pending) n += b.size();
    return n;
  }

  void do_write() {
    writing = true;
    net::async_write(master, net::buffer(pending.front()), [this, gen = generation](error_code ec, std::size_t) {
      if (gen != generation) return;
      writing = false;
      if (ec) return;
      pending.pop_front();
      if (!pending.empty()) do_write();
    });
  }

  template <class F>
  void run_sync(F&& f) {
    loop.run_sync(std::forward<F>(f));
  }

  DeviceModel& model;
  SimHostParams params;
  std::string temp_dir;
  detail::HostLoop loop;
  net::io_context& io;
  net::posix::stream_descriptor master;
  net::steady_timer timer;
  std::optional<Pty> pty;
  std::array<std::uint8_t, 4096> buffer{};
  std::deque<Bytes> pending;
  bool writing = false;
  unsigned generation = 0;
  std::atomic<bool> is_plugged{false};
  std::atomic<bool> muted{false};
  std::atomic<std::uint64_t> received{0};
  std::string slave_path;
  std::mutex mu;
};

SimHost::SimHost(DeviceModel& model, SimHostParams params) : impl_(std::make_unique<Impl>(model, std::move(params))) {}
SimHost::~SimHost() = default;

std::string SimHost::path() const { return impl_->params.link_path; }

std::string SimHost::pty_path() const {
  std::string p;
  impl_->run_sync([&] { p = impl_->slave_path; });
  return p;
}

void SimHost::unplug() {
  impl_->run_sync([this] { impl_->unplug_now(); });
}

void SimHost::replug() {
  impl_->run_sync([this] {
    if (impl_->is_plugged) return;
    {
      std::lock_guard lock(impl_->mu);
      impl_->model.on_replug();
    }
    impl_->plug();
  });
}

bool SimHost::plugged() const { return impl_->is_plugged; }
void SimHost::set_muted(bool muted) { impl_->muted = muted; }
std::mutex& SimHost::mutex() { return impl_->mu; }
std::uint64_t SimHost::bytes_received() const { return impl_->received; }

}  // namespace minder::hw::sim
