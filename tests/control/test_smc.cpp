// The sliding-mode controller: sliding condition, attitude extraction, inverse dynamics,
// and the guards on bad numbers.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::Rng;
using quadsmc_test::Tol;

namespace {

template <class Scalar>
SmcConfig<Scalar> test_config(SwitchingFunction sw, AttitudeExtraction ex = AttitudeExtraction::paper_model,
                              bool integral = false) {
  SmcConfig<Scalar> c = presets::paper_config<Scalar>(ex);
  if (integral) c.gains.integral_gain << Scalar(0.5), Scalar(0.7), Scalar(2), Scalar(1.5), Scalar(0.3), Scalar(0.4);
  c.gains.switching = sw;
  c.angle_derivatives = DesiredAngleDerivatives::zero;
  return c;
}

// A state near the setpoint: small errors, so no limit of the controller engages.
template <class Scalar>
BodyState<Scalar> near_hover(Rng& rng, const Setpoint<Scalar>& sp) {
  const Vector3<Scalar> eta(Scalar(double(sp.yaw) + rng.uniform(-0.4, 0.4)), Scalar(rng.uniform(-0.1, 0.1)),
                            Scalar(rng.uniform(-0.1, 0.1)));
  return make_body_state<Scalar>(Vector3<Scalar>(sp.position + rng.vec3<Scalar>(-0.4, 0.4)),
                                 Vector3<Scalar>(sp.velocity + rng.vec3<Scalar>(-0.4, 0.4)), eta,
                                 rng.vec3<Scalar>(-0.5, 0.5));
}

// The invariants every output keeps (control/output_invariants.hpp), with the default limits.
template <class Scalar>
bool outputs_finite_and_bounded(const VehicleParams<Scalar>& v, const ControlOutput<Scalar>& o) {
  return all_finite(o.surface) && OutputBounds<Scalar>::from(v, SmcLimits<Scalar>{}).violations(o) == 0;
}

}  // namespace

TEMPLATE_TEST_CASE("Sliding condition S Sdot < 0 outside the boundary layer, every channel and switching function",
                   "[smc]", float, double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  Rng rng(5);
  for (const bool integral : {false, true})
    for (const SwitchingFunction sw :
         {SwitchingFunction::sign, SwitchingFunction::saturation, SwitchingFunction::tanh}) {
      SlidingModeController<Scalar> ctl(v, test_config<Scalar>(sw, AttitudeExtraction::paper_model, integral));
      REQUIRE(ctl.config_error() == nullptr);
      const SmcGains<Scalar>& g = ctl.config().gains;
      int outside = 0;
      for (int trial = 0; trial < 400; ++trial) {
        Setpoint<Scalar> sp;
        sp.position = rng.vec3<Scalar>(-2, 2);
        sp.velocity = rng.vec3<Scalar>(-0.3, 0.3);
        sp.acceleration = rng.vec3<Scalar>(-0.3, 0.3);
        sp.yaw = Scalar(rng.uniform(-3, 3));
        sp.yaw_rate = Scalar(rng.uniform(-0.3, 0.3));
        sp.yaw_accel = Scalar(rng.uniform(-0.3, 0.3));
        const BodyState<Scalar> s = near_hover(rng, sp);
        ctl.reset();
        const ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
        // the laws hold as written only where no limit engaged (rare at these errors)
        if ((o.status & (status_tilt_limited | status_vertical_accel_limited)) != 0u) continue;
        // Each channel as the double integrator the law was designed on (eq. (23)):
        // xdd = u_x, ydd = u_y, zdd = U_z - g, psidd = tau~_psi, thetadd = tau~_theta, phidd = tau~_phi.
        const Scalar ref_accel[6] = {sp.acceleration[0], sp.acceleration[1], sp.acceleration[2],
                                     sp.yaw_accel,       Scalar(0),          Scalar(0)};
        const Scalar plant_accel[6] = {
            o.accel_command[0],         o.accel_command[1],         o.accel_command[2] - v.gravity,
            o.angular_accel_command[0], o.angular_accel_command[1], o.angular_accel_command[2]};
        const Scalar error_rate[6] = {sp.velocity[0] - s[StateIndex::x_dot],
                                      sp.velocity[1] - s[StateIndex::y_dot],
                                      sp.velocity[2] - s[StateIndex::z_dot],
                                      sp.yaw_rate - s[StateIndex::psi_dot],
                                      -s[StateIndex::theta_dot],
                                      -s[StateIndex::phi_dot]};
        // with an integral surface, Sdot gains lambda_I e
        const Scalar error[6] = {sp.position[0] - s[StateIndex::x],  sp.position[1] - s[StateIndex::y],
                                 sp.position[2] - s[StateIndex::z],  wrap_pi(sp.yaw - s[StateIndex::psi]),
                                 o.theta_ref - s[StateIndex::theta], o.phi_ref - s[StateIndex::phi]};
        for (int c = 0; c < Channel::count; ++c) {
          const Scalar surface = o.surface[c];
          // Sdot = xdd_d - xdd + lambda edot
          const Scalar surface_rate =
              ref_accel[c] - plant_accel[c] + g.lambda[c] * error_rate[c] + g.integral_gain[c] * error[c];
          if (std::abs(surface) > g.boundary_layer[c]) {
            ++outside;
            INFO("integral " << integral << " switching " << int(sw) << " channel " << c << " S " << surface << " Sdot "
                             << surface_rate);
            CHECK(surface * surface_rate < Scalar(0));
            // and |Sdot| = k for sign and sat outside the layer (reaching law of docs/model.md)
            if (sw != SwitchingFunction::tanh) {
              CHECK(double(std::abs(surface_rate)) == Approx(double(g.k[c])).epsilon(double(Tol<Scalar>::loose)));
            }
          } else if (sw != SwitchingFunction::sign) {
            CHECK(surface * surface_rate <= Scalar(0));
          }
        }
      }
      CHECK(outside > 100);  // the check above ran on many points
    }
}

