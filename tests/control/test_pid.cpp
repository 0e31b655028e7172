// The cascaded PID baseline (crazyflie-firmware's controller_pid structure, SI units): each loop
// against its closed form, the bounds and anti-windup, the guards it shares, the designed poles,
// and the designed gains in closed loop.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "support.hpp"

using namespace quadsmc;

namespace {

PidConfig<double> designed_pid(const VehicleParams<double>& v, double control_rate) {
  DesignSpec<double> spec;
  spec.control_rate = control_rate;
  return design_pid(v, spec);
}

BodyState<double> still_at(const Vector3<double>& p, const Vector3<double>& eta = Vector3<double>::Zero(),
                           const Vector3<double>& eta_rate = Vector3<double>::Zero()) {
  return make_body_state<double>(p, Vector3<double>::Zero(), eta, eta_rate);
}

Setpoint<double> hover_at(const Vector3<double>& p, double yaw = 0) {
  Setpoint<double> sp;
  sp.position = p;
  sp.yaw = yaw;
  return sp;
}

// A designed PID's flight of the designed circle or step (support.hpp).
quadsmc_test::FlightFigures fly(const VehicleParams<double>& v, double control_rate, bool step, double mass_error = 0) {
  PidController<double> controller(v, designed_pid(v, control_rate));
  REQUIRE(controller.config_error() == nullptr);
  return quadsmc_test::fly_designed_path(v, controller, control_rate, step, mass_error);
}

}  // namespace

TEST_CASE("At hover on its setpoint the PID asks m g and no torque", "[pid]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  PidController<double> controller(v, designed_pid(v, 500));
  REQUIRE(controller.config_error() == nullptr);
  const ControlOutput<double> out = controller.update(still_at(Vector3<double>(0, 0, 1), Vector3<double>(0.4, 0, 0)),
                                                      hover_at(Vector3<double>(0, 0, 1), 0.4), 2e-3);
  CHECK(out.status == status_ok);
  CHECK(out.thrust_request == Approx(v.mass * v.gravity).epsilon(1e-12));
  CHECK(out.torque_request.norm() < 1e-15);
}

TEST_CASE("Position P into velocity PI: a = k_v (k_p e + v_d - v) + k_vi int + a_d + g e3", "[pid]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const PidConfig<double> c = designed_pid(v, 500);
  const PidGains<double>& g = c.gains;
  const double dt = 2e-3;
  SECTION("a small error: the velocity command is k_p e, and one step of the integral") {
    PidController<double> controller(v, c);
    const Vector3<double> e(0.05, -0.03, 0.02);
    const ControlOutput<double> out =
        controller.update(still_at(Vector3<double>(0, 0, 1)), hover_at(Vector3<double>(0, 0, 1) + e), dt);
    for (int i = 0; i < 3; ++i) {
      const double v_cmd = g.position_p[i] * e[i];
      const double expected = g.velocity_p[i] * v_cmd + g.velocity_i[i] * v_cmd * dt + (i == 2 ? v.gravity : 0.0);
      CHECK(out.accel_command[i] == Approx(expected).epsilon(1e-12));
    }
  }
  SECTION("a large error: the velocity command's offset is max_speed_offset along the error") {
    PidController<double> far(v, c);
    const ControlOutput<double> limited =
        far.update(still_at(Vector3<double>(0, 0, 1)), hover_at(Vector3<double>(0, 40, 1)), dt);
    REQUIRE(40 * g.position_p[1] > g.max_speed_offset);
    // the command is (0, 1, 0) m/s, within the tilt limit
    CHECK(limited.accel_command[1] ==
          Approx(g.velocity_p[1] * g.max_speed_offset + g.velocity_i[1] * g.max_speed_offset * dt).epsilon(1e-12));
    CHECK(std::fabs(limited.accel_command[0]) < 1e-15);
    CHECK((limited.status & status_tilt_limited) == 0);
  }
}

TEST_CASE("Attitude P into rate P: W' = k_r (k_a (angle_d - angle) - W), yaw error wrapped", "[pid]") {
  const VehicleParams<double> v = presets::hummingbird<double>();
  const PidConfig<double> c = designed_pid(v, 500);
  const PidGains<double>& g = c.gains;
  SECTION("a roll of 0.2 rad at rest, level desired") {
    PidController<double> controller(v, c);
    const ControlOutput<double> out = controller.update(still_at(Vector3<double>(0, 0, 1), Vector3<double>(0, 0, 0.2)),
                                                        hover_at(Vector3<double>(0, 0, 1)), 2e-3);
    CHECK(out.angular_accel_command[0] == Approx(g.rate_p[0] * g.attitude_p[0] * -0.2).epsilon(1e-12));
    CHECK(out.torque_request[0] == Approx(v.inertia[0] * out.angular_accel_command[0]).epsilon(1e-12));
  }
  SECTION("yaw 3.0 rad against a setpoint of -3.0 rad: the error is 2 pi - 6, not -6") {
    PidController<double> controller(v, c);
    const ControlOutput<double> out = controller.update(still_at(Vector3<double>(0, 0, 1), Vector3<double>(3.0, 0, 0)),
                                                        hover_at(Vector3<double>(0, 0, 1), -3.0), 2e-3);
    const double error = 2 * pi<double>() - 6.0;
    CHECK(out.angular_accel_command[2] == Approx(g.rate_p[2] * g.attitude_p[2] * error).epsilon(1e-9));
  }
  SECTION("a body rate: W' = -k_r W, and the derivative term's (e_k - e_k-1) / dt") {
    PidConfig<double> with_d = c;
    with_d.gains.rate_d = Vector3<double>(0.05, 0.05, 0.05);
    PidController<double> controller(v, with_d);
    const double dt = 2e-3;
    const Setpoint<double> sp = hover_at(Vector3<double>(0, 0, 1));
    ControlOutput<double> out = controller.update(
        still_at(Vector3<double>(0, 0, 1), Vector3<double>::Zero(), Vector3<double>(0, 0, 0.5)), sp, dt);
    CHECK(out.angular_accel_command[0] == Approx(-g.rate_p[0] * 0.5).epsilon(1e-12));  // no derivative yet
    out = controller.update(still_at(Vector3<double>(0, 0, 1), Vector3<double>::Zero(), Vector3<double>(0, 0, 0.7)), sp,
                            dt);
    CHECK(out.angular_accel_command[0] == Approx(-g.rate_p[0] * 0.7 + 0.05 * (-0.2 / dt)).epsilon(1e-9));
  }
}

