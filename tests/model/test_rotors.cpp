// Rotor model (eq. (14)) and mixer (eqs. (9)-(12)).
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::Rng;
using quadsmc_test::Tol;

TEMPLATE_TEST_CASE("Integrating eq. (14) at constant voltage reaches its closed-form steady state", "[rotor]", float,
                   double) {
  using Scalar = TestType;
  const RotorParams<Scalar> r = presets::literature_rotor<Scalar>();
  for (const Scalar volts : {Scalar(0.5), Scalar(3), Scalar(7), Scalar(12)}) {
    Scalar speed = Scalar(0);
    const auto f = [&](Scalar, const Scalar& w) { return rotor_acceleration(r, w, volts); };
    for (int k = 0; k < 3000; ++k)
      speed = std::max(Scalar(0), rk4_step(f, Scalar(k) * Scalar(1e-3), speed, Scalar(1e-3)));
    const Scalar expected = steady_state_rotor_speed(r, volts);
    INFO("V = " << volts << " speed " << speed << " expected " << expected);
    CHECK(double(speed) == Approx(double(expected)).epsilon(double(Tol<Scalar>::loose)).margin(1e-6));
    if (expected > Scalar(0)) {
      // and steady_state_voltage is its inverse
      CHECK(double(steady_state_voltage(r, expected)) == Approx(double(volts)).epsilon(double(Tol<Scalar>::loose)));
    }
  }
  // docs/model.md: at V_max the speed is ~318.8 rad/s
  CHECK(double(max_rotor_speed(r)) == Approx(318.8).margin(0.1));
}

TEST_CASE("A rotor never turns backwards and the voltage is clamped to [0, V_max]", "[rotor]") {
  const RotorParams<double> r = presets::literature_rotor<double>();
  CHECK(quadsmc_test::same_bits(rotor_acceleration(r, 0.0, -5.0), 0.0));
  CHECK(rotor_acceleration(r, 100.0, 50.0) == Approx(rotor_acceleration(r, 100.0, r.voltage_max)));
  CHECK(rotor_acceleration(r, 100.0, -1.0) == Approx(rotor_acceleration(r, 100.0, 0.0)));
  double speed = 50;
  const auto f = [&](double, const double& w) { return rotor_acceleration(r, w, 0.0); };
  for (int k = 0; k < 1000; ++k) {
    speed = std::max(0.0, rk4_step(f, k * 1e-3, speed, 1e-3));
    REQUIRE(speed >= 0);
  }
  CHECK(quadsmc_test::same_bits(speed, 0.0));
}

TEMPLATE_TEST_CASE("Mixer round trip recovers thrust and torques when not saturated", "[mixer]", float, double) {
  using Scalar = TestType;
  Rng rng(42);
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  for (int trial = 0; trial < 1000; ++trial) {
    const Scalar thrust = Scalar(rng.uniform(3, 8));
    const Vector3<Scalar> torque(Scalar(rng.uniform(-0.15, 0.15)), Scalar(rng.uniform(-0.15, 0.15)),
                                 Scalar(rng.uniform(-0.01, 0.01)));
    const MixerOutput<Scalar> m = mix(v, thrust, torque);
    REQUIRE(m.saturation == mixer_ok);
    const RotorWrench<Scalar> w = rotor_wrench(v, m.rotor_speed);
    CHECK(double(w.thrust) == Approx(double(thrust)).epsilon(double(Tol<Scalar>::relative) * 10));
    for (int i = 0; i < 3; ++i) {
      CHECK(double(w.torque[i]) ==
            Approx(double(torque[i])).margin(double(Tol<Scalar>::relative) * 10 * double(thrust)));
    }
  }
}

