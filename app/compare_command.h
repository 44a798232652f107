// `opensim compare EXPECTED ACTUAL`: the image comparison of image/compare.h as a
// command, for two image files or two folders of them (paired by relative path).
// Exit 0 when they match, 1 when they differ, 2 on error (missing file, not an image,
// different sizes, bad option), each error said on stderr naming the file.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

#include "image/compare.h"

namespace CLI {
class App;
}

namespace opensim::demos {

struct CompareCommandArgs {
  std::string expected, actual;   // two image files, or two folders
  image::CompareOptions options;  // thresholds and metric (idiff's defaults)
  std::string diffPath;           // a PNG (files) or a folder (folders); empty: none
  std::string reportDir;          // folder for the HTML report; empty: none
  double amplify = 10;            // difference image gain
  bool quiet = false;             // print only failures and errors
  bool json = false;              // print the result as one JSON object
};

// Runs the comparison; results go to `out`, errors to `err`. Returns the exit code.
int runCompare(const CompareCommandArgs& args, std::ostream& out, std::ostream& err);
int runCompare(const CompareCommandArgs& args);  // std::cout, std::cerr

// Adds the `compare` subcommand to app. When it is given, its callback runs the
// comparison and passes the exit code to setExit. A command-line error (unknown option,
// bad value) is CLI11's to report; map it to exit code 2 to keep "2 means error".
void addCompareCommand(CLI::App& app, std::function<void(int)> setExit);

}  // namespace opensim::demos
