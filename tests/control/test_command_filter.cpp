// The command filter that gives the desired tilt its derivatives: the exact step response of a
// critically damped second-order system, and frozen (not stepped) while dt is invalid.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::same_bits;

TEST_CASE("The command filter follows the analytic step response of a critically damped system", "[filter]") {
  // from rest at 0 towards r = 1: x = 1 - (1 + wn t) e^(-wn t), xdot = wn^2 t e^(-wn t),
  // xddot = wn^2 (1 - wn t) e^(-wn t)
  const double wn = 20, dt = 1e-3;
  CommandFilter<double, 1> filter(wn);
  AngleReference<double> out[1];
  const double zero[1] = {0.0}, one[1] = {1.0};
  filter.update(zero, dt, true, out);  // starts at rest on 0
  double worst = 0;
  for (int k = 1; k <= 500; ++k) {
    filter.update(one, dt, true, out);  // outputs the state at t = (k - 1) dt
    const double t = double(k - 1) * dt, e = std::exp(-wn * t);
    worst =
        std::max({worst, std::abs(out[0].angle - (1 - (1 + wn * t) * e)), std::abs(out[0].rate - wn * wn * t * e) / wn,
                  std::abs(out[0].accel - wn * wn * (1 - wn * t) * e) / (wn * wn)});
  }
  INFO("worst error, scaled by wn^n: " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("An invalid dt freezes the command filter: the references stop, then resume from where they were",
          "[filter][smc]") {
  const VehicleParams<double> v = presets::paper<double>();
  SlidingModeController<double> ctl(v, presets::paper_config<double>());
  const BodyState<double> state = hover_state(v, Vector3<double>(0, 0, 1)).head<StateIndex::body_size>();
  Setpoint<double> sp;
  sp.position = position(state);
  ControlOutput<double> out;
  for (int k = 0; k < 5; ++k) ctl.update(out, state, sp, 1e-3);  // at rest, level
  sp.position = Vector3<double>(1.0, -0.5, 1.0);  // a far target: the desired tilt jumps, the filter follows
  for (int k = 0; k < 3; ++k) ctl.update(out, state, sp, 1e-3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ctl.update(out, state, sp, nan);  // the filter's state after the last step, and no step
  const double theta = out.theta_ref, phi = out.phi_ref;
  REQUIRE(std::abs(theta) > 1e-3);
  for (double bad : {0.0, -1e-3, nan, 1.0}) {  // 1 s is beyond limits.max_dt
    for (int k = 0; k < 5; ++k) {
      ctl.update(out, state, sp, bad);
      CHECK((out.status & status_dt_invalid) != 0);
      CHECK(same_bits(out.theta_ref, theta));
      CHECK(same_bits(out.phi_ref, phi));
    }
  }
  ctl.update(out, state, sp, 1e-3);  // the last frozen output, then it moves again
  CHECK(same_bits(out.theta_ref, theta));
  ctl.update(out, state, sp, 1e-3);
  CHECK(!same_bits(out.theta_ref, theta));
  CHECK(std::abs(out.theta_ref - theta) < 1e-2);
}
