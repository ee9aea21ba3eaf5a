#include <gtest/gtest.h>

#include <fstream>

#include <minder/hardware/sim/visca_device.hpp>
#include <minder/server/config_error.hpp>
#include <minder/server/device_config.hpp>

#include "support/hw_wait.hpp"

namespace minder::server {
namespace {

using nlohmann::json;

std::string error_key(const json& j) {
  try {
    (void)devices_config_from_json(j);
  } catch (const ConfigError& e) {
    return e.key;
  }
  return "";
}

TEST(DeviceConfig, EmptySectionMeansNoDevices) {
  const auto c = devices_config_from_json(json::object());
  EXPECT_FALSE(c.ptz);
  EXPECT_FALSE(c.laser);
  EXPECT_FALSE(c.motors);
  EXPECT_FALSE(c.sonar);
  EXPECT_FALSE(devices_config_from_json(json{{"ptz", nullptr}}).ptz);
}

TEST(DeviceConfig, TheIssueExampleParses) {
  const auto c = devices_config_from_json(json::parse(R"({
    "ptz": {"driver": "visca", "port": "/dev/ttyUSB0", "baud": 9600, "address": 1, "model": "evi-d30"},
    "laser": {"driver": "lms200", "port": "/dev/ttyS0"},
    "motors": {"driver": "minissc", "port": "/dev/ttyS1", "left_channel": 2, "right_channel": 3,
               "left": {"neutral_us": 1480, "range_us": 250}, "right": {"reversed": false}, "watchdog_ms": 250},
    "sonar": {"driver": "rflex", "port": "/dev/ttyS2", "counts_per_m": 1.476e3},
    "link": {"backoff_initial_ms": 50}
  })"));
  ASSERT_TRUE(c.ptz && c.laser && c.motors && c.sonar);
  EXPECT_EQ(c.ptz->port, "/dev/ttyUSB0");
  EXPECT_EQ(c.ptz->visca.model, hw::PtzModel::evi_d30);
  EXPECT_EQ(c.laser->driver, "lms200");
  EXPECT_EQ(c.laser->baud, 9600U);  // the LMS200 power-up rate when not given
  EXPECT_EQ(c.motors->motors.protocol, hw::servo::Protocol::minissc);
  EXPECT_EQ(c.motors->motors.left_channel, 2U);
  EXPECT_DOUBLE_EQ(c.motors->motors.left.neutral_us, 1480.0);
  EXPECT_DOUBLE_EQ(c.motors->motors.left.range_us, 250.0);
  EXPECT_FALSE(c.motors->motors.right.reversed);
  EXPECT_EQ(c.motors->motors.watchdog, std::chrono::milliseconds(250));
  EXPECT_EQ(c.sonar->baud, 115200U);
  EXPECT_EQ(c.link.backoff_initial, std::chrono::milliseconds(50));
  EXPECT_EQ(c.link.backoff_max, std::chrono::milliseconds(2000));
}

TEST(DeviceConfig, ErrorsNameTheDottedKey) {
  EXPECT_EQ(error_key(json{{"motors", {{"left_channel", 1}, {"right_channel", 1}}}}), "devices.motors.right_channel");
  EXPECT_EQ(error_key(json{{"motors", {{"left_channel", 9}}}}), "devices.motors.left_channel");
  EXPECT_EQ(error_key(json{{"motors", {{"left_channel", "0"}}}}), "devices.motors.left_channel");
  EXPECT_EQ(error_key(json{{"motors", {{"driver", "pololu"}, {"protocol", "minissc"}}}}), "devices.motors.protocol");
  EXPECT_EQ(error_key(json{{"motors", {{"driver", "minissc"}, {"protocol", nullptr}, {"baud", nullptr}}}}), "");
  EXPECT_EQ(error_key(json{{"motors", {{"left", {{"trim", 3}}}}}}), "devices.motors.left.trim");
  EXPECT_EQ(error_key(json{{"ptz", {{"model", "evi-d70"}}}}), "devices.ptz.model");
  EXPECT_EQ(error_key(json{{"ptz", {{"address", 0}}}}), "devices.ptz.address");
  EXPECT_EQ(error_key(json{{"laser", {{"driver", "urg"}}}}), "devices.laser.driver");
  EXPECT_EQ(error_key(json{{"laser", {{"driver", "lms200"}, {"resolution_centideg", 25}}}}),
            "devices.laser.resolution_centideg");
  EXPECT_EQ(error_key(json{{"sonar", {{"min_range_m", 2.0}, {"max_range_m", 1.0}}}}), "devices.sonar.max_range_m");
  EXPECT_EQ(error_key(json{{"camera", json::object()}}), "devices.camera");
  EXPECT_EQ(error_key(json{{"ptz", 3}}), "devices.ptz");
  EXPECT_EQ(error_key(json::array()), "devices");
  EXPECT_EQ(error_key(json{{"link", {{"backoff_initial_ms", 500}, {"backoff_max_ms", 100}}}}),
            "devices.link.backoff_max_ms");
}

TEST(DeviceConfig, DefaultBaudFollowsTheDevice) {
  const auto c = devices_config_from_json(json::parse(R"({"laser": {"driver": "lms200", "baud": null},
      "ptz": {"baud": null}, "motors": {"driver": "minissc", "baud": 19200}})"));
  EXPECT_EQ(c.laser->baud, 9600U);
  EXPECT_EQ(c.ptz->baud, 9600U);
  EXPECT_EQ(c.motors->baud, 19200U);
  EXPECT_EQ(devices_config_from_json(json{{"laser", {{"driver", "scip2"}}}}).laser->baud, 19200U);
}

TEST(DeviceConfig, PtzOverTheNetwork) {
  const auto udp = devices_config_from_json(json::parse(R"({"ptz": {"transport": "udp", "host": "192.168.0.90"}})"));
  ASSERT_TRUE(udp.ptz);
  EXPECT_EQ(udp.ptz->transport, hw::PtzTransport::udp);
  EXPECT_EQ(udp.ptz->host, "192.168.0.90");
  EXPECT_EQ(udp.ptz->net_port, 52381);
  const auto tcp = devices_config_from_json(json::parse(R"({"ptz": {"transport": "tcp", "host": "cam.local",
      "port": 5678, "retransmit_ms": 50, "max_retransmits": 5, "reply_timeout_ms": 800, "baud": null}})"));
  EXPECT_EQ(tcp.ptz->transport, hw::PtzTransport::tcp);
  EXPECT_EQ(tcp.ptz->net_port, 5678);
  EXPECT_EQ(tcp.ptz->ip.retransmit_timeout, std::chrono::milliseconds(50));
  EXPECT_EQ(tcp.ptz->ip.max_retransmits, 5U);
  EXPECT_EQ(tcp.ptz->ip.connect_timeout, std::chrono::milliseconds(800));
  const auto serial = devices_config_from_json(json::parse(R"({"ptz": {"port": "/dev/ttyS3", "host": null}})"));
  EXPECT_EQ(serial.ptz->transport, hw::PtzTransport::serial);
  EXPECT_EQ(serial.ptz->port, "/dev/ttyS3");
  // The simulator needs no host: it serves on a loopback port of its own.
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"driver": "sim", "transport": "udp"}})")), "");
}

