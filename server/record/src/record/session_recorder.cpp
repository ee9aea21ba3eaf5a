#include <minder/server/record/session_recorder.hpp>

#include <cstdio>
#include <ctime>
#include <stdexcept>

#include <boost/asio/post.hpp>
#include <opencv2/imgcodecs.hpp>

#include <minder/hardware/record/recording_byte_port.hpp>
#include <minder/server/log.hpp>
#include <minder/server/record/recording_format.hpp>

namespace minder::server {
namespace fs = std::filesystem;
namespace net = boost::asio;
using nlohmann::json;

// One frame on its way to the disk: everything on_frame() had, by value.
struct SessionRecorder::Queued {
  bool dropped = false;  // only its gallery snapshot is written
  std::uint64_t seq = 0;
  double t = 0.0;
  std::int64_t t_ns = 0;
  cv::Mat image;
  json devices;
  std::vector<json> messages;
  std::shared_ptr<const core::recognize::RecognitionModel> model;
};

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

SessionRecorder::SessionRecorder(RecordOptions options, const json& effective_config,
                                 std::optional<net::any_io_executor> writer)
    : options_(checked(std::move(options))),
      origin_(std::chrono::steady_clock::now()),
      gallery_(options_.dir),
      own_thread_(writer ? nullptr : std::make_unique<net::thread_pool>(1)),
      strand_(net::make_strand(writer ? *writer : net::any_io_executor(own_thread_->get_executor()))) {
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

void SessionRecorder::on_frame(const ProcessedFrame& processed) {
  const auto& [frame, outcome, messages] = processed;
  if (options_.max_frames && taken_ >= options_.max_frames) {
    if (options_.on_full) std::exchange(options_.on_full, {})();
    return;
  }
  ++taken_;
  // The device view is the answers since the previous frame: taken now, whether the frame is
  // written or dropped, so the next frame's view is its own.
  const auto view = view_.load();
  auto q = std::make_shared<Queued>();
  q->seq = frame.seq;
  q->model = outcome.new_model;
  q->devices = view ? view->take_frame() : json(nullptr);
  {
    std::lock_guard lock(queue_mu_);
    q->dropped = queued_ >= options_.max_queued;
    if (q->dropped && !q->model) {
      ++dropped_;
      return;
    }
    ++queued_;
  }
  if (q->dropped) {
    ++dropped_;
  } else {
    q->t = frame.t;
    q->t_ns = now_ns();
    q->image = frame.image.clone();  // the frame's pixels may be reused once it is processed
    for (const auto& m : messages)
      if (recorded_topic(m.topic)) q->messages.push_back(m.body);
  }
  net::post(strand_, [this, q] {
    try {
      write(*q);
    } catch (const std::exception& e) {
      if (write_errors_++ == 0) MINDER_LOG(error, "record") << e.what() << " (further write errors are counted, not logged)";
    }
    std::lock_guard lock(queue_mu_);
    --queued_;
    drained_.notify_all();
  });
}

void SessionRecorder::write(const Queued& q) {
  if (q.model) gallery_.write(q.seq, *q.model);
  if (q.dropped) return;
  char name[32];
  std::snprintf(name, sizeof name, "%06llu.%s", static_cast<unsigned long long>(frames_.load()),
                options_.encoding == "png" ? "png" : "jpg");
  const std::string file = std::string(recording::kFramesDir) + "/" + name;
  const std::vector<int> params = options_.encoding == "png" ? std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 3}
                                                             : std::vector<int>{cv::IMWRITE_JPEG_QUALITY, options_.jpeg_quality};
  if (!cv::imwrite((options_.dir / file).string(), q.image, params))
    throw std::runtime_error("record: cannot write " + (options_.dir / file).string());
  const json line = {{"seq", q.seq}, {"t", q.t}, {"t_ns", q.t_ns}, {"file", file}, {"devices", q.devices}};
  index_ << line.dump() << '\n' << std::flush;
  for (const auto& m : q.messages) messages_out_ << m.dump() << '\n';
  messages_out_.flush();
  ++frames_;
}

void SessionRecorder::finish() {
  if (finished_) return;
  finished_ = true;
  {
    std::unique_lock lock(queue_mu_);
    drained_.wait(lock, [&] { return queued_ == 0; });
  }
  index_.close();
  messages_out_.close();
  std::lock_guard lock(links_mu_);
  write_manifest(true);
  if (dropped_ || write_errors_)
    MINDER_LOG(warn, "record") << "recorded " << frames_ << " frames, dropped " << dropped_ << " (the disk was too slow), "
                               << write_errors_ << " write errors";
}

// Written to a temporary file and renamed, so a reader never sees half a manifest.
void SessionRecorder::write_manifest(bool complete) {
  manifest_["complete"] = complete;
  manifest_["frame_count"] = frames_.load();
  manifest_["dropped_frames"] = dropped_.load();
  manifest_["write_errors"] = write_errors_.load();
  const fs::path tmp = options_.dir / (std::string(recording::kManifest) + ".tmp");
  {
    auto out = open_out(tmp);
    out << manifest_.dump(2) << '\n';
  }
  fs::rename(tmp, options_.dir / recording::kManifest);
}

}  // namespace minder::server
