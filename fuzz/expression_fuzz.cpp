// The expression compiler's engine: muParser compiling and evaluating a formula over the
// variables a scene's expressions see (t, x, y, z, vx, vy, vz), as the scene/ layer does.
// Allowed outcomes: a value (any double, NaN included) or mu::ParserError.
// To fuzz the project's compiler once scene/ is on main, replace compileAndEvaluate() with it.
#include <muParser.h>

#include <cstdint>
#include <string>
#include <utility>

#include "fuzz/fuzz_input.h"

namespace {

void compileAndEvaluate(const std::string& formula) {
  static double t, x, y, z, vx, vy, vz;
  static mu::Parser parser = [] {  // one parser, as a scene compiles its formulas with one
    mu::Parser p;
    for (auto [name, variable] : {std::pair{"t", &t},
                                  {"x", &x},
                                  {"y", &y},
                                  {"z", &z},
                                  {"vx", &vx},
                                  {"vy", &vy},
                                  {"vz", &vz}}) {
      p.DefineVar(name, variable);
    }
    return p;
  }();
  t = 0.5, x = 1, y = -2, z = 3, vx = 0, vy = 1e-3, vz = -1e300;
  parser.SetExpr(formula);
  (void)parser.Eval();
  t = 2;  // a second evaluation runs the compiled bytecode
  int results = 0;
  (void)parser.Eval(results);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;  // formulas are one line; long ones only slow the search
  try {
    compileAndEvaluate(std::string(opensim::fuzz::asText(data, size)));
  } catch (const mu::Parser::exception_type&) {
  }
  return 0;
}
