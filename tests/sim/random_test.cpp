// sim::Random gives the same numbers everywhere: the first values of the generator and of
// every distribution are pinned to those of an independent transcription
// (tests/sim/random_reference.py), and each distribution is checked for its shape.
#include "sim/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace opensim::sim {
namespace {

void expectBits(const Eigen::VectorXd& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), Eigen::Index(expected.size()));
  for (size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(actual[Eigen::Index(i)], expected[i]) << "component " << i;
}

TEST(RandomPinned, GeneratorAndStreams) {
  Random r(42);
  for (std::uint64_t v :
       {0x15780b2e0c2ec716ull, 0x6104d9866d113a7eull, 0xae17533239e499a1ull, 0xecb8ad4703b360a1ull})
    EXPECT_EQ(r.next(), v);
  Random s(42, 7);
  EXPECT_EQ(s.next(), 0x24bfb39aeb008c15ull);
  EXPECT_EQ(s.next(), 0xd858489e7fc02496ull);
}

TEST(RandomPinned, Uniform) {
  Random r(42);
  for (double v : {0x1.5780b2e0c2ec0p-4, 0x1.84136619b444ep-2, 0x1.5c2ea66473c93p-1})
    EXPECT_EQ(r.uniform(), v);
  Random q(42);
  for (double v : {-0x1.2a1fd347cf450p+1, 0x1.04d9866d11380p-5, 0x1.385d4cc8e7926p+1})
    EXPECT_EQ(q.uniform(-3, 5), v);
}

TEST(RandomPinned, UniformInt) {
  Random r(42);
  for (int v : {0, 3, 6, 9, 9, 7, 7, 8, 7, 5, 6, 2}) EXPECT_EQ(r.uniformInt(0, 9), v);
  Random q(42);
  for (int v : {-5, -2, 1, 3, 3, 1, 1, 2, 1, 0, 1, -3}) EXPECT_EQ(q.uniformInt(-5, 3), v);
}

TEST(RandomPinned, Normal) {
  Random r(42);
  for (double v : {-0x1.73d2feb0fb377p-1, 0x1.c5e21f7812a4ep-3, 0x1.db514bfac5b4ep-2})
    EXPECT_EQ(r.normal(), v);
}

TEST(RandomPinned, Shapes) {
  Random a(42), b(42), c(42), d(42), e(42);
  expectBits(a.onSphere(), {-0x1.a90bdefd41b2ep-1, -0x1.ee71655630bedp-3, -0x1.014b25af417bcp-1});
  expectBits(b.inSphere(), {-0x1.aa1fd347cf450p-1, -0x1.efb267992eec8p-3, 0x1.70ba9991cf24cp-2});
  expectBits(c.inDisc(), {-0x1.aa1fd347cf450p-1, -0x1.efb267992eec8p-3});
  expectBits(d.inBox({-1, 0, 2}, {1, 10, 3}),
             {-0x1.aa1fd347cf450p-1, 0x1.e5183fa021562p+1, 0x1.570ba9991cf25p+1});
  expectBits(e.inCone({0, 1, 0}, 0.5),
             {-0x1.06d9ca6a891e8p-2, 0x1.c6941fedeab68p-1, -0x1.870c512dea81bp-2});
}

TEST(RandomPinned, PortableLogAndCos) {
  EXPECT_EQ(portableLog(0.5), -0x1.62e42fefa39efp-1);
  EXPECT_EQ(portableLog(3.0), 0x1.193ea7aad030bp+0);
  EXPECT_EQ(portableLog(1e-300), -0x1.5963447f87fb5p+9);
  EXPECT_EQ(portableCos(0.5), 0x1.c1528065b7d50p-1);
  EXPECT_EQ(portableCos(3.0), -0x1.fae04be85e5d3p-1);
}

// The portable functions agree with libm to rounding: log within 2 ulp, cos within
// 2^-52 (1 + |x|) (the reduction by 2 pi loses |x| / 2 pi times 2 pi's rounding).
TEST(RandomArithmetic, CloseToLibm) {
  Random r(1);
  for (int i = 0; i < 100000; ++i) {
    const double x = std::ldexp(0.5 + r.uniform(), int(r.uniformInt(-1000, 1000)));
    const double ulp = std::nextafter(std::abs(std::log(x)), INFINITY) - std::abs(std::log(x));
    ASSERT_LE(std::abs(portableLog(x) - std::log(x)), 2 * ulp) << x;
    const double a = r.uniform(-20, 20);
    ASSERT_NEAR(portableCos(a), std::cos(a), 0x1p-52 * (1 + std::abs(a))) << a;
  }
}

TEST(RandomState, SetStateContinuesTheSequence) {
  Random r(9);
  r.next();
  const Random::State saved = r.state();
  const double expected = r.normal();
  Random other(0);
  other.setState(saved);
  EXPECT_EQ(other.normal(), expected);
}

// Statistics over 200,000 draws: each moment within 5 standard errors.
TEST(RandomShape, MomentsAndSupports) {
  const int n = 200000;
  const double z = 5 / std::sqrt(double(n));
  Random r(3);
  double sum = 0, sumSq = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal(2, 3);
    sum += x;
    sumSq += x * x;
  }
  const double mean = sum / n, var = sumSq / n - mean * mean;
  EXPECT_NEAR(mean, 2, 3 * z);
  EXPECT_NEAR(var, 9, 9 * std::sqrt(2.0) * z);

  std::vector<int> counts(7, 0);
  for (int i = 0; i < n; ++i) {
    const auto k = r.uniformInt(-3, 3);
    ASSERT_GE(k, -3);
    ASSERT_LE(k, 3);
    ++counts[size_t(k + 3)];
  }
  for (int c : counts) EXPECT_NEAR(c, n / 7.0, 5 * std::sqrt(n / 7.0));

  Eigen::Vector3d meanDir = Eigen::Vector3d::Zero();
  double meanR3 = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d s = r.onSphere();
    ASSERT_NEAR(s.norm(), 1, 1e-15);
    meanDir += s / n;
    const Eigen::Vector3d b = r.inSphere();
    ASSERT_LE(b.norm(), 1);
    meanR3 += b.squaredNorm() * b.norm() / n;  // r^3 is uniform on [0, 1] in a ball
  }
  EXPECT_LT(meanDir.norm(), 3 * z);
  EXPECT_NEAR(meanR3, 0.5, z);

  // In a cone of half-angle 0.5 about (1, 2, -2): every direction within it, cos uniform.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -2).normalized();
  double meanCos = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = r.inCone({1, 2, -2}, 0.5);
    ASSERT_NEAR(d.norm(), 1, 1e-14);
    ASSERT_GE(d.dot(axis), std::cos(0.5) - 1e-14);
    meanCos += d.dot(axis) / n;
  }
  EXPECT_NEAR(meanCos, (1 + std::cos(0.5)) / 2, z);
}

}  // namespace
}  // namespace opensim::sim
