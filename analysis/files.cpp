#include "analysis/files.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace opensim::analysis {
namespace fs = std::filesystem;

std::string number(double value, const char* format) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

bool gnuplotAvailable() {
  return std::system("gnuplot --version > /dev/null 2>&1") == 0;
}

namespace {

std::string quoted(const std::string& text) {  // for gnuplot's single-quoted strings
  std::string out;
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return "'" + out + "'";
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void plotWorkPrecision(const HardCase& hardCase, std::span<const SweepPoint> points,
                       const fs::path& dir) {
  if (!gnuplotAvailable()) {
    throw std::runtime_error(
        "gnuplot was not found on the PATH (or does not run): it draws the work-precision "
        "plots. Install it (Debian: apt-get install gnuplot-nox, listed in "
        "scripts/install-deps.sh) and run again; the CSV files and README.md are written "
        "already");
  }
  fs::create_directories(dir);
  const std::string name = hardCase.name;
  // One data block per method with a plottable point: seconds, evaluations, error.
  std::ostringstream data;
  std::vector<std::string> blocks;
  for (const std::string& label : labels(points, name)) {
    std::ostringstream rows;
    int count = 0;
    for (const SweepPoint& p : series(points, name, label)) {
      const RunResult& r = p.result;
      if (!r.stable || !(r.error > 0.0) || !(r.seconds > 0.0)) continue;
      rows << number(r.seconds, "%.6g") << ' ' << r.evaluations << ' ' << number(r.error, "%.6g")
           << '\n';
      ++count;
    }
    if (count == 0) continue;
    data << "# " << label << "\n" << rows.str() << "\n\n";
    blocks.push_back(label);
  }
  writeFileAtomic(dir / (name + ".dat"), data.str());

  std::ostringstream gp;
  gp << "# Work-precision plot of " << name << "; run `gnuplot " << name << ".gp` in this folder.\n"
     << "set terminal pngcairo size 1400,560 font ',10'\n"
     << "set output " << quoted(name + ".png.tmp") << "\n"
     << "set multiplot layout 1,2 title " << quoted(name + ": " + hardCase.description) << "\n"
     << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset grid\n"
     << "set key bottom left font ',9'\nset ylabel " << quoted("error: " + hardCase.errorMeasure)
     << "\n";
  const auto plotAgainst = [&](int column, const std::string& xlabel) {
    gp << "set xlabel " << quoted(xlabel) << "\nplot ";
    for (size_t i = 0; i < blocks.size(); ++i) {
      gp << (i ? ", \\\n     " : "") << quoted(name + ".dat") << " index " << i << " using "
         << column << ":3 with linespoints pt " << (i % 13) + 1 << " title " << quoted(blocks[i]);
    }
    gp << "\n";
  };
  if (blocks.empty()) {
    gp << "set label 1 'no stable run' at graph 0.4, 0.5\nplot [1:10] [1:10] NaN notitle\n";
  } else {
    plotAgainst(1, "wall time (s)");
    plotAgainst(2, "force evaluations");
  }
  gp << "unset multiplot\n";
  runGnuplot(dir, name, gp.str());
}

std::string gnuplotString(const std::string& text) {
  return quoted(text);
}

void runGnuplot(const fs::path& dir, const std::string& name, const std::string& script) {
  if (!gnuplotAvailable()) {
    throw std::runtime_error("gnuplot was not found on the PATH (or does not run): it draws " +
                             name +
                             ".png. Install it (Debian: apt-get install gnuplot-nox, listed in "
                             "scripts/install-deps.sh) and run again");
  }
  fs::create_directories(dir);
  writeFileAtomic(dir / (name + ".gp"), script);
  const fs::path log = dir / (name + ".gnuplot.log");
  const std::string command = "cd " + quoted(dir.string()) + " && gnuplot " + quoted(name + ".gp") +
                              " > " + quoted(log.filename().string()) + " 2>&1";
  const int status = std::system(command.c_str());
  const std::string messages = readAll(log);
  fs::remove(log);
  if (status != 0) {
    throw std::runtime_error("gnuplot failed on " + (dir / (name + ".gp")).string() + ": " +
                             messages);
  }
  // gnuplot writes the picture itself; it reaches its final name through the output writer.
  const fs::path drawn = dir / (name + ".png.tmp");
  std::ifstream in(drawn, std::ios::binary);
  if (!in) throw std::runtime_error("gnuplot wrote no " + drawn.string());
  const std::string png{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  in.close();
  std::error_code ec;
  fs::remove(drawn, ec);
  writeFileAtomic(dir / (name + ".png"), png);
}

}  // namespace opensim::analysis
