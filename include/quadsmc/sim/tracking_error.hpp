// The tracking error of a flight from its settle time on, as quad_sim reports it and the tests
// judge it: every physics step with t >= from_time and a finite state is one sample of the
// position error |p_ref - p| (m), of the yaw error |wrap(psi_ref - psi)| (rad) and of the tilt
// acos(cos(theta) cos(phi)) (rad), summed in double whatever the flight's scalar.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "quadsmc/sim/closed_loop.hpp"

namespace quadsmc {

namespace detail {
// A vector in double: a double one as it is (a reference, no copy), a float one converted.
template <class Scalar, int Rows>
decltype(auto) in_double(const Eigen::Matrix<Scalar, Rows, 1>& v) {
  if constexpr (std::is_same_v<Scalar, double>) {
    return v;  // decltype(auto) of the parameter: a reference
  } else {
    return Eigen::Matrix<double, Rows, 1>(v.template cast<double>());
  }
}
}  // namespace detail

template <class Scalar, class ControlScalar = Scalar>
class TrackingError {
 public:
  explicit TrackingError(double from_time = 0) : from_time_(from_time) {}

  /// An observer of simulate_closed_loop(): adds the step's sample; never stops the loop.
  void operator()(const Tick<Scalar, ControlScalar>& tick) {
    if (!(double(tick.time) >= from_time_)) return;
    const PlantState<double>& x = detail::in_double(tick.state);
    if (!all_finite(x)) return;
    const double distance = (detail::in_double(tick.setpoint.position) - position(x)).norm();
    const double yaw_error = std::abs(wrap_pi(double(tick.setpoint.yaw) - x[StateIndex::psi]));
    sum_position_ += distance * distance;
    sum_yaw_ += yaw_error * yaw_error;
    max_position_ = std::max(max_position_, distance);
    max_yaw_ = std::max(max_yaw_, yaw_error);
    ++samples_;
    // the tilt is at most |theta| + |phi|: worked out only when that passes the largest so far
    const double theta = x[StateIndex::theta], phi = x[StateIndex::phi];
    if (std::abs(theta) + std::abs(phi) > max_tilt_) {
      max_tilt_ = std::max(max_tilt_, std::acos(clamp(std::cos(theta) * std::cos(phi), -1.0, 1.0)));
    }
  }

  std::int64_t samples() const { return samples_; }
  /// 0 without samples (a flight that ends before from_time): samples() tells the two apart.
  double rms_position() const { return samples_ ? std::sqrt(sum_position_ / double(samples_)) : 0.0; }
  double max_position() const { return max_position_; }
  double rms_yaw() const { return samples_ ? std::sqrt(sum_yaw_ / double(samples_)) : 0.0; }
  double max_yaw() const { return max_yaw_; }
  double max_tilt() const { return max_tilt_; }

 private:
  double from_time_;
  double sum_position_ = 0, sum_yaw_ = 0, max_position_ = 0, max_yaw_ = 0, max_tilt_ = 0;
  std::int64_t samples_ = 0;
};

}  // namespace quadsmc
