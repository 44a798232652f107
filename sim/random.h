// Random numbers that are the same on every platform. The standard library's distributions
// (std::uniform_real_distribution, std::normal_distribution, ...) are left by the C++
// standard to each library, so a seed would give other particles under libc++ or MSVC. Here
// the generator (xoshiro256**, seeded through SplitMix64) and every distribution are written
// with integer arithmetic, IEEE +, -, *, / and sqrt only (no libm log/sin/cos, whose last bit
// differs between libraries); random.cpp is compiled without floating-point contraction.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace opensim::sim {

class Random {
 public:
  using State = std::array<std::uint64_t, 4>;

  // `stream` gives independent sequences for one seed (e.g. one per emitter or thread).
  explicit Random(std::uint64_t seed = 0, std::uint64_t stream = 0);

  std::uint64_t next();  // 64 uniform bits

  double uniform();                      // [0, 1), multiples of 2^-53
  double uniform(double lo, double hi);  // lo + (hi - lo) u
  // Integer uniform in [lo, hi] inclusive, exactly unbiased (Lemire's rejection); lo <= hi.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi);
  double normal(double mean = 0, double sd = 1);  // Marsaglia's polar method

  Eigen::Vector3d onSphere();  // uniform on the unit sphere (Marsaglia 1972)
  Eigen::Vector3d inSphere();  // uniform in the unit ball
  Eigen::Vector2d inDisc();    // uniform in the unit disc
  Eigen::Vector3d inBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
  // A unit direction uniform over the solid angle within `halfAngle` (radians, [0, pi]) of
  // `axis` (any length > 0).
  Eigen::Vector3d inCone(const Eigen::Vector3d& axis, double halfAngle);

  // The whole state, for checkpoints: setState(state()) continues the same sequence.
  const State& state() const { return s_; }
  void setState(const State& s) { s_ = s; }

 private:
  State s_;
};

// The portable arithmetic the distributions use, exposed for tests and for callers that need
// the same bits everywhere: natural log (x > 0, within 2 ulp of libm) and cosine (within
// 2^-52 (1 + |x|)).
double portableLog(double x);
double portableCos(double x);

}  // namespace opensim::sim
