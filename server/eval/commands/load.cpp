// `minder-eval load`: minderd under overload. Starts the minderd executable (beside this one, or
// --minderd) on 127.0.0.1 with a sample source (default: synthetic 640x480 at 30 fps, Haar
// detection), then in one run:
//   1. alone: measures the processing rate with no client for --alone seconds (default:
//      --duration, at most 60);
//   2. under load, for --duration seconds: --clients WebSocket clients subscribed to every topic
//      including frames at --frame-fps (default 30), of which a --slow-share read one message every --slow-ms; a
//      REST poller at --rest-rate requests/s (people, config, health, metrics); enrolment churn
//      at --uploads-per-s cycles/s (create a person, a multipart upload of two face photos,
//      delete a sample, delete the oldest person) with --photos (default: drawn faces), the
//      photos screened once before the measurement so that a refusal under load is an error, and
//      as many resident people as the churn keeps enrolled before the alone phase, so that both
//      phases run recognition on a trained gallery.
//
// Figures: processing fps alone and under load (GET /api/v1/status frame counters);
// frame->message and publish->message p50/p99 over the loaded phase (the server's histograms
// read from GET /metrics, interpolated inside their buckets); the server's RSS sampled every
// second (start, end, max, and the least-squares slope in MB/min after the first quarter of the
// loaded phase, when clients are connected and the gallery has reached its bounded size); errors
// by kind; the server's drop counters over the loaded phase; the machine's load average.
//
// Targets (the "targets" list; exit 3 after printing when one is not met, so a run is a check):
// fps under load >= (1 - --fps-tolerance) x alone; RSS slope <= --rss-slope-max; no error of any
// kind; every client subscribed; the REST rate reached (>= 95 %); uploads made when asked for;
// minderd exits 0 on SIGTERM afterwards. Slow readers the server closes (its idle timeout) are the
// slow-reader policy, counted and reconnected, not errors; a fast reader's lost connection is one.
//
// --config JSON|FILE (as `pipeline --config`) is merged over this command's defaults (source,
// detector, attention); --source, --detector and --attention win over it. The per-address rate
// limit is off: every client here shares one loopback address.
#include <minder/eval/command.hpp>
#include <minder/eval/config_argument.hpp>
#include <minder/eval/load/enrolment_churn.hpp>
#include <minder/eval/load/http_call.hpp>
#include <minder/eval/load/minderd_child.hpp>
#include <minder/eval/load/rest_poller.hpp>
#include <minder/eval/load/stream_client.hpp>
#include <minder/eval/load/trend.hpp>

#include <minder/server/metrics.hpp>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace {

namespace http = boost::beast::http;
using tcp = boost::asio::ip::tcp;
using nlohmann::json;
using minder::eval::UsageError;
namespace load = minder::eval::load;

struct Window {
  std::uint64_t processed = 0;
  std::chrono::steady_clock::time_point at;
};

json get_json(tcp::endpoint ep, const std::string& target) {
  const auto a = load::http_call(ep, http::verb::get, target);
  if (a.status != 200) throw std::runtime_error("GET " + target + " answered " + std::to_string(a.status));
  return json::parse(a.body);
}

Window processed_now(tcp::endpoint ep) {
  return {get_json(ep, "/api/v1/status")["frames"]["processed"].get<std::uint64_t>(), std::chrono::steady_clock::now()};
}

double fps_between(const Window& a, const Window& b) {
  const double s = std::chrono::duration<double>(b.at - a.at).count();
  return s > 0 ? static_cast<double>(b.processed - a.processed) / s : 0;
}

// The value of an unlabelled sample `name` in a Prometheus text; 0 when absent.
double sample(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(name + " ", 0) == 0) return std::strtod(line.c_str() + name.size() + 1, nullptr);
  return 0;
}

double loadavg_1m() {
  std::ifstream in("/proc/loadavg");
  double l = 0;
  in >> l;
  return l;
}

// x rounded to `digits` decimals.
double round_to(double x, int digits) {
  const double scale = std::pow(10.0, digits);
  return std::round(x * scale) / scale;
}

