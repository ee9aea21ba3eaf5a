// The scripts in api/examples/ against a real minderd process on 127.0.0.1 with a token: the
// Python example enrols a person from photos, makes them the master and prints identity events
// from the stream; the curl script does the REST part. The photos are drawn faces
// (core/source/drawn_face.hpp); the synthetic source shows drawn faces the Haar cascade finds.
#include "support/child_process.hpp"
#include "support/http_client.hpp"
#include "support/project_binaries.hpp"

#include <minder/core/source/drawn_face.hpp>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace {

using minder::test::ChildProcess;
using minder::test::HttpClient;
using nlohmann::json;
namespace fs = std::filesystem;
namespace http = boost::beast::http;
using namespace std::chrono_literals;

const std::string kToken = "example-token-1";

// Photos of one drawn person: sizes, places, backgrounds and formats vary.
std::vector<std::string> draw_photos(const fs::path& dir, const std::string& who, cv::Scalar tone) {
  std::vector<std::string> out;
  for (int i = 0; i < 6; ++i) {
    cv::Mat img(360, 480, CV_8UC3, cv::Scalar(60 + 15 * i, 110, 80 + 10 * i));
    minder::core::draw_face(img, cv::Point(200 + 15 * i, 170 + 5 * i), 100 + 8 * i, tone);
    const fs::path file = dir / (who + std::to_string(i) + (i % 2 ? ".png" : ".jpg"));
    EXPECT_TRUE(cv::imwrite(file.string(), img));
    out.push_back(file.string());
  }
  return out;
}

class ExamplesAgainstMinderd : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("minder-examples-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "config.json") << json{{"api", {{"token", kToken}}},
                                                {"detector", {{"method", "haar"}}},
                                                {"attention", {{"enabled", false}}},
                                                {"log_level", "info"}}
                                               .dump();
    server_ = std::make_unique<ChildProcess>(std::vector<std::string>{
        minder::test::kMinderd, "--listen", "127.0.0.1:0", "--config", (dir_ / "config.json").string(),
        "--data-dir", dir_.string(), "--source", "synthetic?width=640&height=480&fps=30"});
    ASSERT_TRUE(server_->wait_for_stderr("listening on http://", 30s)) << server_->err();
    std::smatch m;
    const std::string err = server_->err();
    ASSERT_TRUE(std::regex_search(err, m, std::regex(R"(listening on http://127\.0\.0\.1:(\d+))")));
    port_ = static_cast<unsigned short>(std::stoi(m[1].str()));
    url_ = "http://127.0.0.1:" + std::to_string(port_);
  }
  void TearDown() override {
    if (server_) {
      server_->signal(SIGTERM);
      EXPECT_EQ(server_->wait(10s), 0) << server_->err();
    }
    fs::remove_all(dir_);
  }
  json get(const std::string& target) {
    return HttpClient(port_).get(target, {{"Authorization", "Bearer " + kToken}}).json();
  }

  fs::path dir_;
  std::unique_ptr<ChildProcess> server_;
  unsigned short port_ = 0;
  std::string url_;
};

TEST_F(ExamplesAgainstMinderd, PythonScriptEnrolsSetsTheMasterAndPrintsIdentityEvents) {
  // Recognition needs two people: someone else is in the gallery already (through the curl script).
  const auto bob = draw_photos(dir_, "bob", cv::Scalar(90, 120, 170));
  std::vector<std::string> sh = {"/bin/sh", std::string(MINDER_SOURCE_DIR) + "/api/examples/enrol.sh", url_, "Bob"};
  sh.insert(sh.end(), bob.begin(), bob.begin() + 3);
  // The curl script reads the token from the environment.
  ::setenv("MINDER_TOKEN", kToken.c_str(), 1);
  ChildProcess rest(sh);
  const auto rest_status = rest.wait(60s);
  ::unsetenv("MINDER_TOKEN");
  ASSERT_EQ(rest_status, 0) << rest.out() << rest.err();
  EXPECT_NE(rest.out().find("\"status\":\"ok\""), std::string::npos) << rest.out();
  // The script prints PUT /api/v1/master's answer: the master is the person just enrolled.
  const auto master_line = rest.out().find("master: {");
  ASSERT_NE(master_line, std::string::npos) << rest.out();
  const auto put_master = json::parse(rest.out().substr(master_line + 8, rest.out().find('\n', master_line) - master_line - 8));
  EXPECT_EQ(put_master["person"]["role"], "master") << rest.out();

  const auto ada = draw_photos(dir_, "ada", cv::Scalar(120, 150, 200));
  std::vector<std::string> py = {"/usr/bin/python3", std::string(MINDER_SOURCE_DIR) + "/api/examples/enrol_and_watch.py",
                                 "--url", url_, "--token", kToken, "--name", "Ada", "--seconds", "30", "--events", "3"};
  py.insert(py.end(), ada.begin(), ada.end());
  ChildProcess script(py);
  ASSERT_EQ(script.wait(90s), 0) << script.out() << script.err();

  // Three events, one JSON object a line, each with its frame's seq and t.
  std::istringstream lines(script.out());
  std::string line;
  int events = 0;
  while (std::getline(lines, line)) {
    const json e = json::parse(line);
    EXPECT_TRUE(e["type"] == "identity" || e["type"] == "attention" || e["type"] == "event") << line;
    EXPECT_TRUE(e["seq"].is_number_integer() && e["t"].is_number()) << line;
    ++events;
  }
  EXPECT_EQ(events, 3) << script.out() << script.err();

  const json people = get("/api/v1/people")["people"];
  ASSERT_EQ(people.size(), 2u);
  const json master = get("/api/v1/master");
  EXPECT_EQ(master["person"]["name"], "Ada");
  EXPECT_EQ(master["person"]["samples"], 6);
  EXPECT_EQ(master["person"]["role"], "master");
}

TEST_F(ExamplesAgainstMinderd, ScriptsStopWithTheServersErrorAndChangeNothing) {
  // Without the token the curl script is refused at the first write.
  const auto photos = draw_photos(dir_, "eve", cv::Scalar(120, 150, 200));
  ChildProcess rest({"/bin/sh", std::string(MINDER_SOURCE_DIR) + "/api/examples/enrol.sh", url_, "Eve", photos[0]});
  EXPECT_EQ(rest.wait(60s), 1);
  EXPECT_NE((rest.out() + rest.err()).find("unauthorized"), std::string::npos) << rest.out() << rest.err();

  // A file that is no image: the Python script stops with the 422 and its message.
  std::ofstream(dir_ / "notes.jpg") << "not a photo";
  ChildProcess py({"/usr/bin/python3", std::string(MINDER_SOURCE_DIR) + "/api/examples/enrol_and_watch.py", "--url", url_, "--token",
                   kToken, "--name", "Eve", "--seconds", "1", (dir_ / "notes.jpg").string()});
  EXPECT_EQ(py.wait(60s), 1);
  EXPECT_NE(py.err().find("422 not_an_image"), std::string::npos) << py.err();
  const json people = get("/api/v1/people")["people"];
  ASSERT_EQ(people.size(), 1u);  // the person was created before the photo was refused
  EXPECT_EQ(people[0]["samples"], 0);
  EXPECT_TRUE(get("/api/v1/master")["person"].is_null());
}

}  // namespace