TEMPLATE_TEST_CASE("Desired roll and pitch make the model's acceleration equal the position laws' command", "[smc]",
                   float, double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  Rng rng(9);
  for (const AttitudeExtraction ex : {AttitudeExtraction::paper_model, AttitudeExtraction::rigid_body}) {
    SlidingModeController<Scalar> ctl(v, test_config<Scalar>(SwitchingFunction::saturation, ex));
    for (int trial = 0; trial < 200; ++trial) {
      Setpoint<Scalar> sp;
      sp.position = rng.vec3<Scalar>(-1, 1);
      BodyState<Scalar> s = near_hover(rng, sp);
      s[StateIndex::psi] = Scalar(rng.uniform(-3, 3));
      ctl.reset();
      ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
      // Fly at the desired angles (the paper's theta_d uses the measured roll: iterate to the fixed point).
      for (int it = 0; it < 30; ++it) {
        s[StateIndex::theta] = o.theta_ref;
        s[StateIndex::phi] = o.phi_ref;
        ctl.reset();
        o = ctl.update(s, sp, Scalar(0.001));
      }
      REQUIRE((o.status & status_tilt_limited) == 0u);
      const auto a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
      Vector3<Scalar> accel;
      if (ex == AttitudeExtraction::paper_model) {
        accel = paper_translational_acceleration(v, a, o.thrust_request);
      } else {
        accel = o.thrust_request / v.mass * rotation_matrix(s[StateIndex::psi], a).col(2);
        accel[2] -= v.gravity;
      }
      Vector3<Scalar> expected = o.accel_command;
      expected[2] -= v.gravity;
      CHECK(double((accel - expected).norm()) <= double(Tol<Scalar>::loose) * 10);
    }
  }
}

TEMPLATE_TEST_CASE("Inverse dynamics: the allocated torques give the commanded angular accelerations", "[smc]", float,
                   double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  Rng rng(13);
  SlidingModeController<Scalar> ctl(v, test_config<Scalar>(SwitchingFunction::saturation));
  for (int trial = 0; trial < 300; ++trial) {
    Setpoint<Scalar> sp;
    const BodyState<Scalar> s = near_hover(rng, sp);
    ctl.reset();
    const ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
    if ((o.status & (status_roll_pitch_saturated | status_yaw_saturated)) != 0u) continue;
    const auto a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
    const Vector3<Scalar> lagrange = euler_lagrange_angular_acceleration(v, a, euler_rates(s), o.torque);
    CHECK(double((lagrange - o.angular_accel_command).norm()) <=
          double(Tol<Scalar>::loose) * 10 * std::max(1.0, double(o.angular_accel_command.norm())));
  }
}

