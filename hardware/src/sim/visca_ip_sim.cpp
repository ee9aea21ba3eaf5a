#include <minder/hardware/sim/visca_ip_sim.hpp>

#include <array>
#include <atomic>
#include <deque>
#include <optional>
#include <random>
#include <system_error>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "host_loop.hpp"

namespace minder::hw::sim {

namespace net = boost::asio;
using boost::system::error_code;
using udp = net::ip::udp;
using tcp = net::ip::tcp;

struct ViscaIpSim::Impl {
  Impl(ViscaDevice::Params head, ViscaIpSimParams p)
      : camera(head),
        params(std::move(p)),
        io(loop.io),
        udp_socket(io),
        acceptor(io),
        client(io),
        timer(io),
        rng(params.faults.seed) {
    if (const auto ec = bind()) throw std::system_error(std::error_code(ec), "visca-ip simulator: bind");
    loop.start([this] { schedule_tick(); });
  }

  ~Impl() {
    loop.stop([this] {
      close_now();
      timer.cancel();
    });
  }

  // --- io thread (or constructor) ---
  error_code bind() {
    const net::ip::address loopback = net::ip::address_v4::loopback();
    error_code ec;
    if (params.transport == IpTransport::udp) {
      udp_socket.open(udp::v4(), ec);
      if (!ec) udp_socket.bind({loopback, params.port}, ec);
      if (ec) {
        error_code ignored;
        udp_socket.close(ignored);
        return ec;
      }
      params.port = udp_socket.local_endpoint().port();
    } else {
      acceptor.open(tcp::v4(), ec);
      if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
      if (!ec) acceptor.bind({loopback, params.port}, ec);
      if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
      if (ec) {
        error_code ignored;
        acceptor.close(ignored);
        return ec;
      }
      params.port = acceptor.local_endpoint().port();
    }
    bound_port = params.port;
    ++generation;
    plugged = true;
    if (params.transport == IpTransport::udp)
      do_receive();
    else
      do_accept();
    return {};
  }

  void close_now() {
    if (!plugged) return;
    plugged = false;
    ++generation;
    error_code ignored;
    udp_socket.close(ignored);
    acceptor.close(ignored);
    client.close(ignored);
    peer.reset();
    held.reset();
    pending.clear();
    writing = false;
  }

  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }

  // --- UDP ---
  void do_receive() {
    udp_socket.async_receive_from(net::buffer(rx), sender, [this, gen = generation](error_code ec, std::size_t n) {
      if (gen != generation || ec == net::error::operation_aborted) return;
      if (!ec && !muted) on_datagram(ByteView(rx.data(), n));
      do_receive();
    });
  }

  void on_datagram(ByteView d) {
    peer = sender;
    std::vector<Bytes> out;
    {
      std::lock_guard lock(mu);
      if (chance(params.faults.drop_in)) {
        ++counters.dropped_in;
        return;
      }
      ++counters.received;
      camera.receive(d, params.clock(), out);
    }
    send_all(std::move(out));
  }

  void send_all(std::vector<Bytes> out) {
    for (auto& d : out) {
      bool drop = false, twice = false, hold = false;
      {
        std::lock_guard lock(mu);
        drop = chance(params.faults.drop_out);
        twice = chance(params.faults.duplicate);
        hold = chance(params.faults.reorder);
        if (drop) ++counters.dropped_out;
        else if (hold && !held) ++counters.reordered;
        else if (twice) ++counters.duplicated;
      }
      if (drop) continue;
      if (hold && !held) {
        held = std::move(d);
        held_ticks = 0;
        continue;
      }
      send_datagram(d);
      if (twice) send_datagram(d);
      flush_held();
    }
  }

  void flush_held() {
    if (!held) return;
    send_datagram(*held);
    held.reset();
  }

  void send_datagram(const Bytes& d) {
    if (!peer) return;
    auto copy = std::make_shared<const Bytes>(d);
    udp_socket.async_send_to(net::buffer(*copy), *peer, [copy](error_code, std::size_t) {});
    std::lock_guard lock(mu);
    ++counters.sent;
  }

  // --- TCP ---
  void do_accept() {
    acceptor.async_accept([this, gen = generation](error_code ec, tcp::socket s) {
      if (gen != generation || ec == net::error::operation_aborted) return;
      if (!ec) {
        error_code ignored;
        client.close(ignored);
        client = std::move(s);
        pending.clear();
        writing = false;
        ++client_generation;
        {
          std::lock_guard lock(mu);
          ++counters.connections;
        }
        do_read();
      }
      do_accept();
    });
  }

