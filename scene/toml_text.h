// Text checked before toml++ sees it. toml++ 3.3 reaches an "unreachable" point (undefined
// behaviour; a crash or a wrong parse in the shipped library) when its whitespace test
// meets some non-ASCII code points (U+00A1-U+0499 among them: most accented and Cyrillic
// letters), which it applies to bare values, keys, and the character after a backslash in a
// string. TOML allows non-ASCII only inside strings and comments, and bare keys are ASCII,
// and every key of the scene schema is ASCII, so this check loses no scene the schema accepts:
// it takes text that is valid UTF-8 and has non-ASCII code points only in comments and in
// value strings (not first after a backslash or a line-ending backslash), and names the
// first line and column that is not.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace opensim::scene {

struct TextProblem {
  int line = 0, column = 0;  // 1-based; the column counts code points
  std::string message;
};

std::optional<TextProblem> findTomlTextProblem(std::string_view text);

}  // namespace opensim::scene
