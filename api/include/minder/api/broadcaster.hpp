// Fan-out of telemetry to the WebSocket sessions (Beast chat-server `shared_state` style).
//
// Producers (the perception strand, device strands) call publish() from any thread; each message
// is serialised once and shared. Every session filters by its subscription on its own strand and
// keeps its own bounded queue, so a slow client only loses its own oldest telemetry.
//
// Thread-safety: all members are thread-safe. The registry mutex is held only to copy the list
// of sessions, never while a session does work.
#pragma once

#include <minder/common/shared_holder.hpp>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace minder::api {

// Topics a client may subscribe to.
inline const std::vector<std::string>& stream_topics() {
  static const std::vector<std::string> topics = {"tracks", "identities", "attention", "control",
                                                  "devices", "events", "frames", "status", "persons"};
  return topics;
}

struct StreamMessage {
  std::string topic;
  std::shared_ptr<const std::string> text;    // JSON; for frames, the header message
  std::shared_ptr<const std::string> binary;  // JPEG bytes for frames, else null
  std::uint64_t seq = 0;                      // frame sequence number the message belongs to
  double t = 0.0;                             // frame time, for per-client frame pacing
  std::chrono::steady_clock::time_point captured;   // when the frame was captured (latency)
  std::chrono::steady_clock::time_point published;  // when publish() was called
};

// One subscriber of the stream: a WebSocket session, whatever its transport. deliver() and close()
// may be called from any thread and must return at once (they post to the client's strand).
class StreamClient {
 public:
  virtual void deliver(const StreamMessage& m) = 0;
  virtual void close() = 0;
  [[nodiscard]] virtual double frame_fps() const = 0;

 protected:
  ~StreamClient() = default;
};

class Broadcaster {
 public:
  void join(const std::shared_ptr<StreamClient>& client);
  void leave(const StreamClient* client);

  // `captured`: when the message's frame was captured, for the frame-to-message latency; by
  // default the time of publishing.
  using TimePoint = std::chrono::steady_clock::time_point;
  void publish(const std::string& topic, std::string json_text, std::uint64_t seq, double t,
               std::optional<TimePoint> captured = std::nullopt);
  void publish_frame(std::string header_json, std::string jpeg, std::uint64_t seq, double t,
                     std::optional<TimePoint> captured = std::nullopt);

  // The highest frame rate any client asks for (0 = nobody wants frames), so the producer can
  // skip JPEG encoding when nobody watches.
  [[nodiscard]] double frame_demand_fps() const;
  [[nodiscard]] std::size_t clients() const;
  // Telemetry messages dropped over all sessions, ever.
  [[nodiscard]] std::uint64_t dropped_total() const { return dropped_total_.load(); }
  void count_drop() { dropped_total_.fetch_add(1, std::memory_order_relaxed); }
  // Tells every session to close (shutdown).
  void close_all();

  // A listener told of every message (frames included) on the publisher's thread, after the
  // sessions: other outlets of the stream (the MQTT bridge). It must return at once — enqueue,
  // never do I/O. Taps stay for the broadcaster's lifetime.
  using Tap = std::function<void(const StreamMessage&)>;
  void add_tap(Tap tap);

 private:
  void deliver(const StreamMessage& m);
  std::vector<std::shared_ptr<StreamClient>> snapshot() const;

  struct Entry {
    const StreamClient* raw;  // identity only, never dereferenced
    std::weak_ptr<StreamClient> weak;
  };
  mutable std::mutex mutex_;
  std::vector<Entry> sessions_;
  std::atomic<std::uint64_t> dropped_total_{0};
  common::SharedHolder<const std::vector<Tap>> taps_{std::make_shared<const std::vector<Tap>>()};
};

}  // namespace minder::api