TEST(DeviceConfig, PtzNetworkErrorsNameTheKey) {
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "udp"}})")), "devices.ptz.host");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "ip", "host": "a"}})")), "devices.ptz.transport");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"host": "a"}})")), "devices.ptz.host");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "udp", "host": "a", "port": "52381"}})")), "devices.ptz.port");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "tcp", "host": "a", "port": 70000}})")), "devices.ptz.port");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"port": 52381}})")), "devices.ptz.port");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "udp", "host": "a", "baud": 9600}})")), "devices.ptz.baud");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "udp", "host": "a", "address": 2}})")), "devices.ptz.address");
  EXPECT_EQ(error_key(json::parse(R"({"ptz": {"transport": "udp", "host": "a", "retransmit_ms": 300}})")),
            "devices.ptz.retransmit_ms");  // 4 × 300 ms outlasts the 1 s reply deadline
}

TEST(DeviceConfig, SchemaDefaultsMatchTheCodeDefaults) {
  std::ifstream in(std::string(MINDER_SOURCE_DIR) + "/server/config/schema/devices.json");
  ASSERT_TRUE(in);
  const json schema = json::parse(in);
  // A section built from every schema default equals the one built from nothing.
  json section;
  for (const auto& [device, s] : schema["properties"].items()) {
    json d = json::object();
    for (const auto& [key, leaf] : s["properties"].items()) {
      ASSERT_TRUE(leaf.contains("default")) << device << "." << key;
      ASSERT_TRUE(leaf.contains("description")) << device << "." << key;
      d[key] = leaf["default"];
    }
    section[device] = d;
  }
  const auto from_schema = devices_config_from_json(section);
  const hw::DevicesConfig defaults;
  const hw::PtzConfig ptz;
  const hw::LaserConfig laser;
  const hw::MotorsConfig motors;
  const hw::SonarConfig sonar;
  EXPECT_EQ(from_schema.ptz->port, ptz.port);
  EXPECT_EQ(from_schema.ptz->transport, ptz.transport);
  EXPECT_EQ(from_schema.ptz->net_port, ptz.net_port);
  EXPECT_EQ(from_schema.ptz->ip.retransmit_timeout, ptz.ip.retransmit_timeout);
  EXPECT_EQ(from_schema.ptz->ip.max_retransmits, ptz.ip.max_retransmits);
  EXPECT_EQ(from_schema.ptz->visca.reply_timeout, ptz.visca.reply_timeout);
  EXPECT_EQ(from_schema.ptz->visca.poll_period, ptz.visca.poll_period);
  EXPECT_EQ(from_schema.laser->baud, laser.baud);
  EXPECT_EQ(from_schema.laser->scip2.scan_timeout, laser.scip2.scan_timeout);
  EXPECT_EQ(from_schema.laser->scip2.poll_period, laser.scip2.poll_period);
  EXPECT_EQ(from_schema.laser->lms200.resolution_centideg, laser.lms200.resolution_centideg);
  EXPECT_EQ(from_schema.motors->motors.watchdog, motors.motors.watchdog);
  EXPECT_EQ(from_schema.motors->motors.right.reversed, motors.motors.right.reversed);
  EXPECT_DOUBLE_EQ(from_schema.motors->motors.max_acceleration, motors.motors.max_acceleration);
  EXPECT_NEAR(from_schema.motors->motors.minissc_us_per_step, motors.motors.minissc_us_per_step, 1e-3);
  EXPECT_EQ(from_schema.motors->motors.refresh_period, motors.motors.refresh_period);
  EXPECT_DOUBLE_EQ(from_schema.sonar->rflex.counts_per_m, sonar.rflex.counts_per_m);
  EXPECT_DOUBLE_EQ(from_schema.sonar->rflex.geometry.beam_half_width_deg, sonar.rflex.geometry.beam_half_width_deg);
  EXPECT_EQ(from_schema.sonar->rflex.report_timeout, sonar.rflex.report_timeout);
  EXPECT_EQ(from_schema.link.backoff_max, defaults.link.backoff_max);
  EXPECT_EQ(from_schema.link.stop_flush_timeout, defaults.link.stop_flush_timeout);
}

