// The test's own MQTT client (libmosquitto on its own loop thread): subscribes to a filter and
// records every message with its retain flag, so tests can wait for topics, read retained
// messages as a newly arriving client does, and publish commands. Thread-safe.
#pragma once

#include <mosquitto.h>

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace minder::test {

struct MqttRecord {
  std::string topic;
  std::string payload;
  bool retained = false;
};

class MqttProbe {
 public:
  MqttProbe(int port, const std::string& filter) : filter_(filter) {
    mosquitto_lib_init();
    mosq_ = mosquitto_new(nullptr, true, this);
    mosquitto_connect_callback_set(mosq_, [](mosquitto* m, void* self, int rc) {
      if (rc == 0) mosquitto_subscribe(m, nullptr, static_cast<MqttProbe*>(self)->filter_.c_str(), 1);
    });
    mosquitto_subscribe_callback_set(mosq_, [](mosquitto*, void* self, int, int, const int*) {
      auto* p = static_cast<MqttProbe*>(self);
      std::lock_guard lock(p->mu_);
      p->subscribed_ = true;
      p->cv_.notify_all();
    });
    mosquitto_message_callback_set(mosq_, [](mosquitto*, void* self, const mosquitto_message* m) {
      auto* p = static_cast<MqttProbe*>(self);
      std::lock_guard lock(p->mu_);
      p->records_.push_back({m->topic, std::string(static_cast<const char*>(m->payload), static_cast<std::size_t>(m->payloadlen)),
                             m->retain});
      p->cv_.notify_all();
    });
    if (mosquitto_connect(mosq_, "127.0.0.1", port, 30) != MOSQ_ERR_SUCCESS) throw std::runtime_error("probe: no broker");
    mosquitto_loop_start(mosq_);
    std::unique_lock lock(mu_);
    if (!cv_.wait_for(lock, std::chrono::seconds(10), [&] { return subscribed_; })) throw std::runtime_error("probe: no SUBACK");
  }
  ~MqttProbe() {
    mosquitto_disconnect(mosq_);
    mosquitto_loop_stop(mosq_, false);
    mosquitto_destroy(mosq_);
  }

  void publish(const std::string& topic, const std::string& payload, bool retain = false) {
    mosquitto_publish(mosq_, nullptr, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 1, retain);
  }

  // The first record (from index `from` on) that satisfies `pred`, waiting up to `timeout`.
  std::optional<MqttRecord> wait_for(const std::function<bool(const MqttRecord&)>& pred,
                                     std::chrono::milliseconds timeout = std::chrono::seconds(10), std::size_t from = 0) {
    std::unique_lock lock(mu_);
    std::optional<MqttRecord> found;
    cv_.wait_for(lock, timeout, [&] {
      for (std::size_t i = from; i < records_.size(); ++i)
        if (pred(records_[i])) return (found = records_[i]).has_value();
      return false;
    });
    return found;
  }
  std::optional<MqttRecord> wait_topic(const std::string& topic, std::chrono::milliseconds timeout = std::chrono::seconds(10),
                                       std::size_t from = 0) {
    return wait_for([&](const MqttRecord& r) { return r.topic == topic; }, timeout, from);
  }
  std::optional<MqttRecord> wait_payload(const std::string& topic, const std::string& payload,
                                         std::chrono::milliseconds timeout = std::chrono::seconds(10), std::size_t from = 0) {
    return wait_for([&](const MqttRecord& r) { return r.topic == topic && r.payload == payload; }, timeout, from);
  }
  [[nodiscard]] std::size_t size() const {
    std::lock_guard lock(mu_);
    return records_.size();
  }
  [[nodiscard]] std::vector<MqttRecord> records() const {
    std::lock_guard lock(mu_);
    return records_;
  }

 private:
  std::string filter_;
  mosquitto* mosq_ = nullptr;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool subscribed_ = false;
  std::vector<MqttRecord> records_;
};

}  // namespace minder::test
