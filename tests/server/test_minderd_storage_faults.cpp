// The real minderd on a data directory that fills up (a small tmpfs) or turns read-only (a
// read-only bind mount over it): every write the directory refuses is answered 507
// insufficient_storage or 503 storage_unavailable with a JSON error naming the problem, nothing
// acknowledged is lost or half-written, the simulated robot keeps perceiving and its devices stay
// connected, and once there is room again writes succeed. Skipped where the machine does not
// permit mounts.
#include "support/http_client.hpp"
#include "support/minderd_process.hpp"
#include "support/people_client.hpp"
#include "support/private_mount.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::MinderdProcess;
using nlohmann::json;
namespace fs = std::filesystem;
namespace http = boost::beast::http;
using namespace std::chrono_literals;

#define MINDER_SKIP_IF(why)            \
  do {                                 \
    if (const auto w = (why)) GTEST_SKIP() << *w; \
  } while (false)

// Unmounts everything the test mounted on `data` and removes `dir` (the mounts would die with
// the test's namespace anyway; the directories would not). Declared before the server, so it
// runs after the server is gone.
struct MountCleanup {
  fs::path dir, data;
  ~MountCleanup() {
    while (::umount2(data.c_str(), MNT_DETACH) == 0) {
    }
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

fs::path fresh_dir(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("minderd-storage-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::uint64_t processed(HttpClient& c) { return c.get("/api/v1/status").json()["frames"]["processed"]; }

// Perception goes on (frames keep being processed), control stays in its mode, every device
// link is connected, and no safe stop was made.
void expect_robot_keeps_going(HttpClient& c) {
  const auto stops = c.get("/api/v1/devices").json()["safety"]["safe_stops"].get<std::uint64_t>();
  const auto before = processed(c);
  const auto end = std::chrono::steady_clock::now() + 60s;
  while (processed(c) < before + 10 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(20ms);
  EXPECT_GE(processed(c), before + 10) << "perception stopped";
  EXPECT_EQ(c.get("/api/v1/control").json()["mode"], "auto");
  const auto devices = c.get("/api/v1/devices").json()["devices"];
  EXPECT_FALSE(devices.empty());
  for (const auto& d : devices) EXPECT_EQ(d["status"], "connected") << d.dump();
  EXPECT_EQ(c.get("/api/v1/devices").json()["safety"]["safe_stops"], stops);
}

void expect_storage_error(const minder::test::HttpResult& r, unsigned status, const std::string& code,
                          const std::string& says) {
  EXPECT_EQ(r.status, status) << r.body;
  ASSERT_EQ(r.headers.count("Content-Type"), 1u);
  EXPECT_NE(r.headers.at("Content-Type").find("application/json"), std::string::npos);
  const auto error = json::parse(r.body)["error"];
  EXPECT_EQ(error["code"], code) << r.body;
  EXPECT_NE(error["message"].get<std::string>().find(says), std::string::npos) << r.body;
}

int quality_on_disk(const fs::path& data) {
  std::ifstream in(data / "config.json");
  return json::parse(in)["stream"]["jpeg_quality"];
}

// Waits until every device link is connected (the simulated rig starts behind ptys).
bool devices_connected(HttpClient& c) {
  const auto end = std::chrono::steady_clock::now() + 30s;
  while (std::chrono::steady_clock::now() < end) {
    const auto devices = c.get("/api/v1/devices").json()["devices"];
    bool all = !devices.empty();
    for (const auto& d : devices) all = all && d["status"] == "connected";
    if (all) return true;
    std::this_thread::sleep_for(50ms);
  }
  return false;
}

// A 16 MiB tmpfs as the data directory, in this test's own mount namespace.
class MinderdStorageFaults : public ::testing::Test {
 protected:
  void SetUp() override {
    MINDER_SKIP_IF(minder::test::enter_private_mount_namespace());
    dir_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    cleanup_.emplace(MountCleanup{dir_, dir_ / "data"});
    MINDER_SKIP_IF(minder::test::mount_small_tmpfs(dir_ / "data", 16u << 20));
  }
  fs::path dir_;
  std::optional<MountCleanup> cleanup_;  // after the test body's server is gone
};

TEST_F(MinderdStorageFaults, AFullDiskIsAnswered507AndLosesNothing) {
  const auto data = dir_ / "data";
  std::vector<std::string> acked;
  {
    MinderdProcess m(data, {"--source", "sim"});
    ASSERT_TRUE(m.started()) << m.err();
    HttpClient c(m.port());
    ASSERT_TRUE(devices_connected(c)) << c.get("/api/v1/devices").body;
    minder::test::create_person(c, "before");
    acked.push_back("before");
    ASSERT_EQ(c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", 70}}}}).status, 200u);

    ASSERT_GT(minder::test::fill_file_system(data / "filler"), 0u);
    expect_storage_error(c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", 71}}}}), 507, "insufficient_storage",
                         "full");
    EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 70) << "a refused patch changed the config";
    EXPECT_EQ(quality_on_disk(data), 70);
    EXPECT_FALSE(fs::exists(data / "config.json.tmp"));

    // The gallery fails once SQLite's log needs a page it cannot get; what it acknowledged stays.
    std::optional<minder::test::HttpResult> refused;
    for (int i = 0; i < 200 && !refused; ++i) {
      const std::string name = "full-" + std::to_string(i);
      auto r = c.request(http::verb::post, "/api/v1/people", json{{"name", name}}.dump());
      if (r.status == 201) acked.push_back(name);
      else refused = std::move(r);
    }
    ASSERT_TRUE(refused) << "200 people fitted on a full disk";
    expect_storage_error(*refused, 507, "insufficient_storage", "full");
    expect_robot_keeps_going(c);

    fs::remove(data / "filler");  // room again: writes succeed
    EXPECT_EQ(c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", 71}}}}).status, 200u);
    minder::test::create_person(c, "after");
    acked.push_back("after");
    ASSERT_TRUE(m.kill9());
  }
  MinderdProcess again(data, {"--source", "sim"});
  ASSERT_TRUE(again.started()) << again.err();
  HttpClient c(again.port());
  const auto names = minder::test::person_names(c);
  for (const auto& name : acked) EXPECT_TRUE(names.count(name)) << name << " was acknowledged and is lost";
  EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 71);
}

TEST_F(MinderdStorageFaults, AReadOnlyDataDirectoryIsAnswered503) {
  const auto data = dir_ / "data";
  MinderdProcess m(data, {"--source", "sim"});
  ASSERT_TRUE(m.started()) << m.err();
  HttpClient c(m.port());
  ASSERT_TRUE(devices_connected(c)) << c.get("/api/v1/devices").body;
  ASSERT_EQ(c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", 70}}}}).status, 200u);

  MINDER_SKIP_IF(minder::test::bind_read_only(data));
  expect_storage_error(c.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", 71}}}}), 503, "storage_unavailable",
                       "cannot be written");
  EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], 70);
  EXPECT_EQ(quality_on_disk(data), 70);
  expect_robot_keeps_going(c);
}

}  // namespace
