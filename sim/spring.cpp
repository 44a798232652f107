#include "sim/spring.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace opensim::sim {
namespace {

void checkSpring(int i, int j, double rest, double ks, double kd, const char* where) {
  std::ostringstream msg;
  if (i == j) {
    msg << where << ": a spring cannot join particle " << i << " to itself";
  } else if (i < 0 || j < 0) {
    msg << where << ": particle indices must be >= 0, got " << i << " and " << j;
  } else if (!(std::isfinite(rest) && rest >= 0.0)) {
    msg << where << ": rest length must be finite and >= 0, got " << rest;
  } else if (!(std::isfinite(ks) && ks >= 0.0)) {
    msg << where << ": stiffness ks must be finite and >= 0, got " << ks;
  } else if (!(std::isfinite(kd) && kd >= 0.0)) {
    msg << where << ": damping kd must be finite and >= 0, got " << kd;
  } else {
    return;
  }
  throw std::invalid_argument(msg.str());
}

}  // namespace

int SpringList::add(int i, int j, double rest, double ks, double kd) {
  checkSpring(i, j, rest, ks, kd, "SpringList::add");
  springs_.push_back({i, j, rest, ks, kd});
  return size() - 1;
}

void SpringList::setConstants(double rest, double ks, double kd) {
  for (int s = 0; s < size(); ++s) set(s, rest, ks, kd);
}

void SpringList::set(int s, double rest, double ks, double kd) {
  Spring& spring = springs_.at(static_cast<size_t>(s));
  checkSpring(spring.i, spring.j, rest, ks, kd, "SpringList::set");
  spring.rest = rest;
  spring.ks = ks;
  spring.kd = kd;
}

}  // namespace opensim::sim
