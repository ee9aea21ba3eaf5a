// An MQTT 3.1.1 client over libmosquitto that keeps itself connected and never blocks its callers.
//
// Threads: the client owns one network thread running libmosquitto's loop; it connects, reads,
// writes and, when the connection fails or the broker goes away, reconnects with exponential
// backoff (reconnect_min doubling up to reconnect_max, back to the minimum after a CONNACK).
// The broker's last-will is registered with every connect.
//
// publish() may be called from any thread and only enqueues: while connected and fewer than
// kMaxInFlight messages are unwritten or unacknowledged, a message goes straight to libmosquitto
// (which queues it for the network thread); otherwise it waits in a bounded queue of
// `queue_limit` messages, oldest dropped first (counted), and is handed over when the link
// drains or comes back. A slow or absent broker therefore costs a publisher one short lock.
//
// on_connected runs on the network thread after every accepted CONNACK, before the waiting
// queue is flushed: the place to subscribe and to publish retained state again. on_message
// runs on the network thread for every message received; it may call publish().
//
// stop() publishes its last message if connected (e.g. availability "offline", so a clean exit
// reads the same as the will), disconnects, and returns within about half a second.
// Thread-safety: every public member is thread-safe.
#pragma once

#include <minder/mqtt/broker_url.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace minder::mqtt {

struct Message {
  std::string topic;
  std::string payload;
  int qos = 0;
  bool retain = false;

  bool operator==(const Message&) const = default;
};

struct TlsFiles {
  std::string ca_file;    // empty: the system's CA certificates
  std::string cert_file;  // client certificate (PEM); empty: none
  std::string key_file;   // its private key (PEM)

  bool operator==(const TlsFiles&) const = default;
};

struct ClientParams {
  BrokerUrl broker;
  std::string client_id;                     // empty: the broker assigns one
  std::optional<std::string> username, password;
  TlsFiles tls;                              // used with an mqtts:// broker
  std::optional<Message> will;
  int keepalive_s = 30;
  std::chrono::milliseconds reconnect_min{250};
  std::chrono::milliseconds reconnect_max{30000};
  std::size_t queue_limit = 1000;            // messages waiting while offline or congested

  bool operator==(const ClientParams&) const = default;
};

struct ClientCounters {
  bool connected = false;
  std::uint64_t connects = 0;   // accepted CONNACKs
  std::uint64_t published = 0;  // handed to libmosquitto
  std::uint64_t dropped = 0;    // pushed out of the full waiting queue
  std::size_t queued = 0;       // waiting now
};

class Client {
 public:
  static constexpr int kMaxInFlight = 64;

  using OnConnected = std::function<void()>;
  using OnMessage = std::function<void(const std::string& topic, const std::string& payload)>;
  // Told (on the network thread) when the link is lost or a CONNECT is refused, once per change.
  using OnLog = std::function<void(const std::string&)>;

  // Throws std::runtime_error when libmosquitto refuses the options (an unreadable TLS file, a
  // will topic with wildcards). Nothing connects before start().
  Client(ClientParams params, OnConnected on_connected, OnMessage on_message, OnLog log = {});
  ~Client();  // stop(std::nullopt)
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  void start();
  void publish(Message m);
  // Subscribes now if connected; on_connected is where subscriptions are renewed.
  void subscribe(const std::string& filter, int qos);
  void stop(std::optional<Message> last = std::nullopt);

  [[nodiscard]] ClientCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace minder::mqtt
