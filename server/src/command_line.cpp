#include <minder/server/command_line.hpp>
#include <minder/server/config_error.hpp>

namespace minder::server {

std::string usage() {
  return R"(usage: minderd [options]

  --listen HOST:PORT   where to serve HTTP and WebSocket (default 127.0.0.1:8080)
  --config FILE        JSON config file (see GET /api/v1/config/schema); flags override it
  --source SPEC        sim (default: the simulated robot and room) | camera:INDEX | camera:/dev/videoN
                       | video:FILE | images:DIR[/pattern%05d.png] | synthetic, optionally ?fps=F&loop=true
  --data-dir DIR       where persistent state lives (default $XDG_DATA_HOME/minder or ~/.local/share/minder)
  --log-level LEVEL    trace | debug | info | warn | error | off
  --record DIR         record the session into DIR (new or empty): frames, serial bytes, config
  --record-format F    jpeg (default) | png (lossless: a replay reproduces the run exactly)
  --record-frames N    stop after N recorded frames
  --replay DIR         run on a recording: its frames, its devices' bytes and its config
  --replay-speed S     recorded (default) | asap
  --help               this text
  --version            print the version

Exit status: 0 after a clean shutdown (SIGINT/SIGTERM), 2 for a bad command line or config,
1 for any other start-up failure.
)";
}

CommandLine parse_command_line(const std::vector<std::string>& args) {
  CommandLine cl;
  auto& layer = cl.config_layer;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string flag = args[i], value;
    const bool takes_value = flag == "--listen" || flag == "--config" || flag == "--source" ||
                             flag == "--data-dir" || flag == "--log-level" || flag == "--record" ||
                             flag == "--record-format" || flag == "--record-frames" || flag == "--replay" ||
                             flag == "--replay-speed";
    if (const auto eq = flag.find('='); eq != std::string::npos && flag.rfind("--", 0) == 0) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    } else if (takes_value) {
      if (i + 1 >= args.size()) throw ConfigError(flag, "needs a value");
      value = args[++i];
    }
    if (flag == "--help" || flag == "-h") cl.help = true;
    else if (flag == "--version") cl.version = true;
    else if (flag == "--listen") layer["api"]["listen"] = value;
    else if (flag == "--config") cl.config_file = value;
    else if (flag == "--source") layer["source"]["spec"] = value;
    else if (flag == "--data-dir") layer["data_dir"] = value;
    else if (flag == "--log-level") layer["log_level"] = value;
    else if (flag == "--record") cl.record = value;
    else if (flag == "--record-format") {
      if (value != "jpeg" && value != "png") throw ConfigError(flag, "must be jpeg or png, got " + value);
      cl.record_format = value;
    } else if (flag == "--record-frames") {
      try {
        std::size_t used = 0;
        const long long n = std::stoll(value, &used);
        if (used != value.size() || n <= 0) throw std::invalid_argument(value);
        cl.record_frames = static_cast<std::uint64_t>(n);
      } catch (const std::exception&) {
        throw ConfigError(flag, "must be a positive integer, got " + value);
      }
    } else if (flag == "--replay") cl.replay = value;
    else if (flag == "--replay-speed") {
      if (value != "recorded" && value != "asap") throw ConfigError(flag, "must be recorded or asap, got " + value);
      cl.replay_fast = value == "asap";
    } else throw ConfigError(flag, "unknown option (see --help)");
  }
  if (cl.record && cl.replay) throw ConfigError("--replay", "cannot record and replay at once");
  return cl;
}

}  // namespace minder::server
