// `minder-eval load --config JSON|FILE`: the profile reaches the server it measures (the
// effective config it reports, read back over GET /api/v1/config), the explicit flags win over
// it, and a bad profile is refused with exit 2 and the reason, before anything is measured.
// Runs the real minder-eval binary against the real minderd (a short run: 1 client, 0.3 s per
// phase, no REST poller or uploads); the run's own targets are not this test's subject, so both
// "met" (exit 0) and "not met" (exit 3, the JSON still printed) are accepted.
#include "support/child_process.hpp"
#include "support/project_binaries.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace {

using minder::test::ChildProcess;
using nlohmann::json;

using minder::test::kMinderEval;

// Eye alignment off in every profile below: it would load dlib's 100 MB landmark model, seconds
// that say nothing about --config.
constexpr const char* kNoAlignment = R"("recognition":{"normalize":{"align_eyes":false}})";

std::vector<std::string> load_args(std::vector<std::string> extra) {
  std::vector<std::string> argv{kMinderEval, "load", "--clients", "1", "--duration", "0.3", "--warmup", "0.2",
                                "--slow-ms", "0", "--rest-rate", "0", "--uploads-per-s", "0", "--source", "synthetic?width=320&height=240&fps=15"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

json run_ok(std::vector<std::string> extra) {
  ChildProcess p(load_args(std::move(extra)));
  const auto status = p.wait(std::chrono::seconds(120));
  EXPECT_TRUE(status == 0 || status == 3) << (status ? *status : -1) << ": " << p.err();
  return json::parse(p.out(), nullptr, false);
}

}  // namespace

TEST(EvalLoadConfig, AFileProfileIsWhatTheServerRuns) {
  const auto file = std::filesystem::temp_directory_path() / ("minder-load-profile-" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << R"({"detector":{"method":"skin"},"tracker":{"working_width":160,"full_detect_slices":3},)"
                      << kNoAlignment << "}";
  const json out = run_ok({"--config", file.string()});
  std::filesystem::remove(file);
  ASSERT_TRUE(out.is_object());
  EXPECT_EQ(out["config"]["detector"]["method"], "skin");
  EXPECT_EQ(out["config"]["tracker"]["working_width"], 160);
  EXPECT_EQ(out["config"]["tracker"]["full_detect_slices"], 3);
  EXPECT_EQ(out["config"]["attention"]["enabled"], false);  // the command's default, not overridden
  EXPECT_GT(out["processing_fps_alone"].get<double>(), 0.0);
}

TEST(EvalLoadConfig, InlineJsonWithFlagsOverIt) {
  const json out = run_ok({"--config", std::string(R"({"detector":{"method":"skin"},"tracker":{"working_width":200},)") +
                                           kNoAlignment + "}",
                           "--detector", "haar"});
  ASSERT_TRUE(out.is_object());
  EXPECT_EQ(out["config"]["detector"]["method"], "haar");         // --detector wins
  EXPECT_EQ(out["config"]["tracker"]["working_width"], 200);      // from --config
  EXPECT_EQ(out["config"]["recognition"]["normalize"]["align_eyes"], false);
  EXPECT_EQ(out["config"]["source"]["spec"], "synthetic?width=320&height=240&fps=15");
}

TEST(EvalLoadConfig, ABadProfileIsRefusedWithItsReason) {
  for (const auto& [config, reason] : std::vector<std::pair<std::string, std::string>>{
           {"{not json", "not valid JSON"},
           {"/nonexistent/profile.json", "cannot read"},
           {R"({"tracker":{"working_width":-5}})", "working_width"}}) {
    ChildProcess p(load_args({"--config", config}));
    EXPECT_EQ(p.wait(std::chrono::seconds(60)), 2) << config << ": " << p.err();
    EXPECT_NE(p.err().find(reason), std::string::npos) << p.err();
    EXPECT_TRUE(p.out().empty()) << p.out();
  }
}
