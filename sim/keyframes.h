// A value that changes with time: keys (t, value) joined piecewise linearly or held until the
// next key (step); before the first key the first value, after the last the last. One key,
// or none with a constant, is a constant. Used for anything a scene animates (an emitter's
// rate and path, a camera, a parameter).
#pragma once

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace opensim::sim {

template <class Value>
class Keyframes {
 public:
  enum class Interpolation { Linear, Step };

  Keyframes(Value constant = Value()) : keys_{{0.0, constant}} {}  // NOLINT: a constant converts
  // Throws std::invalid_argument for no keys or times not strictly increasing.
  Keyframes(std::vector<std::pair<double, Value>> keys, Interpolation interpolation)
      : keys_(std::move(keys)), interpolation_(interpolation) {
    if (keys_.empty()) throw std::invalid_argument("keyframes: no keys");
    for (size_t k = 1; k < keys_.size(); ++k)
      if (!(keys_[k].first > keys_[k - 1].first))
        throw std::invalid_argument("keyframes: times must increase");
  }

  Value at(double t) const {
    if (t <= keys_.front().first) return keys_.front().second;
    if (t >= keys_.back().first) return keys_.back().second;
    const auto next =
        std::upper_bound(keys_.begin(), keys_.end(), t,
                         [](double time, const auto& key) { return time < key.first; });
    const auto& [t1, v1] = *next;
    const auto& [t0, v0] = *(next - 1);
    if (interpolation_ == Interpolation::Step) return v0;
    const double s = (t - t0) / (t1 - t0);
    return Value(v0 + (v1 - v0) * s);
  }
  bool constant() const { return keys_.size() == 1; }
  const std::vector<std::pair<double, Value>>& keys() const { return keys_; }

 private:
  std::vector<std::pair<double, Value>> keys_;
  Interpolation interpolation_ = Interpolation::Linear;
};

}  // namespace opensim::sim
