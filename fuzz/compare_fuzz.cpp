// `opensim compare` (app/compare_command.cpp, image/compare*): the option parsing,
// validation and the comparison of two images, through the command as a user calls it.
// Input: line 1 = options (split at spaces, after "compare expected.png actual.png"), the
// rest = the expected PNG, then optionally "\n--actual--\n" and the actual PNG (else the
// same bytes). Allowed outcomes: an exit code 0, 1 or 2, or CLI11's parse error (exit 2).
// Arguments with '/' or ".." are dropped, so --diff/--report write inside the scratch folder.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "app/compare_command.h"
#include "fuzz/fuzz_input.h"

namespace {

std::vector<std::string> splitOptions(std::string_view line) {
  std::vector<std::string> words;
  std::istringstream in{std::string(line)};
  for (std::string w; in >> w;) {
    if (w.find('/') == std::string::npos && w.find("..") == std::string::npos) words.push_back(w);
  }
  return words;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  opensim::fuzz::silenceStreams();
  if (::chdir(opensim::fuzz::scratchDir().c_str()) != 0) std::abort();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input = opensim::fuzz::asText(data, size);
  const std::size_t eol = std::min(input.find('\n'), input.size());
  const std::string_view images = input.substr(std::min(eol + 1, input.size()));
  constexpr std::string_view kMarker = "\n--actual--\n";
  const std::size_t split = images.find(kMarker);
  opensim::fuzz::writeInput("expected.png", images.substr(0, split));
  opensim::fuzz::writeInput("actual.png", split == std::string_view::npos
                                              ? images
                                              : images.substr(split + kMarker.size()));

  std::vector<std::string> args = splitOptions(input.substr(0, eol));
  args.insert(args.begin(), {"compare", "expected.png", "actual.png"});
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  CLI::App app{"compare fuzz"};
  int code = -1;
  opensim::demos::addCompareCommand(app, [&](int c) { code = c; });
  app.require_subcommand(1);
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    code = 2;
  }
  if (code < 0 || code > 2) std::abort();  // the callback ran, with a documented code
  return 0;
}
