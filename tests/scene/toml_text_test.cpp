// The check before toml++ (scene/toml_text.h): toml++ 3.3 reached an "unreachable" point
// (found by fuzz_toml_scene: a Cyrillic letter as a bare value) on non-ASCII code points
// outside strings. Those, invalid UTF-8, and the places inside strings toml++ tests for
// whitespace, are errors at FILE:LINE:COL; non-ASCII text in value strings and comments
// still reads.
#include "scene/toml_text.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "tests/scene/scene_test_support.h"

namespace opensim::scene {
namespace {
using testing::errorsOf;

std::string problemAt(const std::string& text) {
  const auto p = findTomlTextProblem(text);
  return p ? std::to_string(p->line) + ":" + std::to_string(p->column) + " " + p->message : "";
}

TEST(TomlText, NonAsciiOutsideStringsAndCommentsIsAnErrorAtItsPlace) {
  // The fuzzer's input, cut to the first line toml++ mis-handled.
  EXPECT_EQ(problemAt("title = \xD0\x93itera\n").substr(0, 16), "1:9 U+0413 outsi");
  EXPECT_EQ(problemAt("a = 1\nb = 2\xC3\xA9\n").substr(0, 4), "2:6 ");
  EXPECT_NE(problemAt("[t\xC3\xA9]\n").find("outside a string"), std::string::npos);
}

TEST(TomlText, InvalidUtf8IsAnErrorNamingTheByte) {
  for (const std::string bad : {"t = \"\x95\"", "t = \"\xC0\xAF\"", "t = \"\xED\xA0\x80\"",
                                "t = \"\xF4\x90\x80\x80\"", "t = \"\xE2\x82\""}) {
    const std::string p = problemAt(bad);
    EXPECT_EQ(p.substr(0, 9), "1:6 byte ") << p;
    EXPECT_NE(p.find("is not UTF-8"), std::string::npos) << p;
  }
}

TEST(TomlText, NonAsciiInKeysAndAfterBackslashesIsAnError) {
  EXPECT_NE(problemAt("\"k\xC3\xA9y\" = 1\n").find("in a key"), std::string::npos);
  EXPECT_NE(problemAt("[a.\"\xC3\xA9\"]\n").find("in a key"), std::string::npos);
  EXPECT_NE(problemAt("t = { \"\xC3\xA9\" = 1 }\n").find("in a key"), std::string::npos);
  EXPECT_NE(problemAt("t = \"\\\xC3\xA9\"\n").find("after a backslash"), std::string::npos);
  EXPECT_NE(problemAt("t = \"\"\"a \\\n  \xC3\xA9\"\"\"\n").find("line-ending backslash"),
            std::string::npos);
}

TEST(TomlText, NonAsciiInValueStringsAndCommentsReads) {
  for (const std::string good : {"title = \"Pendule de Foucault \xC3\xA9\" # \xD0\x93\n",
                                 "t = '\xD0\x93'\nu = [\"\xC3\xA9\", { k = \"\xC3\xA9\" }]\n",
                                 "t = \"\"\"\n\xD0\x93\n\"\"\"\nu = '''\xC3\xA9'''\n",
                                 "\xEF\xBB\xBFt = 1\n", "t = \"\"\"a \\\n  b\xC3\xA9\"\"\"\n"})
    EXPECT_EQ(problemAt(good), "") << good;
}

TEST(TomlText, ASceneFileWithAProblemNamesFileLineAndColumn) {
  const std::string e = errorsOf("cyrillic", "title = \"ball\"\nsection = \xD0\x93\n");
  EXPECT_NE(e.find("cyrillic.toml:2:11"), std::string::npos) << e;
  EXPECT_NE(e.find("U+0413"), std::string::npos) << e;
  EXPECT_EQ(errorsOf("accented",
                     "title = \"ball \xC3\xA9\" # caf\xC3\xA9\n[sets.ball]\n"
                     "kind = \"list\"\npositions = [[0, 10, 0]]\n"),
            "");
}

// fuzz/corpus/toml_scene/tomlpp_formatter_float_to_unsigned: toml++ 3.3's formatter converts
// log10(0.03) < 0 to size_t when it writes this file's `g = [0.0, -0.03, 0.0]` back. The scene
// layer is built without toml++'s formatters (scene/CMakeLists.txt), so nothing here can print
// a node through it; the file reads to errors at their places.
TEST(TomlText, TheFormatterCrashInputReadsToErrorsAtTheirPlaces) {
  static_assert(!TOML_ENABLE_FORMATTERS, "the scene layer must not reach toml++'s formatter");
  std::ifstream in(OPENSIM_SOURCE_DIR "/fuzz/corpus/toml_scene/tomlpp_formatter_float_to_unsigned",
                   std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  ASSERT_NE(text.find("-0.03"), std::string::npos);
  const std::string e = errorsOf("formatter_input", text);
  EXPECT_NE(e.find("formatter_input.toml:2:11: fixedkd: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("formatter_input.toml:3:1: forces: expected a table"), std::string::npos) << e;
}

}  // namespace
}  // namespace opensim::scene
