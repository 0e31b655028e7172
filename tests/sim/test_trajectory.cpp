// Every reference's velocity and acceleration against central finite differences of its
// position (and the yaw's rate and acceleration against its angle): the laws use them as
// feed-forward, so a wrong derivative is a tracking error that no gain removes.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "support.hpp"

using namespace quadsmc;

namespace {

// Central differences with step h: error h^2/6 |f'''| + eps |f| / h. With h = 1e-4 s and the
// paths below (|f'''| < 10, |f| < 10) both are below 2e-8.
constexpr double kStep = 1e-4;
constexpr double kTolerance = 5e-8;

struct Worst {
  double velocity = 0, acceleration = 0, yaw_rate = 0, yaw_accel = 0;
};

Worst check_derivatives(const std::function<Setpoint<double>(double)>& reference, double t0, double t1) {
  Worst w;
  for (double t = t0; t <= t1; t += 0.37) {
    const Setpoint<double> before = reference(t - kStep), at = reference(t), after = reference(t + kStep);
    const Vector3<double> velocity = (after.position - before.position) / (2 * kStep);
    const Vector3<double> acceleration = (after.velocity - before.velocity) / (2 * kStep);
    w.velocity = std::max(w.velocity, (velocity - at.velocity).cwiseAbs().maxCoeff());
    w.acceleration = std::max(w.acceleration, (acceleration - at.acceleration).cwiseAbs().maxCoeff());
    w.yaw_rate = std::max(w.yaw_rate, std::abs((after.yaw - before.yaw) / (2 * kStep) - at.yaw_rate));
    w.yaw_accel = std::max(w.yaw_accel, std::abs((after.yaw_rate - before.yaw_rate) / (2 * kStep) - at.yaw_accel));
  }
  return w;
}

}  // namespace

TEST_CASE("Every analytic path and yaw reference has the derivatives of its position", "[trajectory]") {
  const PathKind paths[] = {PathKind::hover, PathKind::circle, PathKind::helix, PathKind::figure8, PathKind::step};
  const YawKind yaws[] = {YawKind::constant, YawKind::ramp, YawKind::sinusoid};
  for (PathKind path : paths) {
    for (YawKind yaw : yaws) {
      Reference<double> r;
      r.path.kind = path;
      r.path.radius = 2.0;
      r.path.rate = 0.8;
      r.path.climb_rate = 0.3;
      r.path.step_time = 1.0;
      r.yaw.kind = yaw;
      r.yaw.rate = 0.4;
      r.yaw.amplitude = 0.7;
      r.yaw.frequency = 1.3;
      // the step is a jump at step_time: checked away from it
      const Worst w = check_derivatives(r, path == PathKind::step ? 1.01 : 0.0, 20.0);
      INFO("path " << int(path) << ", yaw " << int(yaw) << ": velocity " << w.velocity << ", acceleration "
                   << w.acceleration << ", yaw rate " << w.yaw_rate << ", yaw acceleration " << w.yaw_accel);
      CHECK(w.velocity < kTolerance);
      CHECK(w.acceleration < kTolerance);
      CHECK(w.yaw_rate < kTolerance);
      CHECK(w.yaw_accel < kTolerance);
    }
  }
}

TEST_CASE("The waypoint path has the derivatives of its position, and rests at every waypoint", "[trajectory]") {
  const std::vector<Vector3<double>> points = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1.5}, {0, 1, 1}};
  const WaypointPath path(points, 2.0);
  const Worst w = check_derivatives(path, 0.01, 7.9);
  INFO("velocity " << w.velocity << ", acceleration " << w.acceleration);
  CHECK(w.velocity < kTolerance);
  CHECK(w.acceleration < kTolerance);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Setpoint<double> s = path(2.0 * double(i));
    CHECK((s.position - points[i]).norm() < 1e-12);
    CHECK(s.velocity.norm() < 1e-12);
    CHECK(s.acceleration.norm() < 1e-12);
  }
  CHECK((path(100.0).position - points.back()).norm() < 1e-15);  // the last point is held
}
