// An emitter: a pool of particles born at a rate (particles per second, keyframed) from a
// point, ball, box or disc that may move along keyframes, each with a velocity drawn from a
// cone, a sphere or a box and a lifetime, fixed or drawn; a particle whose life ends is
// parked (blocked, not drawn) for reuse, or born again at once (respawn). Emission runs
// between solver steps; the same seed gives the same particles on every platform
// (sim/random.h, one stream per emitter).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "sim/keyframes.h"
#include "sim/particle_system.h"
#include "sim/random.h"

namespace opensim::sim {

// How a drawn value spreads about its mean: uniform in mean +- spread, or normal with
// standard deviation `spread`.
enum class Spread { Uniform, Normal };

struct EmitterSpec {
  Keyframes<double> rate{100.0};  // particles per second
  int burst = 0;                  // particles born at once at `start`
  int capacity = 1000;            // most particles alive at once (the pool)
  double start = 0, stop = std::numeric_limits<double>::infinity();  // emission times (s)
  bool respawn = false;  // a particle that dies is born again at once (while emitting)

  double lifetime = 2, lifetimeSpread = 0;  // s (in life units when aging != 1)
  Spread lifetimeDistribution = Spread::Uniform;
  // Life lost per second: 1 counts lifetimes in seconds; the thesis's fireworks count a
  // life of [0, 1] "units" falling 0.01 a frame, 0.3 a second at 30 fps (thesis 5.2.4).
  double aging = 1;

  Keyframes<Eigen::Vector3d> position{Eigen::Vector3d::Zero()};
  enum class Shape { Point, Sphere, Box, Disc } shape = Shape::Point;
  double radius = 1;                               // sphere, disc (xz plane)
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // box sides

  enum class Velocity { Cone, Sphere, Box } velocity = Velocity::Cone;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitY();  // cone axis
  double angle = 0.5;                                    // cone half-angle, radians
  double speed = 10, speedSpread = 0;                    // cone, sphere
  Spread speedDistribution = Spread::Uniform;
  Eigen::Vector3d velocityMin = -Eigen::Vector3d::Ones(),
                  velocityMax = Eigen::Vector3d::Ones();  // box
  // box: whole-number components, uniform over the integers in [min, max] (the thesis's
  // rand() % n - n/2); min and max must be whole.
  bool integerVelocity = false;

  double mass = 1, charge = 0;
  std::uint64_t seed = 1, stream = 0;
};

// Everything an emitter changes while it runs (checkpoints): its random stream, which pool
// slots live and since when, the births owed.
struct EmitterState {
  Random::State random{};
  std::vector<std::uint8_t> alive;
  std::vector<double> life, bornAt;  // per slot: whole lifetime, birth time
  std::vector<Eigen::Vector3d> bornPosition, bornVelocity;
  std::vector<int> free;
  double owed = 0;
  bool burstDone = false;
  long long born = 0;
};

class Emitter {
 public:
  // Adds spec.capacity parked particles to `ps` (at its current time; a burst at a start
  // not after it is born here).
  Emitter(ParticleSystem& ps, EmitterSpec spec);

  // After a step of `dt` that ended at ps.time(): ages the living, parks or respawns the
  // dead, then emits what the rate owes over the step (births spread over it, each advanced
  // from its birth time on its own velocity). Births when the pool is full are dropped.
  void update(ParticleSystem& ps, double dt);

  int first() const { return first_; }
  int capacity() const { return spec_.capacity; }
  bool alive(int k) const { return alive_[size_t(k)] != 0; }  // k: index in the pool
  int aliveCount() const;
  // 0 at birth, 1 at death (the colour and size over life).
  double ageFraction(const ParticleSystem& ps, int k) const;
  long long born() const { return born_; }
  const EmitterSpec& spec() const { return spec_; }
  // Where and when slot k's particle was last born, and with what velocity (its exact path
  // from there is what a ballistic error measure compares against).
  double bornAt(int k) const { return bornAt_[size_t(k)]; }
  const Eigen::Vector3d& bornPosition(int k) const { return bornPosition_[size_t(k)]; }
  const Eigen::Vector3d& bornVelocity(int k) const { return bornVelocity_[size_t(k)]; }

  EmitterState state() const;
  // Throws std::invalid_argument for a state of another pool size.
  void setState(const EmitterState& state);

 private:
  void emit(ParticleSystem& ps, int k, double birth, double now);
  void park(ParticleSystem& ps, int k, double now);
  bool emitting(double t) const { return t >= spec_.start && t <= spec_.stop; }
  double draw(double mean, double spread, Spread how);

  EmitterSpec spec_;
  Random random_;
  int first_ = 0;
  std::vector<std::uint8_t> alive_;
  std::vector<double> life_;                 // each particle's whole lifetime
  std::vector<int> free_;                    // parked pool slots, the next to use last
  static constexpr int kAgeingPart = 65536;  // pool slots per ageing task
  std::vector<std::vector<int>> dying_;      // per ageing task: the slots whose life ended
  double owed_ = 0;                          // births owed but not yet whole
  bool burstDone_ = false;
  long long born_ = 0;
  std::vector<double> bornAt_;  // each slot's last birth
  std::vector<Eigen::Vector3d> bornPosition_, bornVelocity_;
};

}  // namespace opensim::sim
