// kill -9 of the real minderd at random points while it writes: config patches, deletions of
// people, enrolments with their retraining, and a recording. After a restart on the same data
// directory nothing that was answered 2xx is lost, nothing is half-written (the server starts on
// what it left, the config file parses), and a recording reads up to its last complete frame.
//
// The kill point is chosen by events (after a random number of acknowledged requests or recorded
// frames) plus a random delay of a few milliseconds, so it lands inside the work; the seed is
// printed so a failure can be replayed.
#include "support/http_client.hpp"
#include "support/minderd_process.hpp"
#include "support/people_client.hpp"

#include <minder/server/replay/recording.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <random>
#include <set>
#include <thread>

namespace {

using minder::test::HttpClient;
using minder::test::MinderdProcess;
using nlohmann::json;
namespace fs = std::filesystem;
namespace http = boost::beast::http;
using namespace std::chrono_literals;

fs::path fresh_dir(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("minderd-crash-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::mt19937 seeded_rng() {
  const auto seed = std::random_device{}();
  std::cout << "kill-point seed " << seed << "\n";
  ::testing::Test::RecordProperty("kill_point_seed", std::to_string(seed));
  return std::mt19937(seed);
}

int uniform(std::mt19937& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// Runs step(i) for i = 0, 1, … (at most `limit`) on a worker thread until a step throws, as it
// does once the server is gone. acked() counts the steps that returned: each one's requests were
// all answered 2xx (a step that got another answer from a live server records it in failure()).
class Workload {
 public:
  Workload(int limit, std::function<void(int)> step)
      : thread_([this, limit, step = std::move(step)] {
          for (int i = 0; i < limit; ++i) {
            try {
              step(i);
            } catch (const std::logic_error& e) {  // a wrong answer, not a dead server
              std::lock_guard lock(mu_);
              failure_ = e.what();
              return;
            } catch (const std::exception&) {
              return;
            }
            acked_.store(i + 1);
          }
        }) {}
  ~Workload() { join(); }
  void join() {
    if (thread_.joinable()) thread_.join();
  }
  // Waits (up to a minute) until `n` steps were acknowledged.
  bool wait_acked(int n) {
    const auto end = std::chrono::steady_clock::now() + 60s;
    while (acked_.load() < n && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(1ms);
    return acked_.load() >= n;
  }
  [[nodiscard]] int acked() const { return acked_.load(); }
  [[nodiscard]] std::string failure() {
    std::lock_guard lock(mu_);
    return failure_;
  }

 private:
  std::atomic<int> acked_{0};
  std::mutex mu_;
  std::string failure_;
  std::thread thread_;
};

void require_2xx(const minder::test::HttpResult& r, const std::string& what) {
  if (r.status < 200 || r.status >= 300)
    throw std::logic_error(what + ": " + std::to_string(r.status) + " " + r.body);
}

// Kills the server once `workload` acknowledged `after` steps and a further `delay_ms` passed.
void kill_during(MinderdProcess& m, Workload& w, int after, int delay_ms) {
  ASSERT_TRUE(w.wait_acked(after)) << w.failure() << m.err();
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ASSERT_TRUE(m.kill9());
  w.join();
  EXPECT_EQ(w.failure(), "");
}

int quality_of(int n) { return 10 + n % 80; }

// "r<round>-<i>", built by appending (GCC 12 warns falsely on "literal" + std::string here).
std::string person_name(char prefix, int round, int i) {
  std::string name(1, prefix);
  name += std::to_string(round);
  name += '-';
  name += std::to_string(i);
  return name;
}

TEST(MinderdCrash, AcknowledgedConfigPatchesSurviveKill9) {
  auto rng = seeded_rng();
  const auto dir = fresh_dir("config");
  int base = 0;             // the sequence number of the round's first patch
  int last_acked = -1, in_flight = -1;
  for (int round = 0; round < 3; ++round) {
    MinderdProcess m(dir);
    ASSERT_TRUE(m.started()) << m.err();
    HttpClient c(m.port());
    if (last_acked >= 0) {
      // The file the killed server left parses, and holds the last acknowledged patch or the one
      // in flight when it died.
      std::ifstream in(dir / "config.json");
      const json file = json::parse(in);
      const int q = file["stream"]["jpeg_quality"];
      EXPECT_TRUE(q == quality_of(last_acked) || q == quality_of(in_flight)) << q << " round " << round;
      EXPECT_EQ(c.get("/api/v1/config").json()["stream"]["jpeg_quality"], q);
    }
    const int port = m.port();
    Workload w(10000, [port, base](int i) {
      HttpClient patcher(static_cast<unsigned short>(port));
      require_2xx(patcher.patch_json("/api/v1/config", {{"stream", {{"jpeg_quality", quality_of(base + i)}}}}), "PATCH");
    });
    kill_during(m, w, uniform(rng, 1, 40), uniform(rng, 0, 15));
    ASSERT_GE(w.acked(), 1);
    last_acked = base + w.acked() - 1;
    in_flight = base + w.acked();
    base = in_flight + 1;  // distinct values in the next round
  }
  fs::remove_all(dir);
}

TEST(MinderdCrash, AcknowledgedDeletionsSurviveKill9AndTheRestStays) {
  auto rng = seeded_rng();
  const auto dir = fresh_dir("delete");
  constexpr int kPeople = 16;
  std::set<std::string> expected_present;
  for (int round = 0; round < 3; ++round) {
    MinderdProcess m(dir);
    ASSERT_TRUE(m.started()) << m.err();
    HttpClient c(m.port());
    const auto present = minder::test::person_names(c);
    for (const auto& name : expected_present) EXPECT_TRUE(present.count(name)) << name << " was lost";
    std::vector<std::int64_t> ids;
    for (int i = 0; i < kPeople; ++i)
      ids.push_back(minder::test::create_person(c, person_name('r', round, i)));
    const int port = m.port();
    Workload w(kPeople, [port, &ids](int i) {
      HttpClient deleter(static_cast<unsigned short>(port));
      require_2xx(deleter.request(http::verb::delete_, "/api/v1/people/" + std::to_string(ids[static_cast<std::size_t>(i)])),
                  "DELETE");
    });
    kill_during(m, w, uniform(rng, 1, kPeople - 3), uniform(rng, 0, 10));
    const int acked = w.acked();
    MinderdProcess after(dir);
    ASSERT_TRUE(after.started()) << after.err();
    HttpClient a(after.port());
    const auto now = minder::test::person_names(a);
    for (int i = 0; i < kPeople; ++i) {
      const std::string name = person_name('r', round, i);
      if (i < acked) {
        EXPECT_FALSE(now.count(name)) << name << ": its deletion was acknowledged";
      } else if (i > acked) {  // i == acked was in flight: either
        EXPECT_TRUE(now.count(name)) << name << ": never deleted";
        expected_present.insert(name);
      }
    }
    ASSERT_TRUE(after.kill9());
  }
  fs::remove_all(dir);
}

TEST(MinderdCrash, AcknowledgedEnrolmentsSurviveKill9DuringRetraining) {
  auto rng = seeded_rng();
  const auto dir = fresh_dir("retrain");
  const std::string photo = minder::test::jpeg_with_faces(1);
  int enrolled = 0;  // acknowledged over all rounds: person and sample
  for (int round = 0; round < 3; ++round) {
    MinderdProcess m(dir);
    ASSERT_TRUE(m.started()) << m.err();
    HttpClient c(m.port());
    const auto people = c.get("/api/v1/people").json()["people"];
    int with_samples = 0;
    for (const auto& p : people) with_samples += p["samples"].get<int>() >= 1 ? 1 : 0;
    EXPECT_GE(with_samples, enrolled) << people.dump();
    // The start-up retraining on the gallery the killed server left runs to its end.
    const auto trained = [&] {
      return m.err().find("retrained on") != std::string::npos || m.err().find("no recogniser") != std::string::npos;
    };
    for (int i = 0; i < 300 && !trained(); ++i) (void)m.process().wait_for_stderr("recogni", 200ms);
    EXPECT_TRUE(trained()) << m.err();
    const int port = m.port();
    Workload w(40, [port, round, &photo](int i) {
      HttpClient enroller(static_cast<unsigned short>(port));
      const auto person = enroller.request(http::verb::post, "/api/v1/people",
                                           json{{"name", person_name('e', round, i)}}.dump());
      require_2xx(person, "POST person");
      const auto id = person.json()["id"].get<std::int64_t>();
      require_2xx(enroller.request(http::verb::post, "/api/v1/people/" + std::to_string(id) + "/samples", photo, "image/jpeg"),
                  "POST sample");
    });
    // Each sample starts a retraining; the kill lands during one of them or between.
    kill_during(m, w, uniform(rng, 1, 4), uniform(rng, 0, 200));
    enrolled = with_samples + w.acked();
  }
  fs::remove_all(dir);
}

std::size_t complete_lines(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(MinderdCrash, AKilledRecordingReadsUpToItsLastCompleteFrame) {
  auto rng = seeded_rng();
  const auto dir = fresh_dir("record");
  for (int round = 0; round < 3; ++round) {
    const auto rec = dir / ("session-" + std::to_string(round));
    // The simulated robot: every device on its simulator, so the serial links are recorded too.
    MinderdProcess m(dir / "data", {"--source", "sim", "--record", rec.string()});
    ASSERT_TRUE(m.started()) << m.err();
    const std::size_t target = static_cast<std::size_t>(uniform(rng, 3, 12));
    const auto end = std::chrono::steady_clock::now() + 60s;
    while (complete_lines(rec / "frames.jsonl") < target && std::chrono::steady_clock::now() < end)
      std::this_thread::sleep_for(2ms);
    ASSERT_GE(complete_lines(rec / "frames.jsonl"), target) << m.err();
    std::this_thread::sleep_for(std::chrono::milliseconds(uniform(rng, 0, 40)));
    ASSERT_TRUE(m.kill9());
    const std::size_t lines = complete_lines(rec / "frames.jsonl");

    const auto r = minder::server::open_recording(rec);
    EXPECT_FALSE(r.manifest["complete"].get<bool>());
    // Every frame whose index line was complete is there, and loads.
    EXPECT_EQ(r.frames.size(), lines);
    EXPECT_GE(r.frames.size(), target);
    for (const auto& f : r.frames) EXPECT_FALSE(minder::server::load_frame(f).empty()) << f.file;
    EXPECT_EQ(r.links.size(), r.manifest["links"].size());  // every link log listed reads
  }
  fs::remove_all(dir);
}

}  // namespace
