#include "app/export.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "base/output_file.h"
#include "demos/params.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

// The columns after position and velocity, one fact for both formats.
struct Attribute {
  const char* name;
  double (*value)(const sim::ParticleSystem&, int);
};
constexpr Attribute kAttributes[] = {
    {"mass", [](const sim::ParticleSystem& p, int i) { return p.mass(i); }},
    {"charge", [](const sim::ParticleSystem& p, int i) { return p.charge(i); }},
    {"lifetime", [](const sim::ParticleSystem& p, int i) { return p.lifetime(i); }},
    {"blocked", [](const sim::ParticleSystem& p, int i) { return p.isBlocked(i) ? 1.0 : 0.0; }},
};
constexpr const char* kVectorColumns[] = {"x", "y", "z", "vx", "vy", "vz"};

void writeCsv(std::ostream& out, const sim::ParticleSystem& p) {
  out << "id,t";
  for (const char* c : kVectorColumns) out << ',' << c;
  for (const auto& a : kAttributes) out << ',' << a.name;
  out << '\n';
  char buf[32];
  for (int i = 0; i < p.size(); ++i) {
    out << i;
    auto put = [&](double v) {
      std::snprintf(buf, sizeof buf, ",%.17g", v);
      out << buf;
    };
    put(p.time());
    for (int k = 0; k < 3; ++k) put(p.positions()(k, i));
    for (int k = 0; k < 3; ++k) put(p.velocities()(k, i));
    for (const auto& a : kAttributes) put(a.value(p, i));
    out << '\n';
  }
}

void writePly(std::ostream& out, const sim::ParticleSystem& p) {
  out << "ply\nformat binary_little_endian 1.0\ncomment OpenSIM particles at t = " << p.time()
      << "\nelement vertex " << p.size() << '\n';
  for (const char* c : kVectorColumns) out << "property float " << c << '\n';
  for (const auto& a : kAttributes) out << "property float " << a.name << '\n';
  out << "end_header\n";
  std::vector<float> row;
  for (int i = 0; i < p.size(); ++i) {
    row.clear();
    for (int k = 0; k < 3; ++k) row.push_back(float(p.positions()(k, i)));
    for (int k = 0; k < 3; ++k) row.push_back(float(p.velocities()(k, i)));
    for (const auto& a : kAttributes) row.push_back(float(a.value(p, i)));
    out.write(reinterpret_cast<const char*>(row.data()),
              std::streamsize(row.size() * sizeof(float)));
  }
}

}  // namespace

ExportFormat parseExportFormat(const std::string& text) {
  if (text.empty()) return ExportFormat::None;
  if (text == "csv") return ExportFormat::Csv;
  if (text == "ply") return ExportFormat::Ply;
  throw ParamError("--export: expected csv or ply, got '" + text + "'");
}

fs::path exportFrame(ExportFormat format, const fs::path& folder, const std::string& scene,
                     int frame, const sim::ParticleSystem& particles) {
  char name[32];
  std::snprintf(name, sizeof name, "_%05d.%s", frame, format == ExportFormat::Csv ? "csv" : "ply");
  const fs::path path = folder / (scene + name);
  std::ostringstream out(std::ios::binary);  // one frame at a time, through the writer
  format == ExportFormat::Csv ? writeCsv(out, particles) : writePly(out, particles);
  base::writeFileAtomic(path, out.view());
  return path;
}

}  // namespace opensim::demos
