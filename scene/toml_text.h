// Text checked before toml++ sees it. toml++ 3.3 reaches an "unreachable" point (undefined
// behaviour; a crash or a wrong parse in the shipped library) when its whitespace test
// meets some non-ASCII code points (U+00A1-U+0499, U+2C5E-U+2FFF, U+3001-U+3057 and
// U+FB26-U+FEFE: most accented, Greek and Cyrillic letters among them). Its parser (parser.inl)
// applies that test to every character outside strings (keys, what follows a value or a key), to
// each character of a bare value while it scans it for its type (to the next space, ] } , or #,
// quotes included: `1"\u00e9"` is one bare value), to the character after a backslash in a
// multi-line string, and to what follows a line-ending backslash. TOML allows non-ASCII only inside
// strings and comments, and bare keys are ASCII, and every key of the scene schema is ASCII, so
// this check loses no scene the schema accepts: it takes text that is valid UTF-8 and has non-ASCII
// code points only in comments and in value strings (not in a bare value, not first after a
// backslash or a line-ending backslash), and names the first line and column that is not.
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
