// Command-line number checks for CLI11 options: the text must be a whole number (or a finite
// number) inside the range, and the message says what was expected and what was given
// ("abc" is "not a number", never "not in range"; nan and inf are refused).
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace opensim::demos {

inline std::string shortNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// A finite number in [min, max] (integer: also whole); max may be infinity.
inline CLI::Validator numberIn(double min, double max, bool integer = false) {
  const std::string range = std::isinf(max)
                                ? "at least " + shortNumber(min)
                                : "from " + shortNumber(min) + " to " + shortNumber(max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        const std::string expected =
            std::string(integer ? "a whole number" : "a number") + " " + range;
        if (ec == std::errc::result_out_of_range)
          return "'" + text + "' is out of range; expected " + expected;
        if (ec != std::errc() || ptr != end || !std::isfinite(value))
          return "'" + text + "' is not a number; expected " + expected;
        if (integer && value != std::floor(value))
          return "'" + text + "' is not a whole number; expected " + expected;
        if (value < min || value > max) return text + " is out of range; expected " + expected;
        return {};
      },
      (integer ? "INT " : "NUMBER ") + range);
}

inline CLI::Validator positiveNumber() {  // finite and > 0
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (ec != std::errc() || ptr != end || !std::isfinite(value) || !(value > 0))
          return "expected a finite number > 0, got '" + text + "'";
        return {};
      },
      "NUMBER > 0");
}

}  // namespace opensim::demos