  void do_read() {
    client.async_read_some(net::buffer(rx), [this, cg = client_generation](error_code ec, std::size_t n) {
      if (cg != client_generation) return;
      if (ec) {
        error_code ignored;
        client.close(ignored);
        return;
      }
      if (!muted) {
        Bytes out;
        {
          std::lock_guard lock(mu);
          ++counters.received;
          camera.head().receive(ByteView(rx.data(), n), params.clock(), out);
        }
        write(std::move(out));
      }
      do_read();
    });
  }

  void write(Bytes out) {
    if (out.empty() || !client.is_open()) return;
    pending.push_back(std::move(out));
    if (!writing) do_write();
  }

  void do_write() {
    writing = true;
    net::async_write(client, net::buffer(pending.front()), [this, cg = client_generation](error_code ec, std::size_t) {
      if (cg != client_generation) return;
      writing = false;
      if (ec) return;
      pending.pop_front();
      {
        std::lock_guard lock(mu);
        ++counters.sent;
      }
      if (!pending.empty()) do_write();
    });
  }

  // --- time ---
  void schedule_tick() {
    timer.expires_after(params.tick);
    timer.async_wait([this](error_code ec) {
      if (ec) return;
      std::vector<Bytes> datagrams;
      Bytes stream;
      {
        std::lock_guard lock(mu);
        if (params.transport == IpTransport::udp) {
          camera.advance(params.clock(), datagrams);
          std::erase_if(datagrams, [this](const Bytes&) {
            const bool lost = chance(params.faults.drop_completions);
            counters.dropped_out += lost ? 1 : 0;
            return lost;
          });
        } else {
          camera.head().advance(params.clock(), stream);
        }
      }
      // A camera off the network is not heard.
      if (plugged && !muted) {
        if (held && held_ticks++ >= 1) flush_held();
        send_all(std::move(datagrams));
        write(std::move(stream));
      }
      schedule_tick();
    });
  }

  ViscaIpCamera camera;
  ViscaIpSimParams params;
  detail::HostLoop loop;
  net::io_context& io;
  udp::socket udp_socket;
  tcp::acceptor acceptor;
  tcp::socket client;
  net::steady_timer timer;
  std::mt19937_64 rng;
  std::array<std::uint8_t, 2048> rx{};
  udp::endpoint sender;
  std::optional<udp::endpoint> peer;
  std::optional<Bytes> held;
  unsigned held_ticks = 0;
  std::deque<Bytes> pending;
  bool writing = false;
  unsigned generation = 0;
  unsigned client_generation = 0;
  std::atomic<std::uint16_t> bound_port{0};
  std::atomic<bool> plugged{false};
  std::atomic<bool> muted{false};
  mutable std::mutex mu;  // camera, rng, faults, counters
  ViscaIpSimCounters counters;
};

ViscaIpSim::ViscaIpSim(ViscaDevice::Params head, ViscaIpSimParams params)
    : impl_(std::make_unique<Impl>(head, std::move(params))) {}
ViscaIpSim::~ViscaIpSim() = default;

std::uint16_t ViscaIpSim::port() const { return impl_->bound_port; }
IpTransport ViscaIpSim::transport() const { return impl_->params.transport; }

void ViscaIpSim::unplug() {
  impl_->loop.run_sync([this] { impl_->close_now(); });
}

void ViscaIpSim::replug() {
  error_code ec;
  impl_->loop.run_sync([&] {
    if (!impl_->plugged) ec = impl_->bind();
  });
  if (ec) throw std::system_error(std::error_code(ec), "visca-ip simulator: bind");
}

void ViscaIpSim::set_muted(bool muted) { impl_->muted = muted; }

void ViscaIpSim::set_faults(const DatagramFaults& faults) {
  std::lock_guard lock(impl_->mu);
  impl_->params.faults = faults;
  impl_->rng.seed(faults.seed);
}

ViscaIpSimCounters ViscaIpSim::counters() const {
  std::lock_guard lock(impl_->mu);
  auto c = impl_->counters;
  c.camera = impl_->camera.counters();
  return c;
}

std::mutex& ViscaIpSim::mutex() { return impl_->mu; }
ViscaIpCamera& ViscaIpSim::camera() { return impl_->camera; }

}  // namespace minder::hw::sim
