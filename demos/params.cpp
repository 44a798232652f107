#include "demos/params.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace opensim::demos {
namespace {

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : sep) + item;
  return out;
}

double parseNumber(const std::string& demo, const ParamSpec& spec, const std::string& text) {
  double value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const std::string where = demo + ": parameter '" + spec.key + "'";
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    throw ParamError(where + ": '" + text + "' is not a number; expected " + spec.rangeText());
  }
  if (spec.kind == ParamSpec::Kind::Integer && value != std::floor(value)) {
    throw ParamError(where + ": '" + text + "' is not a whole number; expected " +
                     spec.rangeText());
  }
  if (value < spec.min || value > spec.max) {
    throw ParamError(where + ": " + text + " is out of range; expected " + spec.rangeText());
  }
  return value;
}

}  // namespace

std::string ParamSpec::defaultText() const {
  return kind == Kind::Choice || kind == Kind::Text ? choices.front() : formatNumber(defaultValue);
}

std::string ParamSpec::rangeText() const {
  if (kind == Kind::Choice) return "one of " + join(choices, ", ");
  if (kind == Kind::Text) return type;
  const char* what = kind == Kind::Integer ? "a whole number in " : "a number in ";
  return what + ("[" + formatNumber(min) + ", " + formatNumber(max) + "]");
}

ParamSpec real(std::string key, double defaultValue, double min, double max, std::string help) {
  return {std::move(key), std::move(help), ParamSpec::Kind::Real, defaultValue, min, max, {}};
}

ParamSpec integer(std::string key, int defaultValue, int min, int max, std::string help) {
  return {std::move(key),
          std::move(help),
          ParamSpec::Kind::Integer,
          double(defaultValue),
          double(min),
          double(max),
          {}};
}

ParamSpec choice(std::string key, std::vector<std::string> choices, std::string help) {
  return {std::move(key), std::move(help), ParamSpec::Kind::Choice, 0, 0, 0, std::move(choices)};
}

ParamSpec text(std::string key, std::string defaultText, std::string type, std::string help) {
  return {std::move(key),           std::move(help), ParamSpec::Kind::Text, 0, 0, 0,
          {std::move(defaultText)}, std::move(type)};
}

Params Params::resolve(const std::string& demo, const std::vector<ParamSpec>& specs,
                       const std::vector<std::string>& assignments) {
  Params p;
  for (const auto& spec : specs) {
    p.order_.push_back(spec.key);
    if (spec.kind == ParamSpec::Kind::Choice || spec.kind == ParamSpec::Kind::Text) {
      p.texts_[spec.key] = spec.choices.front();
    } else {
      p.numbers_[spec.key] = spec.defaultValue;
    }
  }
  for (const auto& assignment : assignments) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ParamError(demo + ": --set '" + assignment + "' is not of the form key=value");
    }
    const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
    auto spec = std::find_if(specs.begin(), specs.end(), [&](auto& s) { return s.key == key; });
    if (spec == specs.end()) {
      std::vector<std::string> keys;
      for (const auto& s : specs) keys.push_back(s.key);
      throw ParamError(demo + ": unknown parameter '" + key +
                       "'; valid parameters: " + join(keys, ", "));
    }
    if (spec->kind == ParamSpec::Kind::Text) {
      p.texts_[key] = value;
    } else if (spec->kind == ParamSpec::Kind::Choice) {
      if (std::find(spec->choices.begin(), spec->choices.end(), value) == spec->choices.end()) {
        throw ParamError(demo + ": parameter '" + key + "': '" + value +
                         "' is not valid; expected " + spec->rangeText());
      }
      p.texts_[key] = value;
    } else {
      p.numbers_[key] = parseNumber(demo, *spec, value);
    }
  }
  return p;
}

double Params::real(const std::string& key) const {
  auto it = numbers_.find(key);
  if (it == numbers_.end()) throw ParamError("no numeric parameter '" + key + "' declared");
  return it->second;
}

int Params::integer(const std::string& key) const {
  return static_cast<int>(real(key));
}

const std::string& Params::text(const std::string& key) const {
  auto it = texts_.find(key);
  if (it == texts_.end()) throw ParamError("no choice parameter '" + key + "' declared");
  return it->second;
}

std::string Params::describe() const {
  std::string out;
  for (const auto& key : order_) {
    auto n = numbers_.find(key);
    out += key + "=" + (n != numbers_.end() ? formatNumber(n->second) : texts_.at(key)) + "\n";
  }
  return out;
}

}  // namespace opensim::demos
