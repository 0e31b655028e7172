// Super-twisting (SlidingAlgorithm::super_twisting): the law's closed form, its order of accuracy
// under sampling against the first-order sign law's, the designed gains in closed loop, and how
// the controller guards, refuses and retunes it.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::same_bits;

namespace {

SmcConfig<double> designed_super_twisting(const VehicleParams<double>& v, double control_rate) {
  DesignSpec<double> spec;
  spec.control_rate = control_rate;
  spec.algorithm = SlidingAlgorithm::super_twisting;
  return design_config(v, spec);
}

// The same without the reference model: the laws act on the setpoint itself, so that a held
// offset is a constant error.
SmcConfig<double> on_the_setpoint(SmcConfig<double> c) {
  c.reference_model.bandwidth = 0;
  return c;
}

// max |S| over t in [10 s, 20 s] of one channel's law on x'' = u + d(t), d = 0.5 sin t (|d'| <= 0.5),
// from x = 0.3 m at rest, the law sampled every dt with u held in between (the plant exact for a
// constant u, d by 64 midpoint substeps).
double sampled_residual(SlidingAlgorithm algorithm, double dt) {
  // lambda = 1, k = 1 > |d| for sign (and super-twisting's linear term S); Levant's k1 = 1.5 sqrt(C),
  // k2 = 1.1 C for C = |d'| = 0.5
  const SlidingLaw<double> law{1.0, 1.0, 1.0, 1.0, 0.0, 1.5 * std::sqrt(0.5), 1.1 * 0.5};
  double x = 0.3, x_rate = 0.0, w = 0.0, worst = 0.0;
  const long steps = std::lround(20.0 / dt);
  const int substeps = 64;
  for (long k = 0; k < steps; ++k) {
    const double t = double(k) * dt;
    const ChannelError<double> e{-x, -x_rate, 0.0};
    double surface = 0.0, u = 0.0;
    if (algorithm == SlidingAlgorithm::super_twisting) {
      u = super_twisting_law(law, e, w, surface);
      w = twisting_step(law, surface, w, dt, true, 100.0);
    } else {
      u = sliding_law(law, SwitchingFunction::sign, e, surface);
    }
    if (t >= 10.0) worst = std::max(worst, std::fabs(surface));
    const double h = dt / substeps;
    for (int j = 0; j < substeps; ++j) {
      const double a = u + 0.5 * std::sin(t + (j + 0.5) * h);
      x += x_rate * h + 0.5 * a * h * h;
      x_rate += a * h;
    }
  }
  return worst;
}

struct Flight {
  double rms = 0;        // position error over t >= 5 s (m)
  double thrust_tv = 0;  // total variation of the mixer's collective thrust over t >= 5 s (N)
  double yaw_rms = 0;    // yaw error over t >= 5 s (rad), the reference's yaw 0
  bool finite = true;
};

// A 1 m circle at 0.2 Hz, 25 s from hover at its start, on the rigid-body plant with first-order
// motors and rotor drag; the plant's mass (1 + mass_error) times the controller's.
Flight fly_circle(const VehicleParams<double>& v, const SmcConfig<double>& config, double control_rate,
                  double mass_error = 0) {
  PlantConfig<double> pc = quadsmc_test::rigid_first_order_plant(v);
  pc.vehicle.mass *= 1 + mass_error;
  Plant<double> plant(pc);
  SlidingModeController<double> controller(v, config);
  REQUIRE(controller.config_error() == nullptr);
  const Reference<double> ref = quadsmc_test::designed_circle();
  ClosedLoopSpec<double> spec_loop;
  REQUIRE(quadsmc_test::circle_flight_spec(pc.vehicle, ref, control_rate, spec_loop) == LoopConfigError::none);
  Flight f;
  TrackingError<double> tracking(5.0);
  double last_thrust = std::numeric_limits<double>::quiet_NaN(), yaw_squared = 0;
  long samples = 0;
  const auto observe = [&](const Tick<double>& t) {
    f.finite = f.finite && all_finite(t.state);
    tracking(t);
    if (t.time >= 5) {
      yaw_squared += t.state[StateIndex::psi] * t.state[StateIndex::psi];
      ++samples;
    }
    if (t.time >= 5 && t.control_tick) {
      if (!std::isnan(last_thrust)) f.thrust_tv += std::fabs(t.control.thrust - last_thrust);
      last_thrust = t.control.thrust;
    }
    return f.finite;
  };
  simulate_closed_loop(spec_loop, plant, controller, ref, PerfectMeasurement<double>{}, observe);
  f.rms = tracking.rms_position();
  f.yaw_rms = std::sqrt(yaw_squared / double(samples));
  return f;
}

BodyState<double> at_rest(const Vector3<double>& position) {
  return make_body_state<double>(position, Vector3<double>::Zero(), Vector3<double>::Zero(), Vector3<double>::Zero());
}

}  // namespace