TEST_CASE("Yaw error is wrapped into the half-open interval from -pi to pi", "[smc]") {
  CHECK(wrap_pi(0.1 + 20 * pi<double>()) == Approx(0.1));
  CHECK(wrap_pi(-0.1 - 14 * pi<double>()) == Approx(-0.1));
  CHECK(wrap_pi(pi<double>()) == Approx(pi<double>()));
  CHECK(wrap_pi(-pi<double>()) == Approx(pi<double>()));
  CHECK(wrap_pi(3 * pi<float>()) == Approx(pi<float>()));
  const VehicleParams<double> v = presets::paper<double>();
  SlidingModeController<double> ctl(v, test_config<double>(SwitchingFunction::saturation));
  Setpoint<double> sp;
  sp.yaw = 0.1 + 10 * 2 * pi<double>();  // ten turns ahead
  const BodyState<double> s = BodyState<double>::Zero();
  const ControlOutput<double> o = ctl.update(s, sp, 0.001);
  CHECK(o.surface[Channel::psi] == Approx(ctl.config().gains.lambda[Channel::psi] * 0.1));
}

TEMPLATE_TEST_CASE("At the setpoint in hover the output is hover thrust and no torque", "[smc]", float, double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  SlidingModeController<Scalar> ctl(v, presets::paper_config<Scalar>());
  Setpoint<Scalar> sp;
  sp.position = Vector3<Scalar>(Scalar(1), Scalar(2), Scalar(3));
  sp.yaw = Scalar(0.5);
  BodyState<Scalar> s = BodyState<Scalar>::Zero();
  s[StateIndex::x] = Scalar(1);
  s[StateIndex::y] = Scalar(2);
  s[StateIndex::z] = Scalar(3);
  s[StateIndex::psi] = Scalar(0.5);
  for (int k = 0; k < 1000; ++k) {
    const ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
    REQUIRE(o.status == status_ok);
    REQUIRE(double(o.thrust) == Approx(double(v.mass * v.gravity)).epsilon(double(Tol<Scalar>::relative) * 10));
    REQUIRE(double(o.torque.norm()) <= double(Tol<Scalar>::relative));
    REQUIRE(double(o.rotor_speed.maxCoeff() - o.rotor_speed.minCoeff()) <= double(Tol<Scalar>::loose));
  }
}

