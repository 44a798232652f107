// The scene format's first stage as scene/scene.cpp runs it: the text check that guards
// toml++ (scene/toml_text.h), then TOML through toml++, then every value read the way a
// scene loader reads it, and every node's place (what errors print as FILE:LINE:COL) inside
// the text. Allowed outcomes: a problem with a line and column inside the input, a table, or
// toml::parse_error with a source position.

// toml++'s asserts off, as in the shipped shared library (built with NDEBUG): in 3.3.0 one
// (parser.inl:3037) fires before the check that raises parse_error, for a control character
// after '[' (corpus/toml_scene/assert_control_char_in_table_header).
#define TOML_ASSERT(expr) static_cast<void>(0)
// No formatters, as in the scene layer (scene/CMakeLists.txt): the program never writes TOML,
// and toml++ 3.3's formatter converts a negative log10 to size_t for a float below 1
// (corpus/toml_scene/tomlpp_formatter_float_to_unsigned, found when this target wrote the
// table back).
#define TOML_ENABLE_FORMATTERS 0

#include <toml++/toml.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz/fuzz_input.h"
#include "scene/toml_text.h"

namespace {

// A place, when a node has one, is inside the text: its line at most the text's line count
// (errors print it as FILE:LINE:COL).
void checkPlace(const toml::source_region& place, std::uint32_t lines) {
  if (place.begin && place.begin.line > lines) std::abort();
}

void readEverything(const toml::node& node, std::uint32_t lines) {
  checkPlace(node.source(), lines);
  if (const toml::table* t = node.as_table()) {
    t->for_each([lines](const toml::key& key, const toml::node& value) {
      checkPlace(key.source(), lines);
      readEverything(value, lines);
    });
  } else if (const toml::array* a = node.as_array()) {
    for (const toml::node& element : *a) readEverything(element, lines);
  } else {
    // As scene/reader.cpp reads values: numbers as double, never value<std::int64_t>(), which in
    // toml++ 3.3 casts a float to int64_t before checking its range (UB for 3.3e57:
    // corpus/toml_scene/tomlpp_value_int64_from_huge_float).
    (void)node.value<double>();
    (void)node.value<std::string_view>();
    (void)node.value<bool>();
  }
}

void loadScene(std::string_view text) {
  if (const auto problem = opensim::scene::findTomlTextProblem(text)) {
    if (problem->line < 1 || problem->column < 1 || problem->message.empty()) std::abort();
    return;  // the scene layer's error, naming the line and column
  }
  const toml::table table = toml::parse(text, std::string_view{"scene.toml"});
  const auto lines = static_cast<std::uint32_t>(std::count(text.begin(), text.end(), '\n') + 1);
  readEverything(table, lines);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = opensim::fuzz::asText(data, size);
  try {
    loadScene(text);
  } catch (const toml::parse_error& e) {
    if (e.source().begin.line == 0 || e.description().empty()) std::abort();
  }
  return 0;
}