TEST_CASE(
    "Super-twisting: v = xdd_d + lambda edot + k S / Phi + k1 |S|^(1/2) sign(S) + w, and w steps by k2 dt sign(S)",
    "[smc][super-twisting]") {
  // lambda 2, k 0.5, Phi 0.25: the linear term is 2 S
  const SlidingLaw<double> law{2.0, 0.5, 0.25, 4.0, 0.0, 2.0, 3.0};
  double surface = 0;
  // e = 0.5, edot = 0.25: S = 0.25 + 2 * 0.5 = 1.25
  CHECK(super_twisting_law(law, ChannelError<double>{0.5, 0.25, 0.1}, 0.3, surface) ==
        Approx(0.1 + 2.0 * 0.25 + 2.0 * 1.25 + 2.0 * std::sqrt(1.25) + 0.3).epsilon(1e-15));
  CHECK(surface == Approx(1.25).epsilon(1e-15));
  // S = -1.25: the linear and root terms change sign, not the rest
  CHECK(super_twisting_law(law, ChannelError<double>{-0.5, -0.25, 0.1}, 0.3, surface) ==
        Approx(0.1 - 2.0 * 0.25 - 2.0 * 1.25 - 2.0 * std::sqrt(1.25) + 0.3).epsilon(1e-15));
  CHECK(twisting_step(law, 1.25, 0.3, 0.01, true, 10.0) == Approx(0.33).epsilon(1e-15));
  CHECK(twisting_step(law, -1.25, 0.3, 0.01, true, 10.0) == Approx(0.27).epsilon(1e-15));
  CHECK(same_bits(twisting_step(law, 0.0, 0.3, 0.01, true, 10.0), 0.3));    // sign(0) = 0
  CHECK(same_bits(twisting_step(law, 1.25, 0.3, 0.01, false, 10.0), 0.3));  // held
  CHECK(same_bits(twisting_step(law, 1.25, 0.3, 0.01, true, 0.31), 0.31));  // bounded
  CHECK(same_bits(twisting_step(law, -1.25, -0.3, 0.01, true, 0.31), -0.31));
}

TEST_CASE("Sampled every dt, super-twisting keeps |S| of order dt^2 where the sign law keeps it of order dt",
          "[smc][super-twisting]") {
  // Levant, Automatica 43(4), 2007: with sampling step tau a 2-sliding law gives |S| = O(tau^2),
  // the first-order discontinuous law |S| = O(tau)
  const double dt[] = {2e-3, 1e-3, 5e-4};
  double sta[3], sign[3];
  for (int i = 0; i < 3; ++i) {
    sta[i] = sampled_residual(SlidingAlgorithm::super_twisting, dt[i]);
    sign[i] = sampled_residual(SlidingAlgorithm::first_order, dt[i]);
  }
  for (int i = 0; i < 2; ++i) {
    const double sta_order = std::log2(sta[i] / sta[i + 1]), sign_order = std::log2(sign[i] / sign[i + 1]);
    INFO("dt " << dt[i] << ": super-twisting order " << sta_order << ", sign order " << sign_order);
    CHECK(sta_order > 1.8);  // measured 1.90 and 2.00
    CHECK(sta_order < 2.2);
    CHECK(sign_order > 0.9);  // measured 1.01 and 1.00
    CHECK(sign_order < 1.1);
  }
  CHECK(sta[1] < sign[1] / 200);  // measured 2.9e-6 against 1.5e-3 m/s at dt = 1 ms
}

