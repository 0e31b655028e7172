// quadsmc: a smooth path through waypoints: minimum-jerk (quintic) segments of equal duration,
// with zero velocity and acceleration at every point; the last point is held.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include "quadsmc/control/setpoint.hpp"

namespace quadsmc {

/// At least two points and segment_time > 0 (quad_sim checks both).
class WaypointPath {
 public:
  WaypointPath(std::vector<Vector3<double>> points, double segment_time)
      : points_(std::move(points)), segment_time_(segment_time) {}

  Setpoint<double> operator()(double t) const {
    Setpoint<double> s;
    const double segments = double(points_.size() - 1);
    const double progress = t / segment_time_;
    if (!(progress > 0)) {
      s.position = points_.front();
      return s;
    }
    if (progress >= segments) {
      s.position = points_.back();
      return s;
    }
    const std::size_t i = static_cast<std::size_t>(std::floor(progress));
    const double tau = progress - double(i);
    // p = 10 tau^3 - 15 tau^4 + 6 tau^5 and its derivatives in tau
    const double p = tau * tau * tau * (10 + tau * (-15 + 6 * tau));
    const double dp = 30 * tau * tau * (1 - tau) * (1 - tau);
    const double ddp = 60 * tau * (1 - tau) * (1 - 2 * tau);
    const Vector3<double> delta = points_[i + 1] - points_[i];
    s.position = points_[i] + p * delta;
    s.velocity = dp / segment_time_ * delta;
    s.acceleration = ddp / (segment_time_ * segment_time_) * delta;
    return s;
  }

 private:
  std::vector<Vector3<double>> points_;
  double segment_time_;
};

}  // namespace quadsmc