json run(const minder::eval::Args& args) {
  const long long clients = args.integer_or("clients", 64);
  const double duration = args.number_or("duration", 10);
  const double warmup = args.number_or("warmup", 2);
  const double alone_s = args.number_or("alone", std::min(duration, 60.0));
  const double slow_share = args.number_or("slow-share", 0.25);
  const auto slow_ms = std::chrono::milliseconds(args.integer_or("slow-ms", 500));
  const double frame_fps = args.number_or("frame-fps", 30);
  const double rest_rate = args.number_or("rest-rate", 50);
  const double uploads_per_s = args.number_or("uploads-per-s", 1);
  const double fps_tolerance = args.number_or("fps-tolerance", 0.05);
  const double rss_slope_max = args.number_or("rss-slope-max", 1.0);
  if (clients < 0 || clients > 4000) throw UsageError("--clients must be 0 to 4000");
  if (duration <= 0 || alone_s <= 0) throw UsageError("--duration and --alone must be positive");
  if (slow_share < 0 || slow_share > 1) throw UsageError("--slow-share must be 0 to 1");
  if (frame_fps <= 0 || frame_fps > 30) throw UsageError("--frame-fps must be above 0 and at most 30");
  if (rest_rate < 0 || rest_rate > 1000) throw UsageError("--rest-rate must be 0 to 1000");
  if (uploads_per_s < 0 || uploads_per_s > 20) throw UsageError("--uploads-per-s must be 0 to 20");
  const long long slow_clients = slow_ms.count() > 0 ? std::llround(static_cast<double>(clients) * slow_share) : 0;
  const json user_config = minder::eval::config_argument(args.str_or("config", ""));
  const std::filesystem::path binary = args.has("minderd") ? std::filesystem::path(args.str("minderd")) : load::minderd_beside_self();

  const auto dir = std::filesystem::temp_directory_path() / ("minder-load-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "data");
  struct RemoveDir {
    std::filesystem::path p;
    ~RemoveDir() {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  } remove_dir{dir};
  // Layers, lowest first: this command's defaults, --config over them, then the flags given and
  // what the measurement needs.
  json config = {{"source", {{"spec", "synthetic?width=640&height=480&fps=30"}}},
                 {"detector", {{"method", "haar"}}},
                 {"attention", {{"enabled", false}}}};
  config.merge_patch(user_config);
  const json reported = config;  // its sections are echoed as the server applied them
  config.merge_patch({{"api", {{"max_connections", clients + 32}, {"rate_limit_per_s", 0}}}, {"stream", {{"max_frame_fps", 30}}}});
  if (args.has("source")) config["source"]["spec"] = args.str("source");
  if (args.has("detector")) config["detector"]["method"] = args.str("detector");
  if (args.has("attention")) config["attention"]["enabled"] = true;
  std::ofstream(dir / "config.json") << config.dump();
  std::optional<load::MinderdChild> child;
  try {
    child.emplace(binary, std::vector<std::string>{"--config", (dir / "config.json").string(), "--data-dir",
                                                   (dir / "data").string(), "--log-level", "info"},
                  dir);
  } catch (const load::ConfigRefused& e) {
    throw UsageError(std::string("config: ") + e.what());
  }
  const tcp::endpoint ep = child->endpoint();
  auto sleep_s = [](double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); };
  // The load generator yields the CPU to the server it measures (its clients stand in for other
  // machines): this thread and every thread it starts from here on run at nice 10 (not 19:
  // starved clients would read so slowly that the server would close them). minderd was forked
  // before and keeps its own priority.
  (void)::setpriority(PRIO_PROCESS, 0, 10);

  const load::ChurnParams churn_params{uploads_per_s, 2, 4};
  std::vector<std::string> photos;
  if (uploads_per_s > 0) {
    photos = load::screen_photos(ep, load::load_face_photos(args.str_or("photos", ""), 12));
    if (photos.empty()) throw std::runtime_error("the server accepted none of the photos as an enrolment sample");
    load::enrol_resident_people(ep, photos, churn_params.keep, churn_params.photos_per_upload);
  }
  std::cerr << "load: minderd pid " << child->pid() << " on " << ep << "; warm-up " << warmup << " s, " << alone_s
            << " s alone, " << duration << " s with " << clients << " clients (" << slow_clients << " slow), " << rest_rate
            << " REST/s, " << uploads_per_s << " enrolment cycles/s with " << photos.size() << " photos\n";
  sleep_s(warmup);
  const Window alone_start = processed_now(ep);
  sleep_s(alone_s);
  const Window alone_end = processed_now(ep);

  load::StreamTotals totals;
  boost::asio::io_context client_ioc;
  auto guard = boost::asio::make_work_guard(client_ioc);
  std::vector<std::unique_ptr<load::StreamClient>> streams;
  for (long long i = 0; i < clients; ++i) {
    streams.push_back(std::make_unique<load::StreamClient>(client_ioc, ep, totals,
                                                           i < slow_clients ? slow_ms : std::chrono::milliseconds(0), frame_fps));
    streams.back()->start();
  }
  std::vector<std::thread> client_threads;
  for (int i = 0; i < 2; ++i) client_threads.emplace_back([&client_ioc] { client_ioc.run(); });
  for (int i = 0; i < 600 && totals.subscribed < clients; ++i) sleep_s(0.05);
  const int subscribed = totals.subscribed;
  std::optional<load::RestPoller> poller;
  if (rest_rate > 0) poller.emplace(ep, rest_rate);
  std::optional<load::EnrolmentChurn> churn;
  if (uploads_per_s > 0) churn.emplace(ep, photos, churn_params);

  const std::string metrics_start = load::http_call(ep, http::verb::get, "/metrics").body;
  const std::uint64_t messages_start = totals.messages;
  const Window loaded_start = processed_now(ep);
  std::vector<std::pair<double, double>> rss;  // (s since the loaded phase began, MB)
  double load_sum = 0, load_max = 0;
  bool server_died = false;
  for (double t = 0; t < duration && !server_died; t += 1) {
    const auto r = child->rss_mb();
    server_died = !r;
    if (r) rss.emplace_back(t, *r);
    const double l = loadavg_1m();
    load_sum += l;
    load_max = std::max(load_max, l);
    sleep_s(std::min(1.0, duration - t));
  }
  if (server_died) std::cerr << "load: minderd died under load: " << child->log_tail() << "\n";
  const Window loaded_end = server_died ? loaded_start : processed_now(ep);
  const std::string metrics_end = server_died ? metrics_start : load::http_call(ep, http::verb::get, "/metrics").body;
  const std::uint64_t messages = totals.messages - messages_start;
  const double loaded_s = std::chrono::duration<double>(loaded_end.at - loaded_start.at).count();
  json applied = json::object();
  if (!server_died) {
    const json effective = get_json(ep, "/api/v1/config");
    for (const auto& [key, value] : reported.items()) applied[key] = effective.value(key, json());
  }
  if (poller) poller->stop();
  if (churn) churn->stop();
  // The stream errors as of the end of the loaded phase, before the clients are closed.
  const json ws_errors_seen = {{"ws_connect_failures", totals.connect_failures.load()},
                               {"ws_unexpected_disconnects", totals.unexpected_disconnects.load()},
                               {"ws_bad_messages", totals.bad_messages.load()},
                               {"ws_error_messages", totals.error_messages.load()}};
  std::uint64_t ws_errors = 0;
  for (const auto& [kind, n] : ws_errors_seen.items()) ws_errors += n.get<std::uint64_t>();
  for (auto& s : streams) s->stop();
  sleep_s(0.5);
  guard.reset();
  client_ioc.stop();
  for (auto& t : client_threads) t.join();
  const int server_exit = child->stop();

  auto ms = [](std::optional<double> s) { return s ? json(round_to(*s * 1000, 2)) : json(nullptr); };
  auto quantile = [&](const char* name, double q) {
    return ms(minder::server::histogram_quantile(minder::server::parse_histogram(metrics_start, name),
                                                 minder::server::parse_histogram(metrics_end, name), q));
  };
  auto delta = [&](const char* name) { return sample(metrics_end, name) - sample(metrics_start, name); };
  const double alone = fps_between(alone_start, alone_end), loaded = fps_between(loaded_start, loaded_end);
  const double ratio = alone > 0 ? loaded / alone : 0;
  std::vector<std::pair<double, double>> settled;
  for (const auto& s : rss)
    if (s.first >= duration / 4) settled.push_back(s);
  const double slope = load::least_squares_slope(settled) * 60;
  double rss_max = 0;
  for (const auto& s : rss) rss_max = std::max(rss_max, s.second);
  const json rest = poller ? poller->report() : json::object();
  const json uploads = churn ? churn->report() : json::object();
  const std::uint64_t errors = ws_errors + (poller ? poller->errors() : 0) + (churn ? churn->errors() : 0) + (server_died ? 1 : 0);

  json targets = json::array();
  bool met = true;
  auto target = [&](const std::string& name, const json& value, const std::string& op, const json& bound, bool ok) {
    targets.push_back({{"name", name}, {"value", value}, {"op", op}, {"target", bound}, {"met", ok}});
    met = met && ok;
  };
  target("processing_fps_ratio", round_to(ratio, 3), ">=", 1 - fps_tolerance, ratio >= 1 - fps_tolerance);
  target("rss_slope_mb_per_min", round_to(slope, 2), "<=", rss_slope_max, settled.size() >= 2 && slope <= rss_slope_max);
  target("errors", errors, "==", 0, errors == 0);
  target("clients_subscribed", subscribed, ">=", clients, subscribed >= clients);
  if (poller) {
    const double rate = rest["per_s"].get<double>();
    target("rest_per_s", rate, ">=", round_to(rest_rate * 0.95, 2), rate >= rest_rate * 0.95);
  }
  if (churn) target("uploads", uploads["uploads"], ">", 0, uploads["uploads"].get<std::uint64_t>() > 0);
  target("server_exit_on_sigterm", server_exit, "==", 0, server_exit == 0);

  const json out = {
      {"clients", clients},
      {"clients_subscribed", subscribed},
      {"slow_clients", slow_clients},
      {"slow_ms", slow_ms.count()},
      {"frame_fps", frame_fps},
      {"duration_s", duration},
      {"alone_s", alone_s},
      {"processing_fps_alone", round_to(alone, 2)},
      {"processing_fps_under_load", round_to(loaded, 2)},
      {"processing_fps_ratio", round_to(ratio, 3)},
      {"messages_per_s", loaded_s > 0 ? std::round(static_cast<double>(messages) / loaded_s) : 0.0},
      {"frame_to_message_ms_p50", quantile("minder_frame_to_message_seconds", 0.50)},
      {"frame_to_message_ms_p99", quantile("minder_frame_to_message_seconds", 0.99)},
      {"publish_to_message_ms_p50", quantile("minder_publish_to_message_seconds", 0.50)},
      {"publish_to_message_ms_p99", quantile("minder_publish_to_message_seconds", 0.99)},
      {"rss_mb_start", rss.empty() ? 0.0 : round_to(rss.front().second, 1)},
      {"rss_mb_end", rss.empty() ? 0.0 : round_to(rss.back().second, 1)},
      {"rss_mb_max", round_to(rss_max, 1)},
      {"rss_slope_mb_per_min", round_to(slope, 2)},
      {"errors", errors},
      {"ws_errors_while_closing", totals.connect_failures + totals.unexpected_disconnects + totals.bad_messages +
                                      totals.error_messages - ws_errors},
      {"error_kinds",
       {{"ws_connect_failures", ws_errors_seen["ws_connect_failures"]},
        {"ws_unexpected_disconnects", ws_errors_seen["ws_unexpected_disconnects"]},
        {"ws_bad_messages", ws_errors_seen["ws_bad_messages"]},
        {"ws_error_messages", ws_errors_seen["ws_error_messages"]},
        {"rest_not_2xx", rest.value("not_2xx", 0)},
        {"rest_transport_errors", rest.value("transport_errors", 0)},
        {"upload_failures", uploads.value("failures", 0)},
        {"server_died", server_died}}},
      {"slow_reader_closes", totals.slow_reader_closes.load()},
      {"dropped_reported_to_clients", totals.dropped_reported.load()},
      {"server_counters",
       {{"ws_dropped_messages", delta("minder_ws_dropped_messages_total")},
        {"stream_frames_skipped", delta("minder_stream_frames_skipped_total")},
        {"frames_dropped", delta("minder_frames_dropped_total")},
        {"stage_errors", delta("minder_stage_errors_total")},
        {"http_refused_connections", delta("minder_http_refused_connections_total")},
        {"http_rate_limited", delta("minder_http_rate_limited_total")}}},
      {"rest", rest},
      {"enrolment", uploads},
      {"loadavg_1m_mean", rss.empty() ? 0.0 : round_to(load_sum / static_cast<double>(rss.size()), 2)},
      {"loadavg_1m_max", load_max},
      {"server_exit", server_exit},
      {"config", applied},
      {"targets", targets},
      {"met", met}};
  std::cout << out.dump() << std::endl;
  if (!met) std::exit(3);
  return json::object();
}

const minder::eval::Registration kLoad{{
    "load",
    "[--clients N] [--slow-share F] [--slow-ms MS] [--frame-fps F] [--duration S] [--alone S] [--warmup S] [--rest-rate R] [--uploads-per-s U] "
    "[--photos DIR] [--source SPEC] [--detector METHOD] [--attention] [--config JSON|FILE] [--minderd PATH] "
    "[--fps-tolerance F] [--rss-slope-max MB_PER_MIN]",
    {"clients", "slow-share", "slow-ms", "frame-fps", "duration", "alone", "warmup", "rest-rate", "uploads-per-s", "photos", "source", "detector",
     "config", "minderd", "fps-tolerance", "rss-slope-max"},
    {"attention"},
    run,
}};

}  // namespace