TEST_CASE("Behind a first-order lag tau, super-twisting keeps a limit cycle of |S| = 0.70 C tau^2 at 0.22 / tau Hz",
          "[smc][super-twisting][design]") {
  // S' = -a, tau a' = u - a: the law's own functions, k1 = 1.5 sqrt(C), k2 = 1.1 C, no linear
  // term, integrated with a step of tau / 2000 for 400 tau; the cycle measured over the second half
  const auto cycle = [](double rate, double tau) {
    const SlidingLaw<double> law{0.0, 0.0, 1.0, 1.0, 0.0, 1.5 * std::sqrt(rate), 1.1 * rate};
    const double h = tau / 2000;
    const long steps = 800000;
    double s = 0.1 * rate * tau * tau, a = 0, w = 0, worst = 0, surface = 0;
    long crossings = 0;
    for (long k = 0; k < steps; ++k) {
      const ChannelError<double> e{0.0, s, 0.0};  // lambda 0: S = edot, the law on S itself
      const double u = super_twisting_law(law, e, w, surface);
      w = twisting_step(law, surface, w, h, true, 1e30);
      const double next = s - a * h;
      a += (u - a) / tau * h;
      if (k >= steps / 2) {
        worst = std::max(worst, std::fabs(s));
        crossings += (next > 0) != (s > 0);
      }
      s = next;
    }
    return std::make_pair(worst / (rate * tau * tau), double(crossings) / 2 / (200 * tau) * tau);
  };
  const auto crazyflie = cycle(5.0, 0.072), slow = cycle(1.0, 1.0);
  INFO("|S| / (C tau^2): " << crazyflie.first << ", " << slow.first << "; f tau: " << crazyflie.second << ", "
                           << slow.second);
  CHECK(crazyflie.first == Approx(0.70).epsilon(0.03));  // gain_design.hpp: twisting_cycle_error 0.5 = 0.70 / 1.40
  CHECK(crazyflie.second == Approx(0.2225).epsilon(0.03));
  CHECK(slow.first == Approx(crazyflie.first).epsilon(1e-3));  // the cycle scales as C tau^2, 1 / tau
  CHECK(slow.second == Approx(crazyflie.second).epsilon(1e-2));

  // the design holds its error 0.5 C tau^3 to 1 mrad on the Crazyflie's slow rotors
  const VehicleParams<double> cf = presets::crazyflie<double>();
  const SmcConfig<double> sta = designed_super_twisting(cf, 500.0);
  const double tau = cf.rotor.time_constant + 0.5 / 500.0;
  for (int c = Channel::psi; c <= Channel::phi; ++c) {
    CHECK(sta.gains.twisting_sign_gain[c] == Approx(1.1 * 1e-3 / (0.5 * tau * tau * tau)).epsilon(1e-12));
  }
}

