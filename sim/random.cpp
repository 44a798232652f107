#include "sim/random.h"

#include <algorithm>
#include <cmath>

namespace opensim::sim {
namespace {

std::uint64_t splitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

// The 128-bit product a * b as (high, low), from 32-bit halves (no compiler extension).
void multiply(std::uint64_t a, std::uint64_t b, std::uint64_t& hi, std::uint64_t& lo) {
  const std::uint64_t a0 = a & 0xffffffffu, a1 = a >> 32, b0 = b & 0xffffffffu, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t middle = (p00 >> 32) + (p01 & 0xffffffffu) + (p10 & 0xffffffffu);
  lo = a * b;
  hi = p11 + (p01 >> 32) + (p10 >> 32) + (middle >> 32);
}

}  // namespace

Random::Random(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed;
  if (stream != 0) {
    std::uint64_t y = stream;
    x ^= splitMix64(y);
  }
  for (auto& word : s_) word = splitMix64(x);
}

std::uint64_t Random::next() {  // xoshiro256** 1.0 (Blackman and Vigna)
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Random::uniform() {
  return double(next() >> 11) * 0x1.0p-53;
}

double Random::uniform(double lo, double hi) {
  return lo + (hi - lo) * uniform();
}

std::int64_t Random::uniformInt(std::int64_t lo, std::int64_t hi) {
  const std::uint64_t range = std::uint64_t(hi) - std::uint64_t(lo) + 1;
  if (range == 0) return std::int64_t(next());  // the whole 64-bit range
  std::uint64_t high, low;
  multiply(next(), range, high, low);
  if (low < range) {
    const std::uint64_t threshold = (0 - range) % range;
    while (low < threshold) multiply(next(), range, high, low);
  }
  return std::int64_t(std::uint64_t(lo) + high);
}

double Random::normal(double mean, double sd) {
  double u, v, s;
  do {
    u = uniform(-1, 1);
    v = uniform(-1, 1);
    s = u * u + v * v;
  } while (s >= 1 || s == 0);
  return mean + sd * (u * std::sqrt(-2 * portableLog(s) / s));  // the partner v ... is dropped
}

Eigen::Vector2d Random::inDisc() {
  double u, v;
  do {
    u = uniform(-1, 1);
    v = uniform(-1, 1);
  } while (u * u + v * v > 1);
  return {u, v};
}

Eigen::Vector3d Random::inSphere() {
  double x, y, z;
  do {
    x = uniform(-1, 1);
    y = uniform(-1, 1);
    z = uniform(-1, 1);
  } while (x * x + y * y + z * z > 1);
  return {x, y, z};
}

Eigen::Vector3d Random::onSphere() {
  double u, v, s;
  do {
    u = uniform(-1, 1);
    v = uniform(-1, 1);
    s = u * u + v * v;
  } while (s >= 1);
  const double f = 2 * std::sqrt(1 - s);
  return {u * f, v * f, 1 - 2 * s};
}

Eigen::Vector3d Random::inBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const double x = uniform(lo.x(), hi.x());
  const double y = uniform(lo.y(), hi.y());
  const double z = uniform(lo.z(), hi.z());
  return {x, y, z};
}

Eigen::Vector3d Random::inCone(const Eigen::Vector3d& axis, double halfAngle) {
  // z uniform in [cos(halfAngle), 1] (Archimedes: equal heights, equal areas), azimuth from a
  // point in the disc so no sine or cosine of a random angle is needed.
  const double cosMax = portableCos(halfAngle);
  const double z = cosMax + (1 - cosMax) * uniform();
  double a, b, s;
  do {
    a = uniform(-1, 1);
    b = uniform(-1, 1);
    s = a * a + b * b;
  } while (s > 1 || s == 0);
  const double r = std::sqrt(std::max(0.0, 1 - z * z)) / std::sqrt(s);
  const double lx = r * a, ly = r * b;
  // An orthonormal basis about the axis (Duff et al. 2017, branch on the sign only).
  const double len = std::sqrt(axis.x() * axis.x() + axis.y() * axis.y() + axis.z() * axis.z());
  const double nx = axis.x() / len, ny = axis.y() / len, nz = axis.z() / len;
  const double sign = nz >= 0 ? 1.0 : -1.0;
  const double c = -1 / (sign + nz), d = nx * ny * c;
  const Eigen::Vector3d t1(1 + sign * nx * nx * c, sign * d, -sign * nx);
  const Eigen::Vector3d t2(d, sign + ny * ny * c, -ny);
  return {lx * t1.x() + ly * t2.x() + z * nx, lx * t1.y() + ly * t2.y() + z * ny,
          lx * t1.z() + ly * t2.z() + z * nz};
}

double portableLog(double x) {
  // x = m 2^e with m in [sqrt(1/2), sqrt(2)); log m = 2 atanh(f), f = (m - 1)/(m + 1), |f| <
  // 0.172, so the odd series to f^23 is below 1e-18. ln 2 split so e ln2_hi is exact (fdlibm).
  int e;
  double m = std::frexp(x, &e);
  if (m < 0.70710678118654752440) {
    m *= 2;
    --e;
  }
  const double f = (m - 1) / (m + 1), f2 = f * f;
  double series = 1.0 / 23;
  for (int k = 21; k >= 1; k -= 2) series = 1.0 / k + f2 * series;
  const double ln2Hi = 6.93147180369123816490e-01, ln2Lo = 1.90821492927058770002e-10;
  return e * ln2Hi + (e * ln2Lo + 2 * f * series);
}

double portableCos(double x) {
  // Reduced to [0, pi/2] by period and symmetry, then cos x = 1 - 2 sin^2(x/2) with the
  // sine's Taylor series on [0, pi/4] (terms to y^23/23!, far below 1e-18).
  const double pi = 3.14159265358979323846;
  x = std::abs(x);
  x -= 2 * pi * std::floor(x / (2 * pi));
  if (x > pi) x = 2 * pi - x;
  const double sign = x > pi / 2 ? -1.0 : 1.0;
  if (sign < 0) x = pi - x;
  const double y = x / 2, y2 = y * y;
  double series = 1;
  for (int k = 23; k >= 3; k -= 2) series = 1 - y2 / (double(k) * (k - 1)) * series;
  const double s = y * series;
  return sign * (1 - 2 * s * s);
}

}  // namespace opensim::sim
