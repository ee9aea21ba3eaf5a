// The executables together: minderd configured with devices.ptz.transport udp drives the camera
// that `minder-devsim visca-ip` serves on a loopback port, over a slightly lossy network.
#include "support/child_process.hpp"
#include "support/hw_wait.hpp"
#include "support/http_client.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

namespace {

using minder::test::ChildProcess;
using minder::test::eventually;
using nlohmann::json;
namespace fs = std::filesystem;
namespace http = minder::test::http;
using namespace std::chrono_literals;

unsigned short port_in(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return 0;
  return static_cast<unsigned short>(std::stoi(m[1].str()));
}

TEST(MinderdViscaIp, DrivesTheDevsimCameraOverUdp) {
  ChildProcess camera({minder::test::kMinderDevsim, "visca-ip", "--drop-in", "0.05", "--drop-out",
                       "0.05", "--seed", "5", "--rate", "4"});
  ASSERT_TRUE(camera.wait_for_stdout("\n", 20s)) << camera.err();
  const auto camera_port = port_in(camera.out(), R"(visca-ip udp 127\.0\.0\.1 (\d+))");
  ASSERT_NE(camera_port, 0) << camera.out();

  const auto dir = fs::temp_directory_path() / ("minderd-visca-ip-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "ptz.json") << json{{"devices",
                                           {{"ptz",
                                             {{"transport", "udp"},
                                              {"host", "127.0.0.1"},
                                              {"port", camera_port},
                                              {"poll_period_ms", 50}}}}}}
                                         .dump();
  ChildProcess minderd({minder::test::kMinderd, "--listen", "127.0.0.1:0", "--data-dir",
                        dir.string(), "--config", (dir / "ptz.json").string(), "--source",
                        "synthetic?width=160&height=120"});
  ASSERT_TRUE(minderd.wait_for_stderr("listening on http://", 30s)) << minderd.err();
  const auto api_port = port_in(minderd.err(), R"(listening on http://127\.0\.0\.1:(\d+))");
  ASSERT_NE(api_port, 0) << minderd.err();

  minder::test::HttpClient c(api_port);
  const auto ptz = [&] { return c.get("/api/v1/devices/ptz").json(); };
  ASSERT_TRUE(eventually([&] { return ptz()["link"]["status"] == "connected"; }, 20s)) << ptz().dump();
  ASSERT_EQ(c.request(http::verb::post, "/api/v1/control/mode", json{{"mode", "manual"}}.dump()).status, 200u);
  ASSERT_EQ(c.request(http::verb::post, "/api/v1/control/ptz", json{{"pan_deg", -20.0}, {"tilt_deg", 0.0}}.dump()).status,
            200u);
  ASSERT_TRUE(eventually([&] {
    const auto p = ptz()["ptz"];  // null until the driver has a first position
    return p.is_object() && p["pan_deg"].is_number() && std::abs(p["pan_deg"].get<double>() + 20.0) < 0.2;
  }, 20s)) << ptz().dump();

  minderd.signal(SIGTERM);
  EXPECT_EQ(minderd.wait(15s), 0) << minderd.err();
  camera.signal(SIGTERM);
  EXPECT_EQ(camera.wait(10s), 0) << camera.err();
  fs::remove_all(dir);
}

}  // namespace