TEST_CASE("The PID's integrals stay within their bounds", "[pid]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  PidConfig<double> c = designed_pid(v, 500);
  c.gains.max_velocity_integral = 0.4;
  PidController<double> controller(v, c);
  // a held velocity error of 0.2 m/s along x for 20 s: k_vi int grows to its bound and stops
  BodyState<double> x = still_at(Vector3<double>(0, 0, 1));
  x[StateIndex::x_dot] = -0.2;
  Setpoint<double> sp = hover_at(Vector3<double>(0, 0, 1));
  ControlOutput<double> out;
  for (int k = 0; k < 10000; ++k) out = controller.update(x, sp, 2e-3);
  CHECK(out.accel_command[0] == Approx(c.gains.velocity_p[0] * 0.2 + 0.4).epsilon(1e-12));
}

TEST_CASE("The PID refuses bad input as the sliding-mode controller does", "[pid][guards]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  PidController<double> controller(v, designed_pid(v, 500));
  SlidingModeController<double> smc(v, quadsmc_test::designed_config(v, 500));
  BodyState<double> bad = still_at(Vector3<double>(0, 0, 1));
  bad[StateIndex::z] = std::numeric_limits<double>::infinity();
  const Setpoint<double> sp = hover_at(Vector3<double>(0, 0, 1));
  const ControlOutput<double> out = controller.update(bad, sp, 2e-3);
  CHECK(out.status == smc.update(bad, sp, 2e-3).status);
  CHECK(out.thrust == Approx(v.mass * v.gravity).epsilon(1e-12));
  CHECK(all_finite(out.rotor_speed));
  PidConfig<double> broken = designed_pid(v, 500);
  broken.gains.velocity_i[2] = -1;
  PidController<double> refused(v, broken);
  REQUIRE(refused.config_error() != nullptr);
  CHECK(std::string(refused.config_error()).find("gains.velocity_i") != std::string::npos);
  CHECK(refused.update(still_at(Vector3<double>(0, 0, 1)), sp, 2e-3).status == status_config_invalid);
}

TEST_CASE("The designed PID places the sliding-mode design's poles", "[pid][design]") {
  for (const double rate : {100.0, 500.0}) {
    for (const VehicleParams<double>& v : {presets::crazyflie<double>(), presets::hummingbird<double>()}) {
      const PidGains<double> g = designed_pid(v, rate).gains;
      const SmcGains<double> s = quadsmc_test::designed_config(v, rate).gains;
      const double w_p = s.lambda[Channel::x], w_a = s.lambda[Channel::phi], w_y = s.lambda[Channel::psi];
      // s^2 + k_v s + k_v k_p = (s + w_p)^2; s^2 + k_r s + k_r k_a = (s + w)(s + 2 w)
      CHECK(g.velocity_p[0] == Approx(2 * w_p));
      CHECK(g.velocity_p[0] * g.position_p[0] == Approx(w_p * w_p));
      CHECK(g.rate_p[0] == Approx(3 * w_a));
      CHECK(g.rate_p[1] * g.attitude_p[1] == Approx(2 * w_a * w_a));
      CHECK(g.rate_p[2] * g.attitude_p[2] == Approx(2 * w_y * w_y));
      CHECK(g.velocity_i[2] == Approx(s.integral_gain[Channel::z]));
    }
  }
}

// Measured (100 Hz / 500 Hz): circle RMS 17.9 / 17.9 mm on the Crazyflie and 14.0 / 14.0 mm on
// the 0.68 kg preset; step without overshoot, within 5 cm after 1.95 to 2.04 s; +30 % mass
// 66 / 66 mm and 58 / 58 mm (the velocity integral's slow pole, 0.12 w_p). Bounds about twice.
TEST_CASE("Designed PID gains fly the circle and a step and carry a heavier vehicle", "[pid][flight]") {
  const VehicleParams<double> v = GENERATE(presets::crazyflie<double>(), presets::hummingbird<double>());
  const double rate = GENERATE(100.0, 500.0);
  const quadsmc_test::FlightFigures circle = fly(v, rate, false);
  const quadsmc_test::FlightFigures step = fly(v, rate, true);
  const quadsmc_test::FlightFigures heavy = fly(v, rate, false, 0.3);
  INFO("mass " << v.mass << " kg, " << rate << " Hz: circle RMS " << circle.rms << " m; step overshoot "
               << step.overshoot << " m, within 5 cm after " << step.settle_time << " s; +30 % mass circle RMS "
               << heavy.rms << " m");
  REQUIRE(circle.finite);
  REQUIRE(step.finite);
  REQUIRE(heavy.finite);
  CHECK(circle.rms < 0.036);
  CHECK(step.overshoot < 1e-3);
  CHECK(step.settle_time < 3.0);
  CHECK(heavy.rms < 0.13);
  CHECK(heavy.rms > circle.rms);  // the integral removes the sag slowly, not at once
  CHECK((circle.status & status_tracking_lost) == 0);
}