TEMPLATE_TEST_CASE("Bad numbers give finite, bounded outputs and a status that names them", "[smc][guard]", float,
                   double) {
  using Scalar = TestType;
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  const Scalar inf = std::numeric_limits<Scalar>::infinity();
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  SlidingModeController<Scalar> ctl(v, presets::paper_config<Scalar>());
  Setpoint<Scalar> sp;
  sp.position = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(1));
  BodyState<Scalar> good = BodyState<Scalar>::Zero();
  good[StateIndex::z] = Scalar(1);

  SECTION("NaN or infinity in any state entry: safe hover output") {
    for (int i = 0; i < StateIndex::body_size; ++i) {
      for (const Scalar bad : {nan, inf, -inf}) {
        BodyState<Scalar> s = good;
        s[i] = bad;
        const ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
        CHECK(outputs_finite_and_bounded(v, o));
        CHECK((o.status & status_state_nonfinite) != 0u);
        CHECK(o.is_fallback());
        CHECK(double(o.thrust) == Approx(double(v.mass * v.gravity)).epsilon(1e-4));
      }
    }
  }
  SECTION("non-finite setpoint: the last valid one is held") {
    const ControlOutput<Scalar> reference = ctl.update(good, sp, Scalar(0.001));
    Setpoint<Scalar> bad = sp;
    bad.velocity[1] = nan;
    const ControlOutput<Scalar> o = ctl.update(good, bad, Scalar(0.001));
    CHECK(outputs_finite_and_bounded(v, o));
    CHECK((o.status & status_setpoint_nonfinite) != 0u);
    CHECK(double(o.thrust) == Approx(double(reference.thrust)).epsilon(1e-4));
    SlidingModeController<Scalar> fresh(v, presets::paper_config<Scalar>());
    bad.yaw = inf;
    const ControlOutput<Scalar> first = fresh.update(good, bad, Scalar(0.001));  // nothing valid yet
    CHECK(outputs_finite_and_bounded(v, first));
    CHECK((first.status & status_setpoint_nonfinite) != 0u);
  }
  SECTION("bad dt: the command filter is frozen, the output stays finite") {
    for (const Scalar dt : {nan, inf, Scalar(-1), Scalar(0), Scalar(10)}) {
      const ControlOutput<Scalar> o = ctl.update(good, sp, dt);
      CHECK(outputs_finite_and_bounded(v, o));
      CHECK((o.status & status_dt_invalid) != 0u);
    }
  }
  SECTION("singular and extreme attitudes: gimbal lock, 90 degrees of roll, inverted") {
    const Scalar half_pi = pi<Scalar>() / Scalar(2);
    for (const Vector3<Scalar>& eta :
         {Vector3<Scalar>(Scalar(0), half_pi, Scalar(0)), Vector3<Scalar>(Scalar(0), -half_pi, Scalar(0.3)),
          Vector3<Scalar>(Scalar(0), Scalar(0), half_pi), Vector3<Scalar>(Scalar(1), Scalar(0), pi<Scalar>()),
          Vector3<Scalar>(Scalar(0), Scalar(2), Scalar(0.3))}) {
      BodyState<Scalar> s = good;
      s[StateIndex::psi] = eta[0];
      s[StateIndex::theta] = eta[1];
      s[StateIndex::phi] = eta[2];
      s[StateIndex::phi_dot] = Scalar(5);
      const ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
      CHECK(outputs_finite_and_bounded(v, o));
      CHECK((o.status & status_thrust_tilt_limited) != 0u);
    }
    BodyState<Scalar> s = good;
    s[StateIndex::theta] = half_pi;
    CHECK((ctl.update(s, sp, Scalar(0.001)).status & status_attitude_singular) != 0u);
  }
  SECTION("a commanded free fall (U_z <= 0) is floored, never a negative thrust") {
    Setpoint<Scalar> down = sp;
    down.position[2] = Scalar(-50);
    down.acceleration[2] = Scalar(-30);
    const ControlOutput<Scalar> o = ctl.update(good, down, Scalar(0.001));
    CHECK(outputs_finite_and_bounded(v, o));
    CHECK((o.status & status_vertical_accel_limited) != 0u);
    CHECK(o.accel_command[2] >= ctl.config().limits.min_vertical_accel);
  }
  SECTION("an impossible setpoint: tilt limited, thrust saturated, all bounded") {
    Setpoint<Scalar> far = sp;
    far.position = Vector3<Scalar>(Scalar(1e4), Scalar(-1e4), Scalar(1e4));
    far.acceleration = Vector3<Scalar>(Scalar(40), Scalar(-40), Scalar(40));  // 4 g sideways, 5 g up
    const ControlOutput<Scalar> o = ctl.update(good, far, Scalar(0.001));
    CHECK(outputs_finite_and_bounded(v, o));
    CHECK((o.status & status_tilt_limited) != 0u);
    CHECK((o.status & status_thrust_saturated) != 0u);
    CHECK(std::abs(o.theta_ref) <= ctl.config().limits.max_tilt);
  }
  SECTION("huge finite state values are refused before any law can overflow") {
    for (int i = 0; i < StateIndex::body_size; ++i) {
      BodyState<Scalar> s = good;
      s[i] = std::numeric_limits<Scalar>::max();
      const ControlOutput<Scalar> o = ctl.update(s, sp, Scalar(0.001));
      CHECK(outputs_finite_and_bounded(v, o));
      CHECK((o.status & status_state_out_of_range) != 0u);
      CHECK(o.is_fallback());
    }
    Setpoint<Scalar> far = sp;
    far.acceleration[0] = std::numeric_limits<Scalar>::max();
    const ControlOutput<Scalar> o = ctl.update(good, far, Scalar(0.001));
    CHECK(outputs_finite_and_bounded(v, o));
    CHECK((o.status & status_setpoint_out_of_range) != 0u);
  }
  SECTION("non-finite or absurd measured rotor speeds: feed-forward voltages") {
    // (the huge one was found by fuzz_controller: it overflowed eq. (14) into a NaN voltage)
    for (const Scalar bad : {nan, inf, Scalar(2.15583e37), Scalar(-1e30)}) {
      const Vector4<Scalar> speeds(Scalar(200), Scalar(200), Scalar(200), bad);
      const ControlOutput<Scalar> o = ctl.update(good, sp, Scalar(0.001), &speeds);
      CHECK(outputs_finite_and_bounded(v, o));
      CHECK((o.status & status_rotor_feedback_invalid) != 0u);
    }
  }
  SECTION("an invalid vehicle or configuration is reported and never flies") {
    VehicleParams<Scalar> broken = v;
    broken.mass = nan;
    SlidingModeController<Scalar> bad(broken, presets::paper_config<Scalar>());
    REQUIRE(bad.config_error() != nullptr);
    CHECK(std::string(bad.config_error()).find("mass") != std::string::npos);
    const ControlOutput<Scalar> o = bad.update(good, sp, Scalar(0.001));
    CHECK((o.status & status_config_invalid) != 0u);
    CHECK(all_finite(o.voltage));
    CHECK(o.voltage.isZero());
    SmcConfig<Scalar> c = presets::paper_config<Scalar>();
    c.gains.boundary_layer[Channel::theta] = Scalar(0);
    SlidingModeController<Scalar> bad_gain(v, c);
    REQUIRE(bad_gain.config_error() != nullptr);
    CHECK(std::string(bad_gain.config_error()).find("boundary_layer") != std::string::npos);
  }
}

