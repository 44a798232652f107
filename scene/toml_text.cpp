#include "scene/toml_text.h"

#include <cstdio>
#include <vector>

namespace opensim::scene {
namespace {

// The code point at s[i] and its length in bytes; length 0 for bytes that are not UTF-8
// (a stray continuation byte, a truncated sequence, an overlong form, a surrogate, a value
// past U+10FFFF).
struct CodePoint {
  char32_t value = 0;
  int length = 0;
};

CodePoint decode(std::string_view s, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b = byte(i);
  if (b < 0x80) return {b, 1};
  const int length = b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : b >= 0xC0 ? 2 : 0;
  if (length == 0 || b > 0xF4 || i + size_t(length) > s.size()) return {};
  char32_t value = b & (0x7F >> length);
  for (int k = 1; k < length; ++k) {
    if ((byte(i + size_t(k)) & 0xC0) != 0x80) return {};
    value = (value << 6) | (byte(i + size_t(k)) & 0x3F);
  }
  static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (value < kSmallest[length] || value > 0x10FFFF || (value >= 0xD800 && value <= 0xDFFF))
    return {};
  return {value, length};
}

std::string codePointName(char32_t c) {
  char name[16];
  std::snprintf(name, sizeof name, "U+%04X", static_cast<unsigned>(c));
  return name;
}

bool isSpace(char32_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// What ends a bare value for toml++ (its is_value_terminator, ASCII part): whitespace, '\v',
// '\f', and ] } , #.
bool endsBareValue(char32_t c) {
  return (c >= '\t' && c <= '\r') || c == ' ' || c == ']' || c == '}' || c == ',' || c == '#';
}

enum class In { Code, Comment, Basic, Literal, MultiBasic, MultiLiteral };
enum class Bracket { Array, InlineTable };

}  // namespace

std::optional<TextProblem> findTomlTextProblem(std::string_view text) {
  int line = 1, column = 1;
  size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // a byte-order mark toml++ skips
  std::vector<Bracket> open;                               // brackets opened in values
  bool key = true;  // reading a key or table header (not a value)
  // Inside a bare value (a number, date, boolean, ...): toml++ scans it to the next value
  // terminator before it knows the type, testing each character for whitespace, so a quote in
  // it does not start a string ("1\"\xC3\xA9\"" reaches the unreachable point).
  bool bare = false;
  int scannedAnyway = 0;  // characters of a bare value toml++ takes without a terminator test
  In in = In::Code;
  bool escaped = false, skipping = false;  // after '\' in a string; after a line-ending '\'
  const auto problem = [&](const std::string& message) {
    return TextProblem{line, column, message};
  };
  const auto at = [&](std::string_view s) { return text.substr(i, s.size()) == s; };
  while (i < text.size()) {
    const CodePoint cp = decode(text, i);
    if (cp.length == 0) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[i]));
      return problem(std::string("byte ") + byte + " is not UTF-8; a scene file is UTF-8 text");
    }
    const char32_t c = cp.value;
    const bool ascii = c < 0x80;
    size_t length = size_t(cp.length);
    const std::string name = ascii ? "" : codePointName(c);
    switch (in) {
      case In::Code:
        if (!ascii && bare)
          return problem(name +
                         " in a bare value (a quote there does not start a string): TOML "
                         "allows non-ASCII characters only in strings and comments");
        if (!ascii)
          return problem(name +
                         " outside a string or comment: TOML allows non-ASCII characters "
                         "only in strings and comments");
        if (bare) {
          if (scannedAnyway > 0) {
            --scannedAnyway;
            break;
          }
          if (!endsBareValue(c)) break;
          // toml++ scans on past one space before a digit (a date-time with a space for 'T',
          // "1979-05-27 07:32:00"): any bare value followed so stays one.
          bare = c == ' ' && i + 1 < text.size() && text[i + 1] >= '0' && text[i + 1] <= '9';
          if (bare) {
            scannedAnyway = 2;  // that digit, and whatever follows it ("0#": the '#' too)
            break;
          }
        }
        if (c == '#') {
          in = In::Comment;
        } else if (c == '"') {
          in = at("\"\"\"") ? In::MultiBasic : In::Basic;
          if (in == In::MultiBasic) length = 3;
        } else if (c == '\'') {
          in = at("'''") ? In::MultiLiteral : In::Literal;
          if (in == In::MultiLiteral) length = 3;
        } else if (c == '=' && key) {
          key = false;
        } else if (c == '[' && !key) {
          open.push_back(Bracket::Array);
        } else if (c == '{' && !key) {
          open.push_back(Bracket::InlineTable);
          key = true;
        } else if (c == ']' && !open.empty() && open.back() == Bracket::Array) {
          open.pop_back();
        } else if (c == '}' && !open.empty() && open.back() == Bracket::InlineTable) {
          open.pop_back();
          key = false;
        } else if (c == ',' && !open.empty() && open.back() == Bracket::InlineTable) {
          key = true;
        } else if (c == '\n' && open.empty()) {
          key = true;
        } else if (!key && !endsBareValue(c)) {
          bare = true;
        }
        break;
      case In::Comment:
        if (c == '\n') {
          in = In::Code;
          if (open.empty()) key = true;
        }
        break;
      case In::Basic:
      case In::Literal:
        if (escaped) {
          escaped = false;
          if (!ascii) return problem(name + " right after a backslash: not an escape");
        } else if (c == '\\' && in == In::Basic) {
          escaped = true;
        } else if (c == (in == In::Basic ? '"' : '\'')) {
          in = In::Code;
        } else if (c == '\n') {  // toml++ stops there: an unterminated string
          in = In::Code;
          if (open.empty()) key = true;
        } else if (!ascii && key) {
          return problem(name + " in a key: scene keys are ASCII");
        }
        break;
      case In::MultiBasic:
        if (escaped) {
          escaped = false;
          if (!ascii) return problem(name + " right after a backslash: not an escape");
          skipping = isSpace(c);
          break;
        }
        if (skipping) {
          if (isSpace(c)) break;
          skipping = false;
          if (!ascii)
            return problem(name +
                           " first after a line-ending backslash: write it after an "
                           "ASCII character or an escape (\\u" +
                           name.substr(2) + ")");
        }
        if (c == '\\') {
          escaped = true;
        } else if (at("\"\"\"")) {  // up to two more quotes belong to the string
          length = 3;
          while (length < 5 && i + length < text.size() && text[i + length] == '"') ++length;
          in = In::Code;
        } else if (!ascii && key) {
          return problem(name + " in a key: scene keys are ASCII");
        }
        break;
      case In::MultiLiteral:
        if (at("'''")) {
          length = 3;
          while (length < 5 && i + length < text.size() && text[i + length] == '\'') ++length;
          in = In::Code;
        } else if (!ascii && key) {
          return problem(name + " in a key: scene keys are ASCII");
        }
        break;
    }
    for (size_t k = 0; k < length; ++k) {
      if (text[i + k] == '\n') {
        ++line;
        column = 1;
      } else if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) {
        ++column;
      }
    }
    i += length;
  }
  return std::nullopt;
}

}  // namespace opensim::scene
