// The geometric controller on SE(3) (Lee, Leok, McClamroch 2010): its errors and commands against
// their closed forms, the designed gains in closed loop beside the sliding-mode controller, and the
// guards it shares with it.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "support.hpp"

using namespace quadsmc;

namespace {

GeometricConfig<double> designed_geometric(const VehicleParams<double>& v, double control_rate) {
  DesignSpec<double> spec;
  spec.control_rate = control_rate;
  return design_geometric(v, spec);
}

// The vehicle at rest at (0, 0, 1) with these Euler angles (psi, theta, phi) and Euler rates.
BodyState<double> still_at(const Vector3<double>& eta, const Vector3<double>& eta_rate = Vector3<double>::Zero()) {
  return make_body_state<double>(Vector3<double>(0, 0, 1), Vector3<double>::Zero(), eta, eta_rate);
}

Setpoint<double> hover_at(const Vector3<double>& p, double yaw = 0) {
  Setpoint<double> sp;
  sp.position = p;
  sp.yaw = yaw;
  return sp;
}

}  // namespace

TEST_CASE("At hover on its setpoint the geometric controller asks m g and no torque", "[geometric]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  GeometricController<double> controller(v, designed_geometric(v, 500));
  REQUIRE(controller.config_error() == nullptr);
  const ControlOutput<double> out =
      controller.update(still_at(Vector3<double>(0.7, 0, 0)), hover_at(Vector3<double>(0, 0, 1), 0.7), 2e-3);
  CHECK(out.status == status_ok);
  CHECK(out.thrust_request == Approx(v.mass * v.gravity).epsilon(1e-12));
  CHECK(out.torque_request.norm() < 1e-15);
  CHECK(std::fabs(out.theta_ref) < 1e-15);
  CHECK(std::fabs(out.phi_ref) < 1e-15);
}

TEST_CASE("e_R is (R_d^T R - R^T R_d)^v / 2: sin of a roll, a pitch or a yaw error about its axis", "[geometric]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const GeometricConfig<double> c = designed_geometric(v, 500);
  const double a = 0.4;
  struct Case {
    Vector3<double> eta;  // psi, theta, phi
    int axis;             // body x, y, z
  };
  for (const Case& k : {Case{{0, 0, a}, 0}, Case{{0, a, 0}, 1}, Case{{a, 0, 0}, 2}}) {
    GeometricController<double> controller(v, c);
    // R_d = I: no position error, heading 0
    const ControlOutput<double> out = controller.update(still_at(k.eta), hover_at(Vector3<double>(0, 0, 1)), 2e-3);
    INFO("axis " << k.axis);
    for (int i = 0; i < 3; ++i) {
      const double expected = i == k.axis ? -c.gains.attitude[i] * std::sin(a) : 0.0;
      CHECK(out.angular_accel_command[i] == Approx(expected).margin(1e-12));
    }
    // f = F . R e3 = m g cos(tilt); the yaw error leaves the thrust axis vertical
    const double tilt = k.axis == 2 ? 0.0 : a;
    CHECK(out.thrust_request == Approx(v.mass * v.gravity * std::cos(tilt)).epsilon(1e-12));
    // M = J (-k_R e_R) at rest
    CHECK(out.torque_request[k.axis] == Approx(v.inertia[k.axis] * out.angular_accel_command[k.axis]).epsilon(1e-12));
  }
}

TEST_CASE("e_W is the body rate when W_d is 0, and W x J W is added", "[geometric]") {
  const VehicleParams<double> v = presets::hummingbird<double>();
  const GeometricConfig<double> c = designed_geometric(v, 500);
  GeometricController<double> controller(v, c);
  const double p = 0.8, r = -0.5;  // phi_dot and psi_dot at zero attitude: W = (p, 0, r)
  const ControlOutput<double> out = controller.update(still_at(Vector3<double>::Zero(), Vector3<double>(r, 0, p)),
                                                      hover_at(Vector3<double>(0, 0, 1)), 2e-3);
  const Vector3<double> w(p, 0, r);
  const Vector3<double> angular = -c.gains.rate.cwiseProduct(w);
  const Vector3<double> gyro = w.cross(v.inertia.cwiseProduct(w));
  for (int i = 0; i < 3; ++i) {
    CHECK(out.angular_accel_command[i] == Approx(angular[i]).margin(1e-12));
    CHECK(out.torque_request[i] == Approx(v.inertia[i] * angular[i] + gyro[i]).margin(1e-15));
  }
}