TEST_CASE("Integral surface: winds up to exactly its anti-windup bound and no further", "[smc]") {
  const VehicleParams<double> v = presets::paper<double>();
  SmcConfig<double> c = presets::paper_config<double>();
  c.gains.integral_gain[Channel::z] = 2;
  c.limits.max_integral_accel = 0.1;  // |lambda_I int(e)| <= 0.1 m/s^2
  SlidingModeController<double> ctl(v, c);
  Setpoint<double> sp;
  sp.position[2] = 1.01;  // 1 cm below the setpoint, at rest: |S| = 0.03 < Phi, integrating
  BodyState<double> s = BodyState<double>::Zero();
  s[StateIndex::z] = 1.0;
  ControlOutput<double> o;
  for (int k = 0; k < 1000; ++k) o = ctl.update(s, sp, 0.01);  // 1000 steps would reach 0.2 m/s^2
  const double lambda_e = c.gains.lambda[Channel::z] * 0.01;
  CHECK(o.surface[Channel::z] == Approx(lambda_e + 0.1).epsilon(1e-12));
  CHECK(o.accel_command[2] - v.gravity ==
        Approx(2 * 0.01 + c.gains.k[Channel::z] * (lambda_e + 0.1) / c.gains.boundary_layer[Channel::z]).epsilon(1e-9));
  ctl.reset();
  CHECK(ctl.update(s, sp, 0.01).surface[Channel::z] == Approx(lambda_e + 2 * 0.01 * 0.01).epsilon(1e-12));
  // a non-finite dt integrates nothing
  SlidingModeController<double> frozen(v, c);
  CHECK(frozen.update(s, sp, std::nan("")).surface[Channel::z] == Approx(lambda_e).epsilon(1e-12));
}

