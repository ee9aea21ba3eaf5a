// minder-devsim: one device simulator, standalone, so minderd (or any serial or VISCA tool) can be
// pointed at it: on a pty (prints "<kind> <link> <pty>"), or for visca-ip a network camera on
// 127.0.0.1 (prints "visca-ip udp|tcp 127.0.0.1 <port>"). Runs until SIGINT/SIGTERM.
//
//   minder-devsim visca|scip2|lms200|servo|rflex [--link PATH] [--model evi-d30|fcb-ex480c]
//                 [--protocol pololu|minissc] [--rate R] [--verbose]
//   minder-devsim visca-ip [--port N] [--tcp] [--model …] [--rate R] [--verbose]
//                 [--drop-in P] [--drop-out P] [--duplicate P] [--reorder P] [--drop-completions P] [--seed S]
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
#include <minder/hardware/sim/visca_ip_sim.hpp>

namespace {

namespace sim = minder::hw::sim;

int usage() {
  std::cerr << "usage: minder-devsim visca|scip2|lms200|servo|rflex [--link PATH] [--model evi-d30|fcb-ex480c]\n"
               "                     [--protocol pololu|minissc] [--rate R] [--verbose]\n"
               "       minder-devsim visca-ip [--port N] [--tcp] [--model evi-d30|fcb-ex480c] [--rate R] [--verbose]\n"
               "                     [--drop-in P] [--drop-out P] [--duplicate P] [--reorder P] [--drop-completions P]\n"
               "                     [--seed S]\n";
  return 2;
}

template <class Sim>
std::string pty_banner(const std::string& kind, const Sim& s) {
  return kind + " " + s.path() + " " + s.pty_path();
}

// Serves `sim` until a signal arrives; with --verbose prints `describe()` once a second.
template <class Sim, class Describe>
int serve(Sim& s, const std::string& banner, bool verbose, Describe describe) {
  std::cout << banner << std::endl;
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
  sim::ViscaIpSimParams ip;
  bool verbose = false;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--link" && has_value) host.link_path = argv[++i];
    else if (a == "--port" && has_value) ip.port = static_cast<std::uint16_t>(std::strtoul(argv[++i], nullptr, 10));
    else if (a == "--tcp") ip.transport = sim::IpTransport::tcp;
    else if (a == "--drop-in" && has_value) ip.faults.drop_in = std::strtod(argv[++i], nullptr);
    else if (a == "--drop-out" && has_value) ip.faults.drop_out = std::strtod(argv[++i], nullptr);
    else if (a == "--duplicate" && has_value) ip.faults.duplicate = std::strtod(argv[++i], nullptr);
    else if (a == "--reorder" && has_value) ip.faults.reorder = std::strtod(argv[++i], nullptr);
    else if (a == "--drop-completions" && has_value) ip.faults.drop_completions = std::strtod(argv[++i], nullptr);
    else if (a == "--seed" && has_value) ip.faults.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--model" && has_value) model = argv[++i];
    else if (a == "--protocol" && has_value) protocol = argv[++i];
    else if (a == "--rate" && has_value) host.clock = sim::steady_clock(std::strtod(argv[++i], nullptr));
    else if (a == "--verbose") verbose = true;
    else return usage();
  }
  try {
    const auto describe_head = [](sim::ViscaDevice& d) {
      const auto h = d.state();
      std::ostringstream o;
      o << "pan " << h.pan_deg << " tilt " << h.tilt_deg << " zoom " << h.zoom << " commands " << h.commands;
      return o.str();
    };
    if (kind == "visca" || kind == "visca-ip") {
      const auto m = minder::hw::ptz_model_from_string(model);
      if (!m) return usage();
      if (kind == "visca") {
        sim::ViscaSim s({*m, 1}, host);
        return serve(s, pty_banner(kind, s), verbose, describe_head);
      }
      ip.clock = host.clock;
      sim::ViscaIpSim s({*m, 1}, ip);
      const char* transport = ip.transport == sim::IpTransport::udp ? "udp" : "tcp";
      return serve(s, kind + " " + transport + " 127.0.0.1 " + std::to_string(s.port()), verbose, describe_head);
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
        return serve(s, pty_banner(kind, s), verbose, describe);
      }
      sim::Lms200Sim s({}, host);
      return serve(s, pty_banner(kind, s), verbose, describe);
    }
    if (kind == "servo") {
      if (protocol != "pololu" && protocol != "minissc") return usage();
      sim::ServoSim s({protocol == "pololu" ? minder::hw::servo::Protocol::pololu
                                            : minder::hw::servo::Protocol::minissc},
                      host);
      return serve(s, pty_banner(kind, s), verbose, [](sim::ServoDevice& d) {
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
      return serve(s, pty_banner(kind, s), verbose, [](sim::RflexDevice& d) {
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
