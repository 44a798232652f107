// Checkpoints: a demo's whole simulation state at a frame, so a chunk of a render starts
// there without replaying the frames before it, and an interrupted render resumes.
// A file is "OSIMCKPT", a format version, the demo, the run's identity (its parameters and
// fps: a checkpoint of another run is refused), the frame, the demo's state bytes, and a
// 64-bit FNV-1a checksum of everything before it. Doubles are stored as their IEEE bits
// (little-endian), so a restored state is the saved one bit for bit.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace opensim::demos {

class Trail;

// A checkpoint that cannot be used: what() names the file and what is wrong with it.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  void u64(std::uint64_t value);
  void f64(double value);
  void boolean(bool value) { u64(value ? 1 : 0); }
  void doubles(const double* values, std::size_t count);  // the count, then the values
  void matrix(const Eigen::Matrix3Xd& m) { doubles(m.data(), std::size_t(m.size())); }
  void vector(const Eigen::VectorXd& v) { doubles(v.data(), std::size_t(v.size())); }
  void vector(const std::vector<double>& v) { doubles(v.data(), v.size()); }
  void text(const std::string& text);  // the length, then the bytes
  void trail(const Trail& trail);      // its points, oldest first
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what a StateWriter wrote, in the same order; a short or mismatched state throws
// CheckpointError naming `what` (the file).
class StateReader {
 public:
  StateReader(std::string bytes, std::string what) : bytes_(std::move(bytes)), what_(what) {}
  std::uint64_t u64();
  double f64();
  bool boolean() { return u64() != 0; }
  std::vector<double> doubles();
  // Exactly `count` doubles (a checkpoint of another particle count is refused).
  std::vector<double> doubles(std::size_t count, const char* field);
  void matrix(Eigen::Matrix3Xd& m, const char* field);  // m keeps its size
  void vector(Eigen::VectorXd& v, const char* field);
  std::string text();
  void trail(Trail& trail);  // records the saved points into `trail`
  // Throws unless everything was read.
  void finish() const;
  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::string bytes_, what_;
  std::size_t at_ = 0;
};

struct Checkpoint {
  static constexpr std::uint32_t kVersion = 1;
  std::string demo;  // the demo's name
  std::string run;   // the run's identity: resolved parameters and fps
  int frame = 0;     // the state shows this frame (after `frame` steps of 1 / fps)
  std::string state;
};

// Written through base::writeFileAtomic: a file under the name is always complete.
void writeCheckpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
// Throws CheckpointError naming the file: not a checkpoint, another version, a bad checksum.
Checkpoint readCheckpoint(const std::filesystem::path& file);

}  // namespace opensim::demos
