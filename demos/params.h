// A demo's parameters: what `opensim list --params NAME` prints and `--set key=value` changes.
// Every demo declares its parameters with their defaults and accepted ranges; values arrive
// as text from the command line and are checked here, so a demo only ever sees valid values.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace opensim::demos {

class ParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ParamSpec {
  // Text: any value, checked by whoever reads it (a scene's vectors, colours, strings and
  // keyframes are checked by the scene when it is built, with the key's place).
  enum class Kind { Real, Integer, Choice, Text };
  std::string key;
  std::string help;
  Kind kind = Kind::Real;
  double defaultValue = 0, min = 0, max = 0;  // Real and Integer
  std::vector<std::string> choices;           // Choice: choices[0] is the default; Text: it
  std::string type;                           // Text: what the value is, e.g. "vec3"

  std::string defaultText() const;
  std::string rangeText() const;  // "[0, 100]" or "one of euler, rk4"
};

ParamSpec real(std::string key, double defaultValue, double min, double max, std::string help);
ParamSpec integer(std::string key, int defaultValue, int min, int max, std::string help);
ParamSpec choice(std::string key, std::vector<std::string> choices, std::string help);
ParamSpec text(std::string key, std::string defaultText, std::string type, std::string help);

class Params {
 public:
  // Defaults of `specs`, overridden by `assignments` ("key=value"). Throws ParamError naming
  // the demo, the parameter and the accepted range, or listing the valid keys.
  static Params resolve(const std::string& demo, const std::vector<ParamSpec>& specs,
                        const std::vector<std::string>& assignments);

  double real(const std::string& key) const;
  int integer(const std::string& key) const;
  const std::string& text(const std::string& key) const;
  // "key=value" lines of every parameter, for logs and the index page.
  std::string describe() const;

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> texts_;
  std::vector<std::string> order_;
};

}  // namespace opensim::demos