TEST(DeviceJson, SnapshotsOfARunningSimulatedRobot) {
  auto config = devices_config_from_json(json::parse(R"({
    "ptz": {"driver": "sim", "poll_period_ms": 20}, "laser": {"driver": "sim"},
    "motors": {"driver": "sim"}, "sonar": {"driver": "sim"}})"));
  test::IoThread io;
  hw::Devices devices(std::move(config));
  devices.start(io.executor());
  devices.set_target_bearing(0.0);
  ASSERT_TRUE(test::eventually([&] {
    const auto j = devices_to_json(devices);
    bool all = j["devices"].size() == 4;
    for (const auto& d : j["devices"]) all = all && d["status"] == "connected";
    const auto laser = device_to_json(devices, "laser");
    const auto ptz = device_to_json(devices, "ptz");
    return all && !(*laser)["laser"]["target_distance_m"].is_null() && !(*ptz)["ptz"]["pan_deg"].is_null() &&
           !(*device_to_json(devices, "sonar"))["sonar"].is_null();
  }));
  const auto list = devices_to_json(devices);
  EXPECT_EQ(list["devices"][0]["name"], "ptz");
  EXPECT_EQ(list["devices"][0]["driver"], "visca");
  EXPECT_TRUE(list["devices"][0]["counters"]["messages_in"].get<int>() > 0);
  EXPECT_EQ(list["safety"]["safe_stops"], 0);

  const auto laser = *device_to_json(devices, "laser");
  EXPECT_NEAR(laser["laser"]["target_distance_m"].get<double>(), 3.0, 1e-3);
  EXPECT_EQ(laser["laser"]["last_scan"]["count"], 682);
  EXPECT_EQ(laser["link"]["status"], "connected");

  devices.set_wheels(0.5, 0.5);
  ASSERT_TRUE(test::eventually([&] { return (*device_to_json(devices, "motors"))["motors"]["left"] == 0.5; }));
  const auto motors = *device_to_json(devices, "motors");
  EXPECT_DOUBLE_EQ(motors["motors"]["left_pulse_us"].get<double>(), 1600.0);
  EXPECT_DOUBLE_EQ(motors["motors"]["right_pulse_us"].get<double>(), 1400.0);

  const auto sonar = *device_to_json(devices, "sonar");
  EXPECT_EQ(sonar["sonar"]["sectors"].size(), 32U);
  EXPECT_DOUBLE_EQ(sonar["sonar"]["sectors"][1]["bearing_deg"].get<double>(), 11.25);

  EXPECT_FALSE(device_to_json(devices, "camera"));
  devices.stop();
  EXPECT_EQ(devices_to_json(devices)["safety"]["last_reason"], "shutdown");
  EXPECT_EQ(devices_to_json(devices)["safety"]["stops_by_reason"]["shutdown"], 1);
}

}  // namespace
}  // namespace minder::server