TEST_CASE("Designed super-twisting flies the Crazyflie circle without a boundary layer and without chattering",
          "[smc][super-twisting][design]") {
  const VehicleParams<double> cf = presets::crazyflie<double>();
  const SmcConfig<double> first_order = quadsmc_test::designed_config(cf, 500.0);
  SmcConfig<double> sign = first_order;
  sign.gains.switching = SwitchingFunction::sign;
  const SmcConfig<double> sta = designed_super_twisting(cf, 500.0);
  CHECK(sta.gains.algorithm == SlidingAlgorithm::super_twisting);
  CHECK((sta.gains.integral_gain.array() == 0.0).all());

  const Flight with_sat = fly_circle(cf, first_order, 500.0);
  const Flight with_sign = fly_circle(cf, sign, 500.0);
  const Flight with_sta = fly_circle(cf, sta, 500.0);
  INFO("RMS (mm) sat " << with_sat.rms * 1e3 << ", sign " << with_sign.rms * 1e3 << ", super-twisting "
                       << with_sta.rms * 1e3 << "; thrust TV (N) sat " << with_sat.thrust_tv << ", sign "
                       << with_sign.thrust_tv << ", super-twisting " << with_sta.thrust_tv);
  INFO("yaw RMS (rad) sat " << with_sat.yaw_rms << ", super-twisting " << with_sta.yaw_rms);
  REQUIRE(with_sta.finite);
  CHECK(with_sta.rms < 1.1 * with_sat.rms);  // measured 2.00 mm against 3.86
  CHECK(with_sta.rms < 4e-3);
  CHECK(with_sta.thrust_tv < with_sign.thrust_tv / 5);  // measured 5.3 N against 261
  CHECK(with_sta.thrust_tv < 10.0);
  // the limit cycle behind the rotors' 72 ms lag, held to about 1 mrad by the design (measured
  // 0.73 mrad; 18 mrad with the attitude gains uncapped)
  CHECK(with_sta.yaw_rms < 1.5e-3);

  // twice the mass it was designed for, unknown to it: w takes up the weight, and the horizontal
  // laws are scaled by the thrust error it reads
  const Flight heavy = fly_circle(cf, sta, 500.0, 1.0);
  INFO("+100 % mass: RMS " << heavy.rms * 1e3 << " mm");
  REQUIRE(heavy.finite);
  CHECK(heavy.rms < 5.5e-3);  // measured 2.6 mm
}

TEST_CASE("Super-twisting is refused with an integral surface, and its gains have ranges",
          "[smc][super-twisting][config]") {
  const VehicleParams<double> cf = presets::crazyflie<double>();
  SmcConfig<double> c = designed_super_twisting(cf, 500.0);
  REQUIRE(validate(c) == nullptr);
  c.gains.integral_gain[Channel::z] = 1.0;
  REQUIRE(validate(c) != nullptr);
  CHECK(std::string(validate(c)).find("gains.integral_gain") != std::string::npos);
  SlidingModeController<double> refused(cf, c);
  CHECK(refused.config_error() != nullptr);
  c.gains.integral_gain.setZero();
  c.gains.algorithm = static_cast<SlidingAlgorithm>(7);
  REQUIRE(validate(c) != nullptr);
  CHECK(std::string(validate(c)).find("gains.algorithm") != std::string::npos);
}

