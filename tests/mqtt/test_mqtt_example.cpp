// api/examples/mqtt_watch.py against a real broker: it prints the retained state and the
// events of one robot as sentences with their JSON, and runs its hook when the master comes home.
#include "support/child_process.hpp"
#include "support/mosquitto_broker.hpp"
#include "support/mqtt_probe.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using minder::test::ChildProcess;
using minder::test::MosquittoBroker;
using minder::test::MqttProbe;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

TEST(MqttExample, PrintsStateAndEventsAndRunsTheMasterHomeHook) {
  if (!MosquittoBroker::available() || !fs::exists("/usr/bin/mosquitto_sub"))
    GTEST_SKIP() << "mosquitto or mosquitto-clients is not installed (scripts/setup.sh)";
  MosquittoBroker broker;
  MqttProbe robot(broker.port(), "minder/hall/#");
  robot.publish("minder/hall/state",
                R"({"in_view":[],"strangers":1,"master_present":false,"mode":"auto","control_state":"searching"})", true);
  const fs::path marker = fs::temp_directory_path() / ("minder-mqtt-example-" + std::to_string(::getpid()));
  fs::remove(marker);
  ChildProcess watch({"/usr/bin/python3", std::string(MINDER_SOURCE_DIR) + "/api/examples/mqtt_watch.py", "--port",
                      std::to_string(broker.port()), "--robot", "hall", "--count", "2", "--on-master-home",
                      "touch " + marker.string()});
  ASSERT_TRUE(watch.wait_for_stdout("strangers: 1", 10s)) << watch.err();  // subscribed: the retained state came
  robot.publish("minder/hall/events",
                R"({"type":"event","seq":4,"t":1.5,"event_id":3,"kind":"master_present","track_id":2,"person_id":1,"name":"Ann"})");
  EXPECT_EQ(watch.wait(10s), 0) << watch.err();
  EXPECT_NE(watch.out().find("the master (Ann) came home\t{"), std::string::npos) << watch.out();
  EXPECT_NE(watch.out().find("\"event_id\": 3"), std::string::npos) << watch.out();
  EXPECT_TRUE(fs::exists(marker));
  fs::remove(marker);
}

}  // namespace
