// Small output helpers of the report: number formatting, CSV fields and
// the gnuplot work-precision plots.
#pragma once

#include <filesystem>
#include <span>
#include <string>

#include "analysis/cases.h"
#include "analysis/sweep.h"
#include "base/output_file.h"

namespace opensim::analysis {

// Every report file goes through the one output writer (base/output_file.h); it throws
// base::OutputError (a std::runtime_error) naming the file and errno.
using base::writeFileAtomic;

// printf-style formatting of one number ("%.3g" by default); "inf" and "nan" spelled out.
std::string number(double value, const char* format = "%.3g");
// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string csvField(const std::string& text);

// True when `gnuplot` runs (gnuplot --version succeeds).
bool gnuplotAvailable();
// Writes dir/<case>.dat and dir/<case>.gp and runs gnuplot on them, giving dir/<case>.png:
// error against wall time and against force evaluations, log-log, one line per method.
// Throws std::runtime_error with gnuplot's own message when it fails, and a clear one when
// gnuplot is missing.
void plotWorkPrecision(const HardCase& hardCase, std::span<const SweepPoint> points,
                       const std::filesystem::path& dir);

// text as a gnuplot single-quoted string.
std::string gnuplotString(const std::string& text);
// Writes dir/<name>.gp (a script whose output is '<name>.png.tmp') and runs gnuplot on it in
// dir; the picture reaches dir/<name>.png through the output writer. Throws
// std::runtime_error with gnuplot's message when it fails, or when gnuplot is missing.
void runGnuplot(const std::filesystem::path& dir, const std::string& name,
                const std::string& script);

}  // namespace opensim::analysis
