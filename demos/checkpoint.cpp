#include "demos/checkpoint.h"

#include <bit>
#include <cstring>
#include <fstream>
#include <iterator>

#include "base/output_file.h"
#include "demos/drawing.h"
#include "sim/simulation.h"

namespace opensim::demos {
namespace {

constexpr char kMagic[] = "OSIMCKPT";
constexpr std::size_t kMagicSize = sizeof kMagic - 1;

void putU64(std::string& out, std::uint64_t value) {
  for (int b = 0; b < 8; ++b) out.push_back(char((value >> (8 * b)) & 0xff));
}

}  // namespace

void StateWriter::u64(std::uint64_t value) {
  putU64(bytes_, value);
}

void StateWriter::f64(double value) {
  putU64(bytes_, std::bit_cast<std::uint64_t>(value));
}

void StateWriter::doubles(const double* values, std::size_t count) {
  u64(count);
  for (std::size_t i = 0; i < count; ++i) f64(values[i]);
}

void StateWriter::text(const std::string& text) {
  u64(text.size());
  bytes_ += text;
}

void StateWriter::trail(const Trail& trail) {
  u64(std::uint64_t(trail.size()));
  for (int age = trail.size() - 1; age >= 0; --age)
    for (int k = 0; k < 3; ++k) u64(std::bit_cast<std::uint32_t>(trail.at(age)[k]));
}

void StateReader::fail(const std::string& why) const {
  throw CheckpointError(what_ + ": " + why);
}

std::uint64_t StateReader::u64() {
  if (bytes_.size() - at_ < 8) fail("the state ends early (at byte " + std::to_string(at_) + ")");
  std::uint64_t value = 0;
  for (int b = 0; b < 8; ++b) value |= std::uint64_t(std::uint8_t(bytes_[at_ + b])) << (8 * b);
  at_ += 8;
  return value;
}

double StateReader::f64() {
  return std::bit_cast<double>(u64());
}

std::vector<double> StateReader::doubles() {
  const std::uint64_t count = u64();
  if (count > (bytes_.size() - at_) / 8)
    fail("a list of " + std::to_string(count) + " is longer than the state");
  std::vector<double> values(count);
  for (auto& v : values) v = f64();
  return values;
}

std::vector<double> StateReader::doubles(std::size_t count, const char* field) {
  auto values = doubles();
  if (values.size() != count) {
    fail(std::string(field) + ": " + std::to_string(values.size()) + " values, expected " +
         std::to_string(count) + " (a checkpoint of another particle count?)");
  }
  return values;
}

void StateReader::matrix(Eigen::Matrix3Xd& m, const char* field) {
  const auto values = doubles(std::size_t(m.size()), field);
  std::copy(values.begin(), values.end(), m.data());
}

void StateReader::vector(Eigen::VectorXd& v, const char* field) {
  const auto values = doubles(std::size_t(v.size()), field);
  std::copy(values.begin(), values.end(), v.data());
}

std::string StateReader::text() {
  const std::uint64_t size = u64();
  if (size > bytes_.size() - at_)
    fail("a text of " + std::to_string(size) + " bytes is longer than the state");
  std::string out = bytes_.substr(at_, std::size_t(size));
  at_ += std::size_t(size);
  return out;
}

void StateReader::trail(Trail& trail) {
  const std::uint64_t count = u64();
  if (count > std::uint64_t(1) << 24) fail("a trail of " + std::to_string(count) + " points");
  for (std::uint64_t i = 0; i < count; ++i) {
    render::Vec3f x;
    for (int k = 0; k < 3; ++k) x[k] = std::bit_cast<float>(std::uint32_t(u64()));
    trail.record(x);
  }
}

void StateReader::finish() const {
  if (at_ != bytes_.size())
    fail(std::to_string(bytes_.size() - at_) + " bytes left over after the demo's state");
}

void writeCheckpoint(const std::filesystem::path& file, const Checkpoint& c) {
  StateWriter w;
  w.u64(Checkpoint::kVersion);
  w.text(c.demo);
  w.text(c.run);
  w.u64(std::uint64_t(c.frame));
  w.text(c.state);
  std::string out = std::string(kMagic, kMagicSize) + w.bytes();
  putU64(out, sim::fnv1a(out.data(), out.size()));
  base::writeFileAtomic(file, out);
}

Checkpoint readCheckpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw CheckpointError(file.string() + ": cannot be read");
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::string what = file.string();
  if (bytes.size() < kMagicSize + 16 || bytes.compare(0, kMagicSize, kMagic) != 0)
    throw CheckpointError(what + ": not an OpenSIM checkpoint (no OSIMCKPT header)");
  const std::size_t body = bytes.size() - 8;
  StateReader tail(bytes.substr(body), what);
  if (tail.u64() != sim::fnv1a(bytes.data(), body))
    throw CheckpointError(what + ": checksum mismatch (the file is damaged or incomplete)");
  StateReader r(bytes.substr(kMagicSize, body - kMagicSize), what);
  const std::uint64_t version = r.u64();
  if (version != Checkpoint::kVersion) {
    r.fail("format version " + std::to_string(version) + ", this program reads version " +
           std::to_string(Checkpoint::kVersion));
  }
  Checkpoint c;
  c.demo = r.text();
  c.run = r.text();
  c.frame = int(r.u64());
  c.state = r.text();
  r.finish();
  return c;
}

}  // namespace opensim::demos