TEST_CASE("A position error tilts R_d along F = m (-k_x e_x - k_v e_v + a_d + g e3)", "[geometric]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const GeometricConfig<double> c = designed_geometric(v, 500);
  GeometricController<double> controller(v, c);
  const double dx = 0.05, dy = -0.03;  // the setpoint ahead in x, behind in y
  const ControlOutput<double> out =
      controller.update(still_at(Vector3<double>::Zero()), hover_at(Vector3<double>(dx, dy, 1)), 2e-3);
  const Vector3<double> f = v.mass * Vector3<double>(c.gains.position[0] * dx, c.gains.position[1] * dy, v.gravity);
  CHECK((out.accel_command * v.mass - f).norm() < 1e-15);
  // b3d = F / |F| is R_d's third column: R_d(2, 0) = -sin(theta_d), R_d(2, 1) / R_d(2, 2) = tan(phi_d)
  const Vector3<double> b3 = f.normalized();
  const Vector3<double> b2 = b3.cross(Vector3<double>(1, 0, 0)).normalized();
  const Vector3<double> b1 = b2.cross(b3);
  CHECK(out.theta_ref == Approx(std::asin(-b1[2])).epsilon(1e-12));
  CHECK(out.phi_ref == Approx(std::atan2(b2[2], b3[2])).epsilon(1e-12));
  CHECK(out.theta_ref > 0);                                  // +x thrust: nose down in ZYX
  CHECK(out.phi_ref > 0);                                    // -y thrust: right side down
  CHECK(out.thrust_request == Approx(f[2]).epsilon(1e-12));  // F . e3 at level attitude
}

TEST_CASE("The desired tilt and the vertical force are limited as the sliding-mode controller's", "[geometric]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const GeometricConfig<double> c = designed_geometric(v, 500);
  GeometricController<double> controller(v, c);
  ControlOutput<double> out =
      controller.update(still_at(Vector3<double>::Zero()), hover_at(Vector3<double>(50, 0, 1)), 2e-3);
  CHECK((out.status & status_tilt_limited) != 0);
  CHECK(out.theta_ref == Approx(c.limits.max_tilt).epsilon(1e-12));
  out = controller.update(still_at(Vector3<double>::Zero()), hover_at(Vector3<double>(0, 0, -20)), 2e-3);
  CHECK((out.status & status_vertical_accel_limited) != 0);
  CHECK(out.accel_command[2] == Approx(c.limits.min_vertical_accel).epsilon(1e-12));
}

TEST_CASE("With jerk feed-forward, W_d turns b3d at the setpoint's jerk", "[geometric]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  GeometricConfig<double> c = designed_geometric(v, 500);
  c.jerk_feedforward = true;
  GeometricController<double> controller(v, c);
  const double dt = 2e-3, jerk = 3.0;  // m/s^3 along x
  Setpoint<double> sp = hover_at(Vector3<double>(0, 0, 1));
  controller.update(still_at(Vector3<double>::Zero()), sp, dt);
  sp.acceleration[0] = jerk * dt;
  // the vehicle on its desired attitude: theta = atan(a_x / g), at rest
  const double theta = std::atan2(sp.acceleration[0], v.gravity);
  const ControlOutput<double> out = controller.update(still_at(Vector3<double>(0, theta, 0)), sp, dt);
  // h = (m / |F|) (j - (b3 . j) b3), W_d,y = h . b1d = j cos(theta) / |F/m|; e_W = -W_d
  const double f_per_mass = std::hypot(sp.acceleration[0], v.gravity);
  const double w_d = jerk * std::cos(theta) / f_per_mass;
  CHECK(out.angular_accel_command[1] == Approx(c.gains.rate[1] * w_d).epsilon(1e-6));
  CHECK(std::fabs(out.angular_accel_command[0]) < 1e-12);
  GeometricController<double> without(v, designed_geometric(v, 500));
  without.update(still_at(Vector3<double>::Zero()), hover_at(Vector3<double>(0, 0, 1)), dt);
  CHECK(std::fabs(without.update(still_at(Vector3<double>(0, theta, 0)), sp, dt).angular_accel_command[1]) < 1e-9);
}