TEST_CASE("Mixer saturation keeps roll/pitch first, never a negative thrust, and says what it gave up", "[mixer]") {
  const VehicleParams<double> v = presets::paper<double>();
  const double force_max = v.rotor.thrust_coeff * std::pow(max_rotor_speed(v.rotor), 2);
  const auto in_range = [&](const MixerOutput<double>& m) {
    for (int i = 0; i < 4; ++i) {
      if (!(m.rotor_force[i] >= 0 && m.rotor_force[i] <= force_max * (1 + 1e-12))) return false;
    }
    return true;
  };
  SECTION("a yaw request beyond reach is scaled, roll and pitch are kept exactly") {
    const Vector3<double> torque(0.05, -0.08, 5.0);
    const MixerOutput<double> m = mix(v, 5.1, torque);
    CHECK(in_range(m));
    CHECK((m.saturation & mixer_yaw_scaled) != 0);
    CHECK((m.saturation & mixer_roll_pitch_scaled) == 0);
    CHECK(m.wrench.torque[0] == Approx(0.05));
    CHECK(m.wrench.torque[1] == Approx(-0.08));
    CHECK(m.wrench.torque[2] > 0);
    CHECK(m.wrench.torque[2] < 5.0);
  }
  SECTION("roll and pitch beyond reach are scaled together, their ratio kept") {
    const Vector3<double> torque(3.0, 1.5, 0.0);
    const MixerOutput<double> m = mix(v, 5.1, torque);
    CHECK(in_range(m));
    CHECK((m.saturation & mixer_roll_pitch_scaled) != 0);
    CHECK(m.wrench.torque[0] / m.wrench.torque[1] == Approx(2.0));
  }
  SECTION("a negative or zero thrust request gives no negative rotor force; torque is still delivered") {
    const MixerOutput<double> m = mix(v, -3.0, Vector3<double>(0.1, 0.0, 0.0));
    CHECK(in_range(m));
    CHECK((m.saturation & mixer_thrust_clipped) != 0);
    CHECK(m.wrench.torque[0] == Approx(0.1));
  }
  SECTION("a thrust request above 4 F_max is clipped") {
    const MixerOutput<double> m = mix(v, 100.0, Vector3<double>(Vector3<double>::Zero()));
    CHECK(in_range(m));
    CHECK((m.saturation & mixer_thrust_clipped) != 0);
    CHECK(m.wrench.thrust == Approx(4 * force_max));
  }
}

TEST_CASE("Parameter validation names the first non-physical value", "[params]") {
  CHECK(validate(presets::paper<double>()) == nullptr);
  CHECK(validate(presets::paper<float>()) == nullptr);
  CHECK(validate(presets::paper_identified_inertia<double>()) == nullptr);
  auto p = presets::paper<double>();
  p.mass = 0;
  CHECK(std::string(validate(p)).find("mass") != std::string::npos);
  p = presets::paper<double>();
  p.inertia[1] = std::nan("");
  CHECK(std::string(validate(p)).find("inertia") != std::string::npos);
  p = presets::paper<double>();
  p.inertia = Vector3<double>(0.001, 0.001, 0.01);
  CHECK(std::string(validate(p)).find("triangle") != std::string::npos);
  // a measured inertia: up to 5 % beyond the triangle inequality on any axis is accepted, with a warning
  CHECK(warning(presets::paper<double>()) == nullptr);
  for (int axis = 0; axis < 3; ++axis) {
    for (double excess : {0.01, 0.049, 0.051, 0.2}) {
      p = presets::paper<double>();
      p.inertia = Vector3<double>(0.01, 0.01, 0.01);
      p.inertia[axis] = 0.02 * (1 + excess);
      INFO("axis " << axis << ", excess " << excess);
      if (excess < 0.05) {
        CHECK(validate(p) == nullptr);
        REQUIRE(warning(p) != nullptr);
        CHECK(std::string(warning(p)).find("triangle") != std::string::npos);
      } else {
        REQUIRE(validate(p) != nullptr);
        CHECK(std::string(validate(p)).find("by more than 5 %") != std::string::npos);
      }
    }
  }
  p = presets::paper<double>();
  p.rotor.voltage_max = -1;
  CHECK(std::string(validate(p)).find("voltage_max") != std::string::npos);
  p = presets::paper<double>();
  p.mass = 5;  // 4 kf w_max^2 = 12.1 N < 49 N
  CHECK(std::string(validate(p)).find("cannot lift") != std::string::npos);
  // cast<> keeps the values
  const auto f = presets::paper<double>().cast<float>();
  CHECK(quadsmc_test::same_bits(f.mass, 0.52f));
  CHECK(quadsmc_test::same_bits(f.rotor.thrust_coeff, float(2.9842e-5)));
}
