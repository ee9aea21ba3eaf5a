// minder-eval: evaluation and benchmark subcommands. See command.hpp for the contract.
#include <minder/eval/command.hpp>

#include <algorithm>
#include <charconv>
#include <iostream>
#include <sstream>

namespace minder::eval {

std::map<std::string, Command>& commands() {
  static std::map<std::string, Command> table;
  return table;
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string Args::str(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw UsageError("missing required option --" + name);
  return it->second;
}

std::string Args::str_or(const std::string& name, const std::string& fallback) const {
  auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

long long Args::integer(const std::string& name) const {
  const std::string v = str(name);
  long long out = 0;
  auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size())
    throw UsageError("--" + name + " expects an integer, got '" + v + "'");
  return out;
}

long long Args::integer_or(const std::string& name, long long fallback) const {
  return has(name) ? integer(name) : fallback;
}

double Args::number_or(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  const std::string v = str(name);
  try {
    std::size_t used = 0;
    const double out = std::stod(v, &used);
    if (used == v.size()) return out;
  } catch (const std::exception&) {
  }
  throw UsageError("--" + name + " expects a number, got '" + v + "'");
}

namespace {

Args parse(const Command& cmd, int argc, char** argv) {
  std::map<std::string, std::string> values;
  std::vector<std::string> positional;
  auto contains = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0) {
      positional.push_back(a);
      continue;
    }
    const std::string name = a.substr(2);
    if (contains(cmd.switches, name)) {
      values[name] = "true";
    } else if (contains(cmd.options, name)) {
      if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
      values[name] = argv[++i];
    } else {
      throw UsageError("unknown option " + a + " for '" + cmd.name + "' (usage: " + cmd.usage + ")");
    }
  }
  return Args(std::move(values), std::move(positional));
}

void print_usage(std::ostream& os) {
  os << "usage: minder-eval COMMAND [options]\n\ncommands:\n";
  for (const auto& [name, cmd] : commands()) os << "  " << name << " " << cmd.usage << "\n";
}

}  // namespace
}  // namespace minder::eval

int main(int argc, char** argv) {
  using namespace minder::eval;
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_usage(argc < 2 ? std::cerr : std::cout);
    return argc < 2 ? 2 : 0;
  }
  if (std::string(argv[1]) == "--version") {
    std::cout << "minder-eval " << MINDER_VERSION << "\n";
    return 0;
  }
  auto it = commands().find(argv[1]);
  if (it == commands().end()) {
    std::cerr << "minder-eval: unknown command '" << argv[1] << "'\n";
    print_usage(std::cerr);
    return 2;
  }
  try {
    const Args args = parse(it->second, argc - 2, argv + 2);
    const nlohmann::json out = it->second.run(args);
    if (!out.is_null() && !(out.is_object() && out.empty())) std::cout << out.dump() << std::endl;
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "minder-eval " << it->first << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "minder-eval " << it->first << ": " << e.what() << "\n";
    return 1;
  }
}
