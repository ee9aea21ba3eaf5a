#include <minder/server/record/session_recorder.hpp>

#include <cstdio>
#include <ctime>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include <minder/hardware/record/recording_byte_port.hpp>
#include <minder/server/record/recording_format.hpp>

namespace minder::server {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Tokens are secrets: a recording may be shared, so it never carries them.
json without_secrets(json config) {
  if (config.contains("api"))
    for (const char* k : {"token", "read_token"})
      if (config["api"].contains(k) && !config["api"][k].is_null()) config["api"][k] = nullptr;
  return config;
}

std::ofstream open_out(const fs::path& p) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot create " + p.string());
  return out;
}

// The options, with the recording's directories created; throws naming what is wrong.
RecordOptions checked(RecordOptions options) {
  if (options.encoding != "jpeg" && options.encoding != "png")
    throw std::runtime_error("record: frame encoding must be jpeg or png, got " + options.encoding);
  std::error_code ec;
  if (fs::exists(options.dir, ec) && !fs::is_empty(options.dir, ec))
    throw std::runtime_error("record: " + options.dir.string() + " exists and is not empty");
  fs::create_directories(options.dir / recording::kFramesDir, ec);
  if (!ec) fs::create_directories(options.dir / recording::kLinksDir, ec);
  if (ec) throw std::runtime_error("record: cannot create " + options.dir.string() + ": " + ec.message());
  return options;
}

}  // namespace

SessionRecorder::SessionRecorder(RecordOptions options, const json& effective_config)
    : options_(checked(std::move(options))),
      origin_(std::chrono::steady_clock::now()),
      gallery_(options_.dir) {
  index_ = open_out(options_.dir / recording::kFrameIndex);
  messages_out_ = open_out(options_.dir / recording::kMessages);
  json frames = {{"encoding", options_.encoding}, {"index", recording::kFrameIndex}};
  if (options_.encoding == "jpeg") frames["jpeg_quality"] = options_.jpeg_quality;
  manifest_ = {{"format", recording::kFormat},
               {"format_version", recording::kFormatVersion},
               {"minder_version", MINDER_VERSION},
               {"created_utc", utc_now()},
               {"complete", false},
               {"frame_count", 0},
               {"frames", frames},
               {"links", json::array()},
               {"messages", recording::kMessages},
               {"gallery", recording::kGalleryIndex},
               {"config", without_secrets(effective_config)}};
  write_manifest(false);
}

SessionRecorder::~SessionRecorder() { finish(); }

std::int64_t SessionRecorder::now_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - origin_).count();
}

hw::PortHook SessionRecorder::port_hook() {
  return [this](const std::string& device, hw::PortOpener configured) {
    std::lock_guard lock(links_mu_);
    auto& writer = links_[device];
    if (!writer) {
      const std::string file = std::string(recording::kLinksDir) + "/" + device + ".mlink";
      // The writer may outlive the recorder (a driver's port still open), so its clock owns its origin.
      writer = std::make_shared<hw::LinkLogWriter>(options_.dir / file, device, [origin = origin_] {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - origin).count();
      });
      manifest_["links"].push_back({{"device", device}, {"file", file}});
      write_manifest(false);
    }
    return hw::recording_opener(std::move(configured), writer);
  };
}

std::shared_ptr<ControlDevices> SessionRecorder::wrap(std::shared_ptr<ControlDevices> live) {
  auto view = std::make_shared<RecordingDeviceView>(std::move(live));
  view_.store(view);
  return view;
}

bool SessionRecorder::on_frame(const core::Frame& frame, const FrameOutcome& outcome,
                               const std::vector<StreamMessage>& messages) {
  if (options_.max_frames && frames_ >= options_.max_frames) return false;
  if (outcome.new_model) gallery_.write(frame.seq, *outcome.new_model);
  char name[32];
  std::snprintf(name, sizeof name, "%06llu.%s", static_cast<unsigned long long>(frames_.load()),
                options_.encoding == "png" ? "png" : "jpg");
  const std::string file = std::string(recording::kFramesDir) + "/" + name;
  const std::vector<int> params = options_.encoding == "png" ? std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 3}
                                                             : std::vector<int>{cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality};
  if (!cv::imwrite((options_.dir / file).string(), frame.image, params))
    throw std::runtime_error("record: cannot write " + (options_.dir / file).string());
  const auto view = view_.load();
  const json line = {{"seq", frame.seq}, {"t", frame.t}, {"t_ns", now_ns()}, {"file", file},
                     {"devices", view ? view->take_frame() : json(nullptr)}};
  index_ << line.dump() << '\n' << std::flush;
  for (const auto& m : messages)
    if (recorded_topic(m.topic)) messages_out_ << m.body.dump() << '\n';
  messages_out_.flush();
  ++frames_;
  return true;
}

void SessionRecorder::finish() {
  if (finished_) return;
  finished_ = true;
  index_.close();
  messages_out_.close();
  std::lock_guard lock(links_mu_);
  write_manifest(true);
}

// Written to a temporary file and renamed, so a reader never sees half a manifest.
void SessionRecorder::write_manifest(bool complete) {
  manifest_["complete"] = complete;
  manifest_["frame_count"] = frames_.load();
  const fs::path tmp = options_.dir / (std::string(recording::kManifest) + ".tmp");
  {
    auto out = open_out(tmp);
    out << manifest_.dump(2) << '\n';
  }
  fs::rename(tmp, options_.dir / recording::kManifest);
}

}  // namespace minder::server
