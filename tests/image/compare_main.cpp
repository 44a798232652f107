// opensim_compare: `opensim compare` as a program of its own, for the tests and for use
// before the opensim program is built. Same arguments, same exit codes; command-line
// errors exit 2 like every other error.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <vector>

#include "app/compare_command.h"

int main(int argc, char** argv) {
  CLI::App app{"opensim_compare: compare two images or two folders of images"};
  int code = 2;
  opensim::demos::addCompareCommand(app, [&](int c) { code = c; });
  app.require_subcommand(1);
  std::vector<std::string> args{"compare"};  // the subcommand is implied
  args.insert(args.end(), argv + 1, argv + argc);
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int cli = app.exit(e);
    return cli == 0 ? 0 : 2;  // --help is not an error
  }
  return code;
}
