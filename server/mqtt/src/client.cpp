#include <minder/mqtt/client.hpp>

#include <mosquitto.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace minder::mqtt {
namespace {

// libmosquitto's global state (its random source, OpenSSL) is set up once for the process and
// left for the process' exit: mosquitto_lib_init is not thread-safe, call_once makes it so.
void init_library() {
  static std::once_flag once;
  std::call_once(once, [] { mosquitto_lib_init(); });
}

const char* or_null(const std::string& s) { return s.empty() ? nullptr : s.c_str(); }

void check(int rc, const char* what) {
  if (rc != MOSQ_ERR_SUCCESS) throw std::runtime_error(std::string(what) + ": " + mosquitto_strerror(rc));
}

}  // namespace

struct Client::Impl {
  Impl(ClientParams p, OnConnected c, OnMessage m, OnLog l)
      : params(std::move(p)), on_connected(std::move(c)), on_message(std::move(m)), log(std::move(l)) {
    init_library();
    mosq = mosquitto_new(params.client_id.empty() ? nullptr : params.client_id.c_str(), true, this);
    if (!mosq) throw std::runtime_error("mqtt: cannot create a client");
    try {
      configure();
    } catch (...) {
      mosquitto_destroy(mosq);
      throw;
    }
  }

  ~Impl() { mosquitto_destroy(mosq); }

  void configure() {
    // The loop runs on our own thread (not mosquitto_loop_start): libmosquitto must lock.
    check(mosquitto_threaded_set(mosq, true), "mqtt threads");
    check(mosquitto_int_option(mosq, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311), "mqtt protocol");
    if (params.username)
      check(mosquitto_username_pw_set(mosq, params.username->c_str(), params.password ? params.password->c_str() : nullptr),
            "mqtt credentials");
    if (params.will)
      check(mosquitto_will_set(mosq, params.will->topic.c_str(), static_cast<int>(params.will->payload.size()),
                               params.will->payload.data(), params.will->qos, params.will->retain),
            "mqtt last will");
    if (params.broker.tls) {
      const auto& t = params.tls;
      if (t.ca_file.empty()) check(mosquitto_int_option(mosq, MOSQ_OPT_TLS_USE_OS_CERTS, 1), "mqtt tls");
      if (!t.ca_file.empty() || !t.cert_file.empty())
        check(mosquitto_tls_set(mosq, or_null(t.ca_file), t.ca_file.empty() ? "/etc/ssl/certs" : nullptr,
                                or_null(t.cert_file), or_null(t.key_file), nullptr),
              "mqtt tls files");
    }
    mosquitto_connect_callback_set(mosq, [](mosquitto*, void* self, int rc) { static_cast<Impl*>(self)->connected_cb(rc); });
    mosquitto_disconnect_callback_set(mosq, [](mosquitto*, void* self, int) { static_cast<Impl*>(self)->disconnected_cb(); });
    mosquitto_publish_callback_set(mosq, [](mosquitto*, void* self, int) { static_cast<Impl*>(self)->release_slot(); });
    mosquitto_message_callback_set(mosq, [](mosquitto*, void* self, const mosquitto_message* m) {
      auto* impl = static_cast<Impl*>(self);
      if (!impl->on_message || !m->topic) return;
      impl->on_message(m->topic, std::string(static_cast<const char*>(m->payload), static_cast<std::size_t>(m->payloadlen)));
    });
  }

  // ---- libmosquitto callbacks (network thread, inside mosquitto_loop) ----------------------

  void connected_cb(int rc) {
    if (rc != 0) {  // refused: the broker closes the link, the loop backs off and retries
      if (rc != last_refusal && log) log(std::string("mqtt connection refused: ") + mosquitto_connack_string(rc));
      last_refusal = rc;
      return;
    }
    last_refusal = 0;
    down_reported = false;
    connected.store(true);
    ++connects;
    {
      std::lock_guard lock(mu);
      backoff = params.reconnect_min;
    }
    if (on_connected) on_connected();
    flush();
  }

  void disconnected_cb() {
    if (connected.load() && !quit.load() && log) log("mqtt connection lost; reconnecting");
    connected.store(false);
    in_flight.store(0);  // QoS 0 packets still unwritten died with the socket
  }

  // ---- sending ----------------------------------------------------------------------------

  // Hands one message to libmosquitto, which copies it; false when the link is gone.
  bool send(const Message& m) {
    const int rc = mosquitto_publish(mosq, nullptr, m.topic.c_str(), static_cast<int>(m.payload.size()), m.payload.data(),
                                     m.qos, m.retain);
    if (rc != MOSQ_ERR_SUCCESS) return false;
    published.fetch_add(1, std::memory_order_relaxed);
    return true;
  }

  bool take_slot() {
    int n = in_flight.load();
    while (n < kMaxInFlight)
      if (in_flight.compare_exchange_weak(n, n + 1)) return true;
    return false;
  }

