// The real minderd executable: exit codes and messages for bad start-up input, and a run that
// serves, then shuts down cleanly on SIGTERM.
#include "support/child_process.hpp"
#include "support/http_client.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace {

using minder::test::ChildProcess;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

using minder::test::kMinderd;

fs::path temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("minderd-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(MinderdProcess, VersionAndHelp) {
  ChildProcess v({kMinderd, "--version"});
  EXPECT_EQ(v.wait(10s), 0);
  EXPECT_NE(v.out().find(MINDER_VERSION), std::string::npos);
  ChildProcess h({kMinderd, "--help"});
  EXPECT_EQ(h.wait(10s), 0);
  EXPECT_NE(h.out().find("--listen"), std::string::npos);
}

TEST(MinderdProcess, BadConfigExitsWithCode2AndOneLineNamingTheKey) {
  const auto dir = temp_dir("badcfg");
  std::ofstream(dir / "bad.json") << R"({"api": {"lisen": "127.0.0.1:1"}})";
  ChildProcess p({kMinderd, "--config", (dir / "bad.json").string(), "--data-dir", dir.string()});
  EXPECT_EQ(p.wait(10s), 2);
  EXPECT_NE(p.err().find("api.lisen"), std::string::npos) << p.err();
  EXPECT_EQ(std::count(p.err().begin(), p.err().end(), '\n'), 1) << p.err();

  ChildProcess flag({kMinderd, "--colour", "red"});
  EXPECT_EQ(flag.wait(10s), 2);
  EXPECT_NE(flag.err().find("--colour"), std::string::npos);

  ChildProcess source({kMinderd, "--source", "webcam:0", "--data-dir", dir.string()});
  EXPECT_EQ(source.wait(10s), 2);
  EXPECT_NE(source.err().find("source.spec"), std::string::npos) << source.err();
  fs::remove_all(dir);
}

TEST(MinderdProcess, RefusesANonLoopbackAddressWithoutAToken) {
  const auto dir = temp_dir("open");
  ChildProcess p({kMinderd, "--listen", "0.0.0.0:0", "--data-dir", dir.string()});
  EXPECT_EQ(p.wait(10s), 2);
  EXPECT_NE(p.err().find("api.listen"), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("token"), std::string::npos) << p.err();
  fs::remove_all(dir);
}

TEST(MinderdProcess, ServesAndStopsCleanlyOnSigterm) {
  const auto dir = temp_dir("run");
  ChildProcess p({kMinderd, "--listen", "127.0.0.1:0", "--data-dir", dir.string(), "--source",
                  "synthetic?width=160&height=120"});
  ASSERT_TRUE(p.wait_for_stderr("listening on http://", 20s)) << p.err();
  std::smatch m;
  const std::string err = p.err();
  ASSERT_TRUE(std::regex_search(err, m, std::regex(R"(listening on http://127\.0\.0\.1:(\d+))")));
  const auto port = static_cast<unsigned short>(std::stoi(m[1].str()));
  minder::test::HttpClient c(port);
  EXPECT_EQ(c.get("/api/v1/health").json()["status"], "ok");
  minder::test::WsClient ws(port);
  EXPECT_EQ(ws.read().json()["type"], "hello");

  const auto t0 = std::chrono::steady_clock::now();
  p.signal(SIGTERM);
  EXPECT_EQ(p.wait(10s), 0) << p.err();
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "shutdown took " << ms << " ms\n";
  EXPECT_NE(p.err().find("stopped"), std::string::npos) << p.err();
  fs::remove_all(dir);
}

}  // namespace
