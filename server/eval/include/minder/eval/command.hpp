// minder-eval's command table. Each subcommand lives in its own eval/<name>.cpp and registers
// itself with a static `minder::eval::Registration`; main() looks the name up and runs it.
//
// Contract for a command: parse its options from Args (unknown options are rejected before it
// runs), print progress to stderr, and return exactly one JSON object, which main prints on
// stdout. Bad input throws UsageError (exit 2); any other exception exits 1 with its message.
// A command that streams (replay) may print lines itself and return an empty object.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace minder::eval {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// `--name value` options and `--flag` switches. Values are read by type with a clear error.
class Args {
 public:
  Args(std::map<std::string, std::string> values, std::vector<std::string> positional)
      : values_(std::move(values)), positional_(std::move(positional)) {}

  [[nodiscard]] bool has(const std::string& name) const { return values_.count(name) != 0; }
  [[nodiscard]] std::string str(const std::string& name) const;  // required
  [[nodiscard]] std::string str_or(const std::string& name, const std::string& fallback) const;
  [[nodiscard]] long long integer(const std::string& name) const;  // required
  [[nodiscard]] long long integer_or(const std::string& name, long long fallback) const;
  [[nodiscard]] double number_or(const std::string& name, double fallback) const;
  [[nodiscard]] const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

struct Command {
  std::string name;
  std::string usage;                  // one line: the options it takes
  std::vector<std::string> options;   // accepted --options (without dashes)
  std::vector<std::string> switches;  // accepted --switches that take no value
  std::function<nlohmann::json(const Args&)> run;
};

std::map<std::string, Command>& commands();

// The non-empty items of a comma-separated option value ("a,b,,c" -> a, b, c).
[[nodiscard]] std::vector<std::string> split_list(const std::string& s);

struct Registration {
  explicit Registration(Command c) { commands().emplace(c.name, std::move(c)); }
};

}  // namespace minder::eval