TEST_CASE("The geometric controller refuses bad input as the sliding-mode controller does", "[geometric][guards]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  GeometricController<double> controller(v, designed_geometric(v, 500));
  SlidingModeController<double> smc(v, quadsmc_test::designed_config(v, 500));
  BodyState<double> bad = still_at(Vector3<double>::Zero());
  bad[StateIndex::phi_dot] = nan;
  const Setpoint<double> sp = hover_at(Vector3<double>(0, 0, 1));
  const ControlOutput<double> out = controller.update(bad, sp, 2e-3);
  CHECK(out.status == smc.update(bad, sp, 2e-3).status);
  CHECK((out.status & status_state_nonfinite) != 0);
  CHECK(out.thrust == Approx(v.mass * v.gravity).epsilon(1e-12));
  CHECK(all_finite(out.rotor_speed));
  // a NaN setpoint: the last valid one is held and said so
  Setpoint<double> bad_sp = sp;
  bad_sp.yaw = nan;
  const ControlOutput<double> held = controller.update(still_at(Vector3<double>::Zero()), bad_sp, 2e-3);
  CHECK((held.status & status_setpoint_nonfinite) != 0);
  CHECK(held.thrust_request == Approx(v.mass * v.gravity).epsilon(1e-12));
  CHECK((controller.update(still_at(Vector3<double>::Zero()), sp, -1.0).status & status_dt_invalid) != 0);
  // a bad gain is named, and the output is all-zero
  GeometricConfig<double> broken = designed_geometric(v, 500);
  broken.gains.rate[1] = 0;
  GeometricController<double> refused(v, broken);
  REQUIRE(refused.config_error() != nullptr);
  CHECK(std::string(refused.config_error()).find("gains.rate") != std::string::npos);
  CHECK(refused.update(still_at(Vector3<double>::Zero()), sp, 2e-3).status == status_config_invalid);
}

TEST_CASE("The designed gains place the sliding-mode design's poles", "[geometric][design]") {
  for (const double rate : {100.0, 500.0}) {
    for (const VehicleParams<double>& v : {presets::crazyflie<double>(), presets::hummingbird<double>()}) {
      const GeometricConfig<double> g = designed_geometric(v, rate);
      const SmcConfig<double> s = quadsmc_test::designed_config(v, rate);
      // position: (s + w_p)^2 with w_p the SMC's lambda = k/Phi
      const double w_p = s.gains.lambda[Channel::x];
      CHECK(g.gains.position[0] == Approx(w_p * w_p));
      CHECK(g.gains.velocity[2] == Approx(2 * w_p));
      // roll: (s + w_a)(s + 2 w_a) with w_a the SMC's lambda_phi and k/Phi = 2 w_a
      const double w_a = s.gains.lambda[Channel::phi];
      CHECK(s.gains.k[Channel::phi] / s.gains.boundary_layer[Channel::phi] == Approx(2 * w_a));
      CHECK(g.gains.attitude[0] == Approx(2 * w_a * w_a));
      CHECK(g.gains.rate[0] == Approx(3 * w_a));
      CHECK(g.gains.rate[2] == Approx(3 * s.gains.lambda[Channel::psi]));
    }
  }
}

// Measured (100 Hz / 500 Hz): circle RMS 19.2 / 19.2 mm on the Crazyflie and 12.3 / 12.3 mm on
// the 0.68 kg preset (the sliding-mode controller: 3.5 to 3.9 mm); step overshoot below 0.03 mm,
// within 5 cm after 1.80 to 1.94 s; +30 % mass: 0.365 to 0.369 m RMS, the sag 0.3 g / (k_x/m).
TEST_CASE("Designed geometric gains fly the circle and a step without integral windup", "[geometric][flight]") {
  const VehicleParams<double> v = GENERATE(presets::crazyflie<double>(), presets::hummingbird<double>());
  const double rate = GENERATE(100.0, 500.0);
  const GeometricConfig<double> config = designed_geometric(v, rate);
  GeometricController<double> circle_controller(v, config);
  const quadsmc_test::FlightFigures circle = quadsmc_test::fly_designed_path(v, circle_controller, rate, false);
  GeometricController<double> step_controller(v, config);
  const quadsmc_test::FlightFigures step = quadsmc_test::fly_designed_path(v, step_controller, rate, true);
  GeometricController<double> heavy_controller(v, config);
  const quadsmc_test::FlightFigures heavy = quadsmc_test::fly_designed_path(v, heavy_controller, rate, false, 0.3);
  INFO("mass " << v.mass << " kg, " << rate << " Hz: circle RMS " << circle.rms << " m, max " << circle.max_error
               << " m; step overshoot " << step.overshoot << " m, within 5 cm after " << step.settle_time
               << " s; +30 % mass circle RMS " << heavy.rms << " m");
  REQUIRE(circle.finite);
  REQUIRE(step.finite);
  CHECK(circle.rms < 0.04);
  CHECK(step.overshoot < 1e-3);  // no integral to wind up: no overshoot
  CHECK(step.settle_time < 2.5);
  // no integral: the heavier vehicle hangs where k_x e_z = 0.3 g, below the whole circle
  CHECK(heavy.rms == Approx(0.3 * v.gravity / config.gains.position[2]).epsilon(0.03));
  CHECK((circle.status & status_tracking_lost) == 0);
}
