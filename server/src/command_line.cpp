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
                             flag == "--data-dir" || flag == "--log-level";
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
    else throw ConfigError(flag, "unknown option (see --help)");
  }
  return cl;
}

}  // namespace minder::server