TEST_CASE(
    "retune() takes new gains in flight: the same gains change nothing, an invalid set is refused, "
    "an integral keeps its acceleration",
    "[smc][retune]") {
  const VehicleParams<double> v = presets::crazyflie<double>();
  const SmcConfig<double> config = quadsmc_test::designed_config(v, 100.0);
  SlidingModeController<double> flown(v, config), retuned(v, config);
  Setpoint<double> sp;
  sp.position = Vector3<double>(0.3, 0.0, 1.0);
  const BodyState<double> x = make_body_state<double>(Vector3<double>(0, 0, 1), Vector3<double>::Zero(),
                                                      Vector3<double>::Zero(), Vector3<double>::Zero());
  for (int k = 0; k < 200; ++k) {  // 2 s against a 0.3 m offset: the integrals and the filter build up
    flown.update(x, sp, 0.01);
    retuned.update(x, sp, 0.01);
  }
  REQUIRE(retuned.retune(config) == nullptr);
  const ControlOutput<double> a = flown.update(x, sp, 0.01), b = retuned.update(x, sp, 0.01);
  for (int i = 0; i < 4; ++i) CHECK(quadsmc_test::same_bits(a.rotor_speed[i], b.rotor_speed[i]));  // bit for bit

  SmcConfig<double> bad = config;
  bad.limits.max_tilt = -1.0;
  REQUIRE(retuned.retune(bad) != nullptr);
  CHECK(quadsmc_test::same_bits(retuned.config().limits.max_tilt, config.limits.max_tilt));  // nothing changed

  // doubling lambda_I,x: the command moves by the law's own new term, (lambda_I' - lambda_I) e_x,
  // as the kept integral gives the same lambda_I int(e); a restarted controller loses it
  SmcConfig<double> doubled = config;
  doubled.gains.integral_gain *= 2.0;
  REQUIRE(retuned.retune(doubled) == nullptr);
  const double kept = retuned.update(x, sp, 0.01).accel_command[0];
  const double unchanged = flown.update(x, sp, 0.01).accel_command[0];
  SlidingModeController<double> restarted(v, doubled);
  const double fresh = restarted.update(x, sp, 0.01).accel_command[0];
  const double new_term = config.gains.integral_gain[Channel::x] * 0.3;
  CHECK(std::fabs((kept - unchanged) - new_term) < 0.05 * std::fabs(fresh - unchanged));
  CHECK(std::fabs(new_term) > 0.2 * std::fabs(fresh - unchanged));
}

TEST_CASE(
    "retune() before the first update takes the new vehicle as a new controller would (a corrected "
    "mass is flown at once), after updates the force held is kept instead",
    "[smc][retune]") {
  const VehicleParams<double> preset = presets::crazyflie<double>();
  VehicleParams<double> heavier = preset;
  heavier.mass = 0.030;
  const SmcConfig<double> config = quadsmc_test::designed_config(preset, 100.0);
  Setpoint<double> sp;
  sp.position = Vector3<double>(0.0, 0.0, 1.0);
  const BodyState<double> x = make_body_state<double>(Vector3<double>(0, 0, 1), Vector3<double>::Zero(),
                                                      Vector3<double>::Zero(), Vector3<double>::Zero());
  SlidingModeController<double> retuned(preset, config), fresh(heavier, config);
  REQUIRE(retuned.retune(heavier, config) == nullptr);
  const ControlOutput<double> a = retuned.update(x, sp, 0.01), b = fresh.update(x, sp, 0.01);
  for (int i = 0; i < 4; ++i) CHECK(quadsmc_test::same_bits(a.rotor_speed[i], b.rotor_speed[i]));
  CHECK(a.thrust == Approx(heavier.mass * heavier.gravity).epsilon(1e-9));

  // the same after reset(): nothing built up
  REQUIRE(retuned.retune(preset, config) == nullptr);
  retuned.reset();
  REQUIRE(retuned.retune(heavier, config) == nullptr);
  CHECK(retuned.update(x, sp, 0.01).thrust == Approx(heavier.mass * heavier.gravity).epsilon(1e-9));

  // in flight the force held goes on: the first thrust after the correction is the one before
  SlidingModeController<double> flying(preset, config);
  double before = 0.0;
  for (int k = 0; k < 50; ++k) before = flying.update(x, sp, 0.01).thrust;
  REQUIRE(flying.retune(heavier, config) == nullptr);
  CHECK(flying.update(x, sp, 0.01).thrust == Approx(before).epsilon(1e-6));
  CHECK(std::fabs(before - heavier.mass * heavier.gravity) > 0.02);
}
