// The real minderd process on a broker: "online" while it runs, the broker's last-will
// "offline" when it is killed with SIGKILL, and "offline" from a clean SIGTERM shutdown.
#include "support/child_process.hpp"
#include "support/mosquitto_broker.hpp"
#include "support/mqtt_probe.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace {

using minder::test::ChildProcess;
using minder::test::MosquittoBroker;
using minder::test::MqttProbe;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

using minder::test::kMinderd;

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

// A broker, a client on the robot's topics, and minderd running until it has said "online".
struct Online {
  explicit Online(const std::string& name)
      : robot(name), probe(broker.port(), "minder/" + name + "/#"), run(broker, name) {
    ok = probe.wait_payload(availability(), "online", 30s).has_value();
  }
  [[nodiscard]] std::string availability() const { return "minder/" + robot + "/availability"; }
  std::string robot;
  MosquittoBroker broker;
  MqttProbe probe;
  MinderdRun run;
  bool ok = false;
};

TEST(MinderdMqtt, KilledWithSigkillTheBrokerPublishesTheLastWill) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  Online o("killed");
  ASSERT_TRUE(o.ok) << o.run.process->err();
  const auto seen = o.probe.size();
  o.run.process->signal(SIGKILL);
  ASSERT_TRUE(o.probe.wait_payload(o.availability(), "offline", 10s, seen));
  MqttProbe late(o.broker.port(), "minder/killed/availability");
  const auto retained = late.wait_topic("minder/killed/availability");
  ASSERT_TRUE(retained);
  EXPECT_EQ(retained->payload, "offline");
  EXPECT_TRUE(retained->retained);
}

TEST(MinderdMqtt, ACleanShutdownLeavesOffline) {
  MINDER_SKIP_WITHOUT_MOSQUITTO();
  Online o("clean");
  ASSERT_TRUE(o.ok) << o.run.process->err();
  const auto seen = o.probe.size();
  o.run.process->signal(SIGTERM);
  EXPECT_EQ(o.run.process->wait(10s), 0) << o.run.process->err();
  EXPECT_TRUE(o.probe.wait_payload(o.availability(), "offline", 5s, seen));
}

}  // namespace