  // Never below zero: the count is reset when the link drops, and a QoS 1 message libmosquitto
  // resends after the reconnect is acknowledged later.
  void release_slot() {
    int n = in_flight.load();
    while (n > 0 && !in_flight.compare_exchange_weak(n, n - 1)) {}
  }

  void enqueue_locked(Message m) {
    if (waiting.size() >= params.queue_limit) {
      waiting.pop_front();
      ++dropped;
    }
    waiting.push_back(std::move(m));
  }

  void publish(Message m) {
    {
      std::lock_guard lock(mu);
      if (!connected.load() || !waiting.empty() || !take_slot()) {
        enqueue_locked(std::move(m));
        return;
      }
    }
    if (send(m)) return;
    release_slot();
    std::lock_guard lock(mu);
    enqueue_locked(std::move(m));
  }

  // Moves waiting messages to libmosquitto while the link has room. No lock is held while
  // libmosquitto is called, so its internal locks never nest with ours.
  void flush() {
    while (connected.load()) {
      Message m;
      {
        std::lock_guard lock(mu);
        if (waiting.empty() || !take_slot()) return;
        m = std::move(waiting.front());
        waiting.pop_front();
      }
      if (!send(m)) {
        release_slot();
        std::lock_guard lock(mu);
        waiting.push_front(std::move(m));
        return;
      }
    }
  }

  // ---- network thread ---------------------------------------------------------------------

  void run() {
    bool first = true;
    while (!quit.load()) {
      const int rc = first ? mosquitto_connect_async(mosq, params.broker.host.c_str(), params.broker.port, params.keepalive_s)
                           : mosquitto_reconnect_async(mosq);
      first = false;  // the first call stored the broker's address, even when it failed
      if (rc != MOSQ_ERR_SUCCESS && !down_reported && log) {
        log("mqtt broker " + params.broker.host + ":" + std::to_string(params.broker.port) +
                   " not reachable (" + mosquitto_strerror(rc) + "); retrying");
        down_reported = true;
      }
      if (rc == MOSQ_ERR_SUCCESS) {
        while (!quit.load()) {
          if (mosquitto_loop(mosq, 100, 1) != MOSQ_ERR_SUCCESS) break;
          flush();
        }
      }
      if (quit.load()) break;  // still connected: stop() says goodbye
      connected.store(false);
      std::unique_lock lock(mu);
      const auto wait = backoff;
      backoff = std::min(backoff * 2, params.reconnect_max);
      wake.wait_for(lock, wait, [&] { return quit.load(); });
    }
  }

  void stop(std::optional<Message> last) {
    if (!thread.joinable()) return;
    {
      std::lock_guard lock(mu);
      quit.store(true);
    }
    wake.notify_all();
    thread.join();
    if (connected.load()) {
      // The thread is gone: finish on this one. The last message and DISCONNECT are written by
      // a few loop rounds; a broker that has stopped reading gets no more than half a second.
      if (last) send(*last);
      mosquitto_disconnect(mosq);
      for (int i = 0; i < 5 && mosquitto_loop(mosq, 100, 1) == MOSQ_ERR_SUCCESS; ++i) {}
      connected.store(false);
    }
  }

  ClientParams params;
  OnConnected on_connected;
  OnMessage on_message;
  OnLog log;
  mosquitto* mosq = nullptr;
  std::thread thread;
  std::atomic<bool> quit{false};
  std::atomic<bool> connected{false};
  std::atomic<int> in_flight{0};
  std::atomic<std::uint64_t> published{0};
  std::atomic<std::uint64_t> connects{0};
  int last_refusal = 0;        // network thread only
  bool down_reported = false;  // network thread only
  mutable std::mutex mu;  // waiting, dropped, backoff
  std::condition_variable wake;
  std::deque<Message> waiting;
  std::uint64_t dropped = 0;
  std::chrono::milliseconds backoff{params.reconnect_min};
};

Client::Client(ClientParams params, OnConnected on_connected, OnMessage on_message, OnLog log)
    : impl_(std::make_unique<Impl>(std::move(params), std::move(on_connected), std::move(on_message), std::move(log))) {}

Client::~Client() { stop(); }

void Client::start() {
  if (!impl_->thread.joinable() && !impl_->quit.load()) impl_->thread = std::thread([this] { impl_->run(); });
}

void Client::publish(Message m) { impl_->publish(std::move(m)); }

void Client::subscribe(const std::string& filter, int qos) {
  if (impl_->connected.load()) mosquitto_subscribe(impl_->mosq, nullptr, filter.c_str(), qos);
}

void Client::stop(std::optional<Message> last) { impl_->stop(std::move(last)); }

ClientCounters Client::counters() const {
  ClientCounters c;
  c.connected = impl_->connected.load();
  c.connects = impl_->connects.load();
  c.published = impl_->published.load();
  std::lock_guard lock(impl_->mu);
  c.dropped = impl_->dropped;
  c.queued = impl_->waiting.size();
  return c;
}

}  // namespace minder::mqtt
