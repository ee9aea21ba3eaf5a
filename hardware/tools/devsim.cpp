// minder-devsim: one device simulator on a pty, standalone, so minderd (or any serial tool) can be
// pointed at it. Prints the path it serves on stdout and runs until SIGINT/SIGTERM.
//
//   minder-devsim visca|scip2|lms200|servo|rflex [--link PATH] [--model evi-d30|fcb-ex480c]
//                 [--protocol pololu|minissc] [--rate R] [--verbose]
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include <minder/hardware/sim/laser_devices.hpp>
#include <minder/hardware/sim/rflex_device.hpp>
#include <minder/hardware/sim/servo_device.hpp>
#include <minder/hardware/sim/visca_device.hpp>

namespace {

namespace sim = minder::hw::sim;

int usage() {
  std::cerr << "usage: minder-devsim visca|scip2|lms200|servo|rflex [--link PATH] [--model evi-d30|fcb-ex480c]\n"
               "                     [--protocol pololu|minissc] [--rate R] [--verbose]\n";
  return 2;
}

// Serves `sim` until a signal arrives; with --verbose prints `describe()` once a second.
template <class Sim, class Describe>
int serve(Sim& s, const std::string& kind, bool verbose, Describe describe) {
  std::cout << kind << " " << s.path() << " " << s.pty_path() << std::endl;
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  for (;;) {
    timespec one_second{1, 0};
    const int sig = sigtimedwait(&set, nullptr, &one_second);
    if (sig == SIGINT || sig == SIGTERM) break;
    if (verbose) std::cerr << s.with(describe) << std::endl;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  // Block the stop signals before any thread starts so only sigtimedwait sees them.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);

  const std::string kind = argv[1];
  sim::SimHostParams host;
  std::string model = "evi-d30", protocol = "pololu";
  bool verbose = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--link" && has_value) host.link_path = argv[++i];
    else if (a == "--model" && has_value) model = argv[++i];
    else if (a == "--protocol" && has_value) protocol = argv[++i];
    else if (a == "--rate" && has_value) host.clock = sim::steady_clock(std::strtod(argv[++i], nullptr));
    else if (a == "--verbose") verbose = true;
    else return usage();
  }
  try {
    if (kind == "visca") {
      const auto m = minder::hw::ptz_model_from_string(model);
      if (!m) return usage();
      sim::ViscaSim s({*m, 1}, host);
      return serve(s, kind, verbose, [](sim::ViscaDevice& d) {
        const auto h = d.state();
        std::ostringstream o;
        o << "pan " << h.pan_deg << " tilt " << h.tilt_deg << " zoom " << h.zoom << " commands " << h.commands;
        return o.str();
      });
    }
    if (kind == "scip2" || kind == "lms200") {
      const auto describe = [](auto& d) {
        const auto st = d.state();
        std::ostringstream o;
        o << "laser " << (st.laser_on ? "on" : "off") << " streaming " << (st.streaming ? "yes" : "no") << " scans "
          << st.scans_sent << " commands " << st.commands;
        return o.str();
      };
      if (kind == "scip2") {
        sim::Scip2Sim s({}, host);
        return serve(s, kind, verbose, describe);
      }
      sim::Lms200Sim s({}, host);
      return serve(s, kind, verbose, describe);
    }
    if (kind == "servo") {
      if (protocol != "pololu" && protocol != "minissc") return usage();
      sim::ServoSim s({protocol == "pololu" ? minder::hw::servo::Protocol::pololu
                                            : minder::hw::servo::Protocol::minissc},
                      host);
      return serve(s, kind, verbose, [](sim::ServoDevice& d) {
        std::ostringstream o;
        o << "pulses";
        for (const auto& ch : d.state().channels) {
          if (ch.pulse_us)
            o << " " << *ch.pulse_us;
          else
            o << " off";
        }
        return o.str();
      });
    }
    if (kind == "rflex") {
      sim::RflexSim s({}, host);
      return serve(s, kind, verbose, [](sim::RflexDevice& d) {
        const auto st = d.state();
        std::ostringstream o;
        o << "sonar " << (st.running ? "running" : "idle") << " reports " << st.reports_sent;
        return o.str();
      });
    }
  } catch (const std::exception& e) {
    std::cerr << "minder-devsim: " << e.what() << "\n";
    return 1;
  }
  return usage();
}