TEMPLATE_TEST_CASE("Super-twisting under bad numbers: a safe output, and w forgotten only when it is not finite",
                   "[smc][super-twisting][guard]", float, double) {
  using Scalar = TestType;
  const VehicleParams<Scalar> cf = presets::crazyflie<Scalar>();
  const SmcConfig<Scalar> config =
      on_the_setpoint(designed_super_twisting(presets::crazyflie<double>(), 500.0)).cast<Scalar>();
  SlidingModeController<Scalar> ctl(cf, config);
  REQUIRE(ctl.config_error() == nullptr);
  Setpoint<Scalar> sp;
  sp.position = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(1));
  const BodyState<Scalar> below = at_rest(Vector3<double>(0, 0, 0.98)).cast<Scalar>();
  ControlOutput<Scalar> o;
  for (int k = 0; k < 100; ++k) o = ctl.update(below, sp, Scalar(0.002));
  const Scalar thrust_before = o.thrust;
  CHECK(double(thrust_before) > double(cf.mass * cf.gravity));  // 2 cm low: climbing

  BodyState<Scalar> bad = below;
  bad[StateIndex::theta] = std::numeric_limits<Scalar>::quiet_NaN();
  o = ctl.update(bad, sp, Scalar(0.002));
  CHECK((o.status & status_state_nonfinite) != 0u);
  CHECK(o.is_fallback());
  CHECK(all_finite(o.rotor_speed));
  // a refused state leaves w as it was: the next good update goes on from it
  SlidingModeController<Scalar> unbroken(cf, config);
  for (int k = 0; k < 100; ++k) unbroken.update(below, sp, Scalar(0.002));
  const ControlOutput<Scalar> a = ctl.update(below, sp, Scalar(0.002)), b = unbroken.update(below, sp, Scalar(0.002));
  for (int i = 0; i < 4; ++i) CHECK(quadsmc_test::same_bits(a.rotor_speed[i], b.rotor_speed[i]));
  // a bad dt holds w: the command is the one the same state gave with w unchanged
  const ControlOutput<Scalar> held = ctl.update(below, sp, std::numeric_limits<Scalar>::quiet_NaN());
  CHECK((held.status & status_dt_invalid) != 0u);
  CHECK(all_finite(held.rotor_speed));
}

TEST_CASE("retune() keeps super-twisting's w as a force, through a new mass and a change of law",
          "[smc][super-twisting][retune]") {
  const VehicleParams<double> cf = presets::crazyflie<double>();
  VehicleParams<double> heavier = cf;
  heavier.mass = 0.030;
  const SmcConfig<double> sta = on_the_setpoint(designed_super_twisting(cf, 500.0));
  Setpoint<double> sp;
  sp.position = Vector3<double>(0.0, 0.0, 1.0);
  const BodyState<double> x = at_rest(Vector3<double>(0, 0, 1));
  SlidingModeController<double> flown(cf, sta), retuned(cf, sta);
  for (int k = 0; k < 500; ++k) {  // 1 s 2 cm low, then at the setpoint: w builds up
    const BodyState<double> s = k < 250 ? at_rest(Vector3<double>(0, 0, 0.98)) : x;
    flown.update(s, sp, 0.002);
    retuned.update(s, sp, 0.002);
  }
  REQUIRE(retuned.retune(sta) == nullptr);
  const ControlOutput<double> a = flown.update(x, sp, 0.002), b = retuned.update(x, sp, 0.002);
  for (int i = 0; i < 4; ++i) CHECK(quadsmc_test::same_bits(a.rotor_speed[i], b.rotor_speed[i]));
  const double held_thrust = b.thrust;
  CHECK(std::fabs(held_thrust - cf.mass * cf.gravity) > 1e-3);  // w holds a force of its own

  // a corrected mass: the force w gives goes on, the thrust does not jump
  REQUIRE(retuned.retune(heavier, sta) == nullptr);
  CHECK(retuned.update(x, sp, 0.002).thrust == Approx(held_thrust).epsilon(1e-6));

  // to the first-order law and back: w's force passes to the z integral and back, no jump
  const SmcConfig<double> first_order = on_the_setpoint(quadsmc_test::designed_config(cf, 500.0));
  REQUIRE(flown.retune(first_order) == nullptr);
  CHECK(flown.update(x, sp, 0.002).thrust == Approx(held_thrust).epsilon(1e-6));
  REQUIRE(flown.retune(sta) == nullptr);
  CHECK(flown.update(x, sp, 0.002).thrust == Approx(held_thrust).epsilon(1e-6));
  // a law without an integral term forgets it: the paper's hover weight
  SmcConfig<double> no_integral = first_order;
  no_integral.gains.integral_gain.setZero();
  REQUIRE(flown.retune(no_integral) == nullptr);
  CHECK(flown.update(x, sp, 0.002).thrust == Approx(cf.mass * cf.gravity).epsilon(1e-6));
}
