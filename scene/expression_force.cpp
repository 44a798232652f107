#include "scene/expression_force.h"

#include "sim/particle_system.h"

namespace opensim::scene {
namespace {
const char* const kNames[] = {"x", "y", "z", "vx", "vy", "vz", "m", "q", "i", "t"};
}

ExpressionForce::ExpressionForce(const std::vector<Component>& fxyz,
                                 const std::map<std::string, double>& params)
    : params_(params), arrays_(kVariables, std::vector<double>(1, 0.0)) {
  for (const auto& c : fxyz) {
    auto parser = std::make_unique<mu::Parser>();
    for (int k = 0; k < kVariables; ++k) parser->DefineVar(kNames[k], arrays_[size_t(k)].data());
    // Constants, not variables: bulk mode offsets every variable's address by the particle.
    for (auto& [name, value] : params_) parser->DefineConst(name, value);
    try {
      parser->SetExpr(c.expression);
      parser->Eval();  // compiles now: an error is found at load, not at the first step
    } catch (const mu::Parser::exception_type& e) {
      Place p = c.place;
      if (!p.file.empty()) p.column += 1 + int(e.GetPos());
      throw ExpressionError("expression '" + c.expression + "': " + e.GetMsg() +
                                "; variables: x y z vx vy vz m q i t and the [params]",
                            p, c.key);
    }
    expressions_.push_back(c.expression);
    parsers_.push_back(std::move(parser));
  }
}

void ExpressionForce::bind(int n) const {
  if (bound_ == n) return;
  for (auto& a : arrays_) a.assign(size_t(std::max(n, 1)), 0.0);
  result_.assign(size_t(std::max(n, 1)), 0.0);
  for (auto& parser : parsers_) {
    for (int k = 0; k < kVariables; ++k) parser->DefineVar(kNames[k], arrays_[size_t(k)].data());
  }
  bound_ = n;
}

void ExpressionForce::accumulate(const sim::ParticleSystem& system, const Eigen::Matrix3Xd& x,
                                 const Eigen::Matrix3Xd& v, double t, Eigen::Matrix3Xd& f) const {
  const int n = int(x.cols());
  if (n == 0) return;
  bind(n);
  const auto& m = system.masses();
  const auto& q = system.charges();
  for (int i = 0; i < n; ++i) {
    const size_t s = size_t(i);
    arrays_[0][s] = x(0, i), arrays_[1][s] = x(1, i), arrays_[2][s] = x(2, i);
    arrays_[3][s] = v(0, i), arrays_[4][s] = v(1, i), arrays_[5][s] = v(2, i);
    arrays_[6][s] = m[i], arrays_[7][s] = q[i], arrays_[8][s] = i, arrays_[9][s] = t;
  }
  for (int c = 0; c < 3; ++c) {
    parsers_[size_t(c)]->Eval(result_.data(), n);
    for (int i = 0; i < n; ++i) f(c, i) += result_[size_t(i)];
  }
}

}  // namespace opensim::scene
