// The MQTT bridge's cost on the perception path: Bridge::on_stream with a tracks message while
// the broker is absent (the client retries in the background, the queue overflows and drops) —
// what a frame pays for the bridge when the broker is gone.
#include <minder/mqtt/bridge.hpp>

#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>

namespace {

using namespace minder;

void BM_BridgeOnStreamBrokerAbsent(benchmark::State& state) {
  mqtt::BridgeParams p;
  p.robot_id = "bench";
  p.client.broker = {false, "127.0.0.1", 1};  // nothing listens on port 1
  mqtt::Bridge bridge(p, {});
  bridge.start();
  nlohmann::json tracks = {{"type", "tracks"}, {"seq", 1}, {"t", 0.0}, {"tracks", nlohmann::json::array()}};
  for (int i = 0; i < 4; ++i)
    tracks["tracks"].push_back({{"id", i}, {"state", "confirmed"}, {"box", {10, 20, 30, 40}},
                                {"identity", {{"person_id", i}, {"name", "P"}, {"role", "known"}}}});
  const auto text = std::make_shared<const std::string>(tracks.dump());
  for (auto _ : state) bridge.on_stream("tracks", text);
  bridge.stop();
  state.counters["dropped"] = static_cast<double>(bridge.counters().input_dropped + bridge.counters().client.dropped);
}
BENCHMARK(BM_BridgeOnStreamBrokerAbsent)->Unit(benchmark::kNanosecond);

}  // namespace
