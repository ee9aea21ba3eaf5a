// The real minderd process on a broker: "online" while it runs, the broker's last-will
// "offline" when it is killed with SIGKILL, and "offline" from a clean SIGTERM shutdown.
#include "support/child_process.hpp"
#include "support/mosquitto_broker.hpp"
#include "support/mqtt_probe.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace {

using minder::test::ChildProcess;
using minder::test::MosquittoBroker;
using minder::test::MqttProbe;
using minder::test::MqttRecord;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kMinderd = std::string(MINDER_BIN_DIR) + "/minderd";

struct MinderdRun {
  MinderdRun(const MosquittoBroker& broker, const std::string& name)
      : dir(fs::temp_directory_path() / ("minderd-mqtt-" + name + "-" + std::to_string(::getpid()))) {
    fs::create_directories(dir);
    std::ofstream(dir / "config.json") << nlohmann::json{{"mqtt", {{"url", broker.url()}, {"robot_id", name}}},
                                                         {"attention", {{"enabled", false}}}}.dump();
    process = std::make_unique<ChildProcess>(std::vector<std::string>{
        kMinderd, "--listen", "127.0.0.1:0", "--data-dir", dir.string(), "--config", (dir / "config.json").string(),
        "--source", "synthetic?width=160&height=120"});
  }
  ~MinderdRun() {
    process.reset();
    fs::remove_all(dir);
  }
  fs::path dir;
  std::unique_ptr<ChildProcess> process;
};

auto availability(const std::string& robot, const std::string& value) {
  return [topic = "minder/" + robot + "/availability", value](const MqttRecord& r) { return r.topic == topic && r.payload == value; };
}

TEST(MinderdMqtt, KilledWithSigkillTheBrokerPublishesTheLastWill) {
  if (!MosquittoBroker::available()) GTEST_SKIP() << "mosquitto is not installed (scripts/setup.sh)";
  MosquittoBroker broker;
  MqttProbe probe(broker.port(), "minder/killed/#");
  MinderdRun run(broker, "killed");
  ASSERT_TRUE(probe.wait_for(availability("killed", "online"), 30s)) << run.process->err();
  const auto seen = probe.size();
  run.process->signal(SIGKILL);
  const auto offline = probe.wait_for(availability("killed", "offline"), 10s, seen);
  ASSERT_TRUE(offline);
  MqttProbe late(broker.port(), "minder/killed/availability");
  const auto retained = late.wait_topic("minder/killed/availability");
  ASSERT_TRUE(retained);
  EXPECT_EQ(retained->payload, "offline");
  EXPECT_TRUE(retained->retained);
}

TEST(MinderdMqtt, ACleanShutdownLeavesOffline) {
  if (!MosquittoBroker::available()) GTEST_SKIP() << "mosquitto is not installed (scripts/setup.sh)";
  MosquittoBroker broker;
  MqttProbe probe(broker.port(), "minder/clean/#");
  MinderdRun run(broker, "clean");
  ASSERT_TRUE(probe.wait_for(availability("clean", "online"), 30s)) << run.process->err();
  const auto seen = probe.size();
  run.process->signal(SIGTERM);
  EXPECT_EQ(run.process->wait(10s), 0) << run.process->err();
  EXPECT_TRUE(probe.wait_for(availability("clean", "offline"), 5s, seen));
}

}  // namespace
