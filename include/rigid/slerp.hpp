/// @file
/// rigid::Slerp — keyframe interpolation of rotations over a sequence of times, as SciPy's
/// Slerp(times, rotations)(t): between the keyframes t_i <= t <= t_{i+1} the rotation is
/// R_i exp(u log(R_i^-1 R_{i+1})), u = (t - t_i) / (t_{i+1} - t_i) (rigid::interpolate: the
/// shorter arc at constant angular rate).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rigid/common.hpp"
#include "rigid/so3.hpp"

namespace rigid {

/// @addtogroup algorithms
/// @{

/// Keyframe slerp: rotations R_i at strictly increasing finite times t_i (at least two),
/// interpolated piecewise along the geodesic between neighbours (see the header comment).
template <class T>
class Slerp {
 public:
  /// Keyframes (times[i], rotations[i]). Throws std::invalid_argument unless the sizes are
  /// equal, there are at least two, and the times are finite and strictly increasing.
  Slerp(std::vector<T> times, std::vector<SO3<T>> rotations)
      : times_(std::move(times)), rotations_(std::move(rotations)) {
    using std::isfinite;
    std::ostringstream os;
    os << "rigid::Slerp: ";
    if (times_.size() != rotations_.size()) {
      os << times_.size() << " times but " << rotations_.size()
         << " rotations; expected one time per rotation";
      RIGID_THROW(std::invalid_argument, os.str());
    }
    if (times_.size() < 2) {
      os << times_.size() << " keyframe(s); expected at least 2";
      RIGID_THROW(std::invalid_argument, os.str());
    }
    for (std::size_t i = 0; i < times_.size(); ++i) {
      if (!isfinite(times_[i])) {
        os << "times[" << i << "] = " << times_[i] << " is not finite; expected finite times";
        RIGID_THROW(std::invalid_argument, os.str());
      }
      if (i > 0 && !(times_[i] > times_[i - 1])) {
        os << "times[" << i << "] = " << times_[i] << " does not exceed times[" << i - 1
           << "] = " << times_[i - 1] << "; expected strictly increasing times";
        RIGID_THROW(std::invalid_argument, os.str());
      }
    }
  }

  /// The rotation at time t, t_0 <= t <= t_n (the keyframe itself at a keyframe time).
  /// Throws std::invalid_argument for t outside that range or not finite.
  SO3<T> operator()(T t) const {
    if (!(t >= times_.front() && t <= times_.back())) {
      std::ostringstream os;
      os << "rigid::Slerp: t = " << t << " is outside the keyframe times [" << times_.front()
         << ", " << times_.back() << "]; expected a time inside them";
      RIGID_THROW(std::invalid_argument, os.str());
    }
    // The interval [t_i, t_{i+1}] holding t; the last one for t = t_n.
    const auto it = std::upper_bound(times_.begin(), times_.end(), t);
    const std::size_t i =
        it == times_.end() ? times_.size() - 2 : std::size_t(it - times_.begin()) - 1;
    const T u = (t - times_[i]) / (times_[i + 1] - times_[i]);
    if (u == T(0)) return rotations_[i];
    if (u == T(1)) return rotations_[i + 1];
    return interpolate(rotations_[i], rotations_[i + 1], u);
  }

  /// The keyframe times and rotations.
  ///@{
  const std::vector<T>& times() const noexcept { return times_; }
  const std::vector<SO3<T>>& rotations() const noexcept { return rotations_; }
  ///@}

 private:
  std::vector<T> times_;
  std::vector<SO3<T>> rotations_;
};

/// @}

}  // namespace rigid
