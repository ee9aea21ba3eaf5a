// `minder-eval replay DIR [--expect FILE] [--speed asap|recorded] [--config FILE]`: plays a
// recording back in lockstep (replay/replay_session.hpp) and prints every message it produces as
// one JSON line on stdout — the one command that prints more than one object. With --expect the
// messages are compared instead (replay/expect.hpp) and one summary object is printed; the exit
// status is 3 when they do not match.
#include <minder/eval/command.hpp>

#include <fstream>
#include <iostream>

#include <minder/server/config/config_store.hpp>
#include <minder/server/replay/expect.hpp>
#include <minder/server/replay/replay_session.hpp>

namespace {

using minder::eval::Args;
using minder::eval::UsageError;
namespace srv = minder::server;

nlohmann::json run(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give exactly one recording directory");
  srv::ReplayOptions options;
  const std::string speed = args.str_or("speed", "asap");
  if (speed == "recorded") options.pacing = minder::hw::ReplayPacing::recorded;
  else if (speed != "asap") throw UsageError("--speed must be asap or recorded, got '" + speed + "'");
  if (args.has("config")) options.config_overrides = srv::load_config_file(args.str("config"));

  const auto recording = srv::open_recording(args.positional()[0]);
  std::cerr << "replay: " << recording.frames.size() << " frames, " << recording.links.size() << " link(s), recorded by minder "
            << recording.manifest.value("minder_version", "?") << "\n";
  if (const auto dropped = recording.manifest.value("dropped_frames", std::uint64_t{0}); dropped > 0)
    std::cerr << "replay: the recorder dropped " << dropped
              << " frames (the disk was too slow): the replay cannot reproduce the live run exactly\n";
  const bool compare = args.has("expect");
  std::vector<nlohmann::json> got;
  srv::RecordedMessages out([&](const nlohmann::json& m) {
    if (compare) got.push_back(m);
    else std::cout << m.dump() << '\n';
  });
  const auto summary = srv::replay_recording(recording, options, out);
  std::cout.flush();
  std::cerr << "replay: " << summary.frames << " frames, " << out.count() << " messages, " << summary.device_divergences
            << " device-view divergences\n";
  if (!compare) return nlohmann::json::object();

  srv::Tolerances tol;
  tol.box_px = args.number_or("box-tolerance", tol.box_px);
  tol.time_s = args.number_or("time-tolerance", tol.time_s);
  tol.angle_deg = args.number_or("angle-tolerance", tol.angle_deg);
  tol.value = args.number_or("value-tolerance", tol.value);
  const auto report = srv::compare_messages(srv::read_json_lines(args.str("expect")), got, tol);
  std::cout << report.to_json().dump() << std::endl;
  if (!report.ok()) std::exit(3);
  return nlohmann::json::object();
}

const minder::eval::Registration kReplay{{
    "replay",
    "DIR [--expect FILE] [--speed asap|recorded] [--config FILE] [--box-tolerance PX] [--time-tolerance S] "
    "[--angle-tolerance DEG] [--value-tolerance REL]",
    {"expect", "speed", "config", "box-tolerance", "time-tolerance", "angle-tolerance", "value-tolerance"},
    {},
    run,
}};

}  // namespace
