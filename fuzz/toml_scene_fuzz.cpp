// The scene format's first stage as scene/scene.cpp runs it: the text check that guards
// toml++ (scene/toml_text.h), then TOML through toml++, then every value read the way a
// scene loader reads it, written back and read again. Allowed outcomes: a problem with a
// line and column inside the input, a table, or toml::parse_error with a source position.

// toml++'s asserts off, as in the shipped shared library (built with NDEBUG): in 3.3.0 one
// (parser.inl:3037) fires before the check that raises parse_error, for a control character
// after '[' (corpus/toml_scene/assert_control_char_in_table_header).
#define TOML_ASSERT(expr) static_cast<void>(0)

#include <toml++/toml.h>

#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "fuzz/fuzz_input.h"
#include "scene/toml_text.h"

namespace {

void readEverything(const toml::node& node) {
  if (const toml::table* t = node.as_table()) {
    t->for_each([](const toml::key& key, const toml::node& value) {
      (void)key.source();
      readEverything(value);
    });
  } else if (const toml::array* a = node.as_array()) {
    for (const toml::node& element : *a) readEverything(element);
  } else {
    (void)node.value<double>();
    (void)node.value<std::int64_t>();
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
  readEverything(table);
  std::ostringstream out;
  out << table;  // writing it back, as a scene dump would
  if (opensim::scene::findTomlTextProblem(out.str())) return;
  const toml::table again = toml::parse(out.str(), std::string_view{"scene.toml (written back)"});
  (void)again;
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
