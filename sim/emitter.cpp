#include "sim/emitter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/task_pool.h"

namespace opensim::sim {

Emitter::Emitter(ParticleSystem& ps, EmitterSpec spec)
    : spec_(std::move(spec)), random_(spec_.seed, spec_.stream) {
  if (spec_.capacity < 0 || spec_.burst < 0) throw std::invalid_argument("emitter: negative count");
  const double now = ps.time();
  first_ = ps.size();
  alive_.assign(size_t(spec_.capacity), 0);
  life_.assign(size_t(spec_.capacity), 0);
  bornAt_.assign(size_t(spec_.capacity), now);
  bornPosition_.assign(size_t(spec_.capacity), Eigen::Vector3d::Zero());
  bornVelocity_.assign(size_t(spec_.capacity), Eigen::Vector3d::Zero());
  for (int k = spec_.capacity - 1; k >= 0; --k) free_.push_back(k);
  // The whole pool in one resize: one add() a slot reallocates every array each time, which
  // is quadratic wherever realloc copies (ASan's always does).
  ps.addMany(spec_.position.at(now).replicate(1, spec_.capacity), spec_.mass);
  for (int k = 0; k < spec_.capacity; ++k) {
    if (spec_.charge != 0) ps.setCharge(first_ + k, spec_.charge);
    ps.block(first_ + k);
  }
  if (spec_.start <= now) {
    burstDone_ = true;
    for (int b = 0; b < spec_.burst && !free_.empty(); ++b) {
      const int k = free_.back();
      free_.pop_back();
      emit(ps, k, now, now);
    }
  }
}

double Emitter::draw(double mean, double spread, Spread how) {
  if (spread == 0) return mean;
  return how == Spread::Normal ? random_.normal(mean, spread)
                               : random_.uniform(mean - spread, mean + spread);
}

void Emitter::emit(ParticleSystem& ps, int k, double birth, double now) {
  const int i = first_ + k;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  switch (spec_.shape) {
    case EmitterSpec::Shape::Point:
      break;
    case EmitterSpec::Shape::Sphere:
      offset = spec_.radius * random_.inSphere();
      break;
    case EmitterSpec::Shape::Box:
      offset = random_.inBox(-spec_.size / 2, spec_.size / 2);
      break;
    case EmitterSpec::Shape::Disc: {
      const Eigen::Vector2d d = spec_.radius * random_.inDisc();
      offset = {d.x(), 0, d.y()};
      break;
    }
  }
  Eigen::Vector3d v;
  if (spec_.velocity == EmitterSpec::Velocity::Box && spec_.integerVelocity) {
    const auto whole = [&](int axis) {
      return double(random_.uniformInt(std::int64_t(spec_.velocityMin[axis]),
                                       std::int64_t(spec_.velocityMax[axis])));
    };
    const double vx = whole(0), vy = whole(1), vz = whole(2);  // drawn x, y, z in turn
    v = {vx, vy, vz};
  } else if (spec_.velocity == EmitterSpec::Velocity::Box) {
    v = random_.inBox(spec_.velocityMin, spec_.velocityMax);
  } else {
    const Eigen::Vector3d dir = spec_.velocity == EmitterSpec::Velocity::Cone
                                    ? random_.inCone(spec_.direction, spec_.angle)
                                    : random_.onSphere();
    v = std::max(0.0, draw(spec_.speed, spec_.speedSpread, spec_.speedDistribution)) * dir;
  }
  const double life =
      std::max(0.0, draw(spec_.lifetime, spec_.lifetimeSpread, spec_.lifetimeDistribution));
  const double age = now - birth;
  const Eigen::Vector3d from = spec_.position.at(birth) + offset;
  ps.unblock(i);
  ps.setPosition(i, from + age * v);
  ps.setVelocity(i, v);
  ps.setLifetime(i, life - spec_.aging * age);
  life_[size_t(k)] = life;
  alive_[size_t(k)] = 1;
  bornAt_[size_t(k)] = birth;
  bornPosition_[size_t(k)] = from;
  bornVelocity_[size_t(k)] = v;
  ++born_;
}

void Emitter::park(ParticleSystem& ps, int k, double now) {
  const int i = first_ + k;
  alive_[size_t(k)] = 0;
  ps.block(i);
  ps.setPosition(i, spec_.position.at(now));
  ps.setLifetime(i, 0);
  free_.push_back(k);
}

void Emitter::update(ParticleSystem& ps, double dt) {
  const double now = ps.time(), before = now - dt;
  // Ageing is each particle's own business, so it runs in fixed parts on the task pool; the
  // dead are then born again or parked one after another in pool order, drawing from the
  // random stream in the same order as a single loop would.
  const int parts = (spec_.capacity + kAgeingPart - 1) / kAgeingPart;
  dying_.resize(size_t(parts));
  Eigen::VectorXd& lifetimes = ps.lifetimes();
  auto age = [&](int part) {
    std::vector<int>& dead = dying_[size_t(part)];
    dead.clear();
    const int end = std::min(spec_.capacity, (part + 1) * kAgeingPart);
    for (int k = part * kAgeingPart; k < end; ++k) {
      if (!alive_[size_t(k)]) continue;
      double& life = lifetimes[first_ + k];
      life -= spec_.aging * dt;
      if (!(life > 0)) dead.push_back(k);
    }
  };
  if (parts > 1) {
    taskPool().run(parts, age);
  } else if (parts == 1) {
    age(0);
  }
  for (const std::vector<int>& dead : dying_)
    for (int k : dead) {
      if (spec_.respawn && emitting(now)) {
        emit(ps, k, now, now);
      } else {
        park(ps, k, now);
      }
    }
  if (!burstDone_ && now >= spec_.start) {
    burstDone_ = true;
    for (int b = 0; b < spec_.burst && !free_.empty(); ++b) {
      const int k = free_.back();
      free_.pop_back();
      emit(ps, k, std::max(before, spec_.start), now);
    }
  }
  const double lo = std::max(before, spec_.start), hi = std::min(now, spec_.stop);
  if (hi <= lo) return;
  owed_ += std::max(0.0, spec_.rate.at(0.5 * (lo + hi))) * (hi - lo);
  // A hair over: rate x dt products that are whole (30/s at 1/30 s) stay whole.
  const auto births = static_cast<long long>(std::floor(owed_ + 1e-9));
  owed_ -= double(births);
  for (long long b = 0; b < births && !free_.empty(); ++b) {
    const int k = free_.back();
    free_.pop_back();
    emit(ps, k, lo + (double(b) + 0.5) / double(births) * (hi - lo), now);
  }
}

EmitterState Emitter::state() const {
  return {random_.state(), alive_, life_, bornAt_,    bornPosition_,
          bornVelocity_,   free_,  owed_, burstDone_, born_};
}

void Emitter::setState(const EmitterState& s) {
  const size_t n = size_t(spec_.capacity);
  if (s.alive.size() != n || s.life.size() != n || s.bornAt.size() != n ||
      s.bornPosition.size() != n || s.bornVelocity.size() != n || s.free.size() > n)
    throw std::invalid_argument("emitter: a state for another pool size");
  random_.setState(s.random);
  alive_ = s.alive;
  life_ = s.life;
  bornAt_ = s.bornAt;
  bornPosition_ = s.bornPosition;
  bornVelocity_ = s.bornVelocity;
  free_ = s.free;
  owed_ = s.owed;
  burstDone_ = s.burstDone;
  born_ = s.born;
}

int Emitter::aliveCount() const {
  return int(std::count(alive_.begin(), alive_.end(), std::uint8_t(1)));
}

double Emitter::ageFraction(const ParticleSystem& ps, int k) const {
  const double life = life_[size_t(k)];
  if (!alive_[size_t(k)] || life <= 0) return 1;
  return std::clamp(1 - ps.lifetime(first_ + k) / life, 0.0, 1.0);
}

}  // namespace opensim::sim
