// The models against independent formulations: Euler-Lagrange against Newton-Euler, the
// closed-form C of docs/model.md, eq. (5), hover equilibria, free fall and energy conservation.
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::Rng;
using quadsmc_test::Tol;

namespace {

template <class Scalar>
double relative_difference(const Vector3<Scalar>& a, const Vector3<Scalar>& b) {
  const double scale = std::max(1.0, double(b.norm()));
  return double((a - b).norm()) / scale;
}

// C in the closed form of docs/model.md for Iyy = Ixx, Izz = 2 Ixx, divided by Ixx.
Matrix3<double> model_md_coriolis(double theta, double phi, const Vector3<double>& eta_dot) {
  const double psid = eta_dot[0], thetad = eta_dot[1], phid = eta_dot[2];
  const double st = std::sin(theta), ct = std::cos(theta), sp = std::sin(phi), cp = std::cos(phi);
  Matrix3<double> c;
  c(0, 0) = -(phid * sp * ct + thetad * st * cp) * cp * ct;
  c(0, 1) = -(4 * phid * cp * cp * ct + 4 * psid * st * cp * cp * ct - thetad * std::cos(2 * phi - theta) +
              thetad * std::cos(2 * phi + theta)) /
            4;
  c(0, 2) = -(psid * sp * ct + thetad * cp) * cp * ct;
  c(1, 0) = -(phid * cp * cp - phid - psid * st * cp * cp) * ct;
  c(1, 1) = phid * std::sin(2 * phi) / 2;
  c(1, 2) = (2 * psid * sp * sp * ct + thetad * std::sin(2 * phi)) / 2;
  c(2, 0) = (psid * cp * ct - thetad * sp) * sp * ct;
  c(2, 1) = -(2 * psid * sp * sp * ct + thetad * std::sin(2 * phi)) / 2;
  c(2, 2) = 0;
  return c;
}

// The paper's vehicle on DC rotors in the given model.
template <class Scalar>
PlantConfig<Scalar> paper_plant_on_dc_rotors(PlantModel model) {
  PlantConfig<Scalar> c;
  c.vehicle = presets::paper<Scalar>();
  c.model = model;
  c.rotors = RotorModel::dc_motor;
  return c;
}

}  // namespace

TEMPLATE_TEST_CASE("Euler-Lagrange rotation equals Newton-Euler at random states", "[model]", float, double) {
  using Scalar = TestType;
  Rng rng(20261213);
  VehicleParams<Scalar> p = presets::paper<Scalar>();
  double worst = 0;
  for (int trial = 0; trial < 500; ++trial) {
    p.inertia = quadsmc_test::random_inertia<Scalar>(rng);
    const BodyState<Scalar> s = quadsmc_test::random_body_state<Scalar>(rng);
    const Vector3<Scalar> torque = rng.vec3<Scalar>(-0.5, 0.5);
    const auto a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
    const Vector3<Scalar> lagrange = euler_lagrange_angular_acceleration(p, a, euler_rates(s), torque);
    const Vector3<Scalar> newton = newton_euler_angular_acceleration(p, a, euler_rates(s), torque);
    // and the residual of J etadd + C etadot = T^T tau_b at the Newton-Euler solution
    const Vector3<Scalar> residual = euler_inertia(a, p.inertia) * newton +
                                     coriolis_matrix(a, p.inertia, euler_rates(s)) * euler_rates(s) -
                                     euler_rate_matrix(a).transpose() * torque;
    worst = std::max(worst, relative_difference(lagrange, newton));
    CHECK(double(residual.norm()) <= double(Tol<Scalar>::relative) * std::max(1.0, double(torque.norm())) * 10);
  }
  INFO("worst relative difference " << worst);
  CHECK(worst <= double(Tol<Scalar>::relative) * (std::is_same<Scalar, float>::value ? 50 : 1));
}

TEST_CASE("C from the Christoffel symbols equals the closed form of docs/model.md for Iyy = Ixx, Izz = 2 Ixx",
          "[model]") {
  Rng rng(7);
  const double ixx = 0.0218;
  const Vector3<double> inertia(ixx, ixx, 2 * ixx);
  for (int trial = 0; trial < 200; ++trial) {
    const double theta = rng.uniform(-1.4, 1.4), phi = rng.uniform(-3, 3);
    const Vector3<double> eta_dot = rng.vec3<double>(-3, 3);
    const Matrix3<double> c = coriolis_matrix(AttitudeTrig<double>::from(theta, phi), inertia, eta_dot);
    const Matrix3<double> expected = ixx * model_md_coriolis(theta, phi, eta_dot);
    CHECK((c - expected).norm() <= 1e-12 * std::max(1.0, expected.norm()));
  }
}

TEST_CASE("C etadot equals Jdot etadot - 1/2 d/deta (etadot^T J etadot), eq. (5), by finite differences", "[model]") {
  Rng rng(11);
  const Vector3<double> inertia(0.004, 0.005, 0.008);
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector3<double> eta(0.0, rng.uniform(-1.2, 1.2), rng.uniform(-3, 3));
    const Vector3<double> eta_dot = rng.vec3<double>(-3, 3);
    const auto j_at = [&](const Vector3<double>& e) {
      return euler_inertia(AttitudeTrig<double>::from(e[1], e[2]), inertia);
    };
    // Jdot etadot = sum_k dJ/deta_k etadot_k etadot; the gradient of the kinetic form
    Vector3<double> jdot_etadot = Vector3<double>::Zero(), gradient;
    for (int k = 0; k < 3; ++k) {
      Vector3<double> up = eta, down = eta;
      up[k] += h;
      down[k] -= h;
      const Matrix3<double> dj = (j_at(up) - j_at(down)) / (2 * h);
      jdot_etadot += dj * eta_dot * eta_dot[k];
      gradient[k] = eta_dot.dot(dj * eta_dot);
    }
    const Vector3<double> expected = jdot_etadot - 0.5 * gradient;
    const Vector3<double> c_etadot =
        coriolis_matrix(AttitudeTrig<double>::from(eta[1], eta[2]), inertia, eta_dot) * eta_dot;
    CHECK((c_etadot - expected).norm() <= 1e-7 * std::max(1.0, expected.norm()));
  }
}

TEMPLATE_TEST_CASE("Hover with the DC rotors at the hover voltage is a fixed point of both models", "[model]", float,
                   double) {
  using Scalar = TestType;
  for (const PlantModel model : {PlantModel::paper, PlantModel::rigid_body}) {
    PlantConfig<Scalar> c = paper_plant_on_dc_rotors<Scalar>(model);
    const PlantState<Scalar> x = hover_state(c.vehicle, Vector3<Scalar>(Scalar(1), Scalar(-2), Scalar(3)), Scalar(0.7));
    ActuatorCommand<Scalar> cmd;
    const Scalar speed = x[StateIndex::rotor_speed_0];
    cmd.voltage.setConstant(steady_state_voltage(c.vehicle.rotor, speed));
    const PlantState<Scalar> d = plant_derivative(c, x, cmd);
    INFO("model " << int(model) << ", derivative " << d.transpose());
    // accelerations relative to g, rotor acceleration relative to b V
    CHECK(double(d.template head<StateIndex::body_size>().norm()) <=
          double(Tol<Scalar>::relative) * 10 * double(c.vehicle.gravity));
    CHECK(double(d.template tail<4>().norm()) <=
          double(Tol<Scalar>::relative) * 10 * double(c.vehicle.rotor.motor_gain * cmd.voltage[0]));
    // the hover voltage is docs/model.md's ~7.0 V, the speed ~206.7 rad/s
    CHECK(double(cmd.voltage[0]) == Approx(7.0).margin(0.05));
    CHECK(double(speed) == Approx(206.7).margin(0.1));
  }
}

TEMPLATE_TEST_CASE("Free fall with the rotors off matches the analytic parabola", "[model]", float, double) {
  using Scalar = TestType;
  for (const PlantModel model : {PlantModel::paper, PlantModel::rigid_body}) {
    PlantConfig<Scalar> c = paper_plant_on_dc_rotors<Scalar>(model);
    c.aerodynamic_friction = false;
    PlantState<Scalar> x0 = PlantState<Scalar>::Zero();
    x0[StateIndex::x] = Scalar(1);
    x0[StateIndex::x_dot] = Scalar(0.5);
    x0[StateIndex::y_dot] = Scalar(-0.25);
    x0[StateIndex::z] = Scalar(10);
    x0[StateIndex::z_dot] = Scalar(2);
    x0[StateIndex::psi] = Scalar(0.3);
    LoopConfig<Scalar> loop;
    REQUIRE(make_loop_config(Scalar(0), Scalar(0.01), Scalar(0.01), Scalar(2), loop) == LoopConfigError::none);
    const auto result = run_fixed_step(
        loop, x0, [](std::int64_t, Scalar, const PlantState<Scalar>&) { return ActuatorCommand<Scalar>{}; },
        [&](Scalar, const PlantState<Scalar>& x, const ActuatorCommand<Scalar>& u) {
          return plant_derivative(c, x, u);
        },
        [](std::int64_t, Scalar, const PlantState<Scalar>&, const ActuatorCommand<Scalar>&) { return true; },
        [](const PlantState<Scalar>& x) { return project_plant_state(x); });
    REQUIRE(result.steps_done == 200);
    const double t = 2.0, g = double(c.vehicle.gravity);
    const PlantState<Scalar>& x = result.final_state;
    const double tol = std::is_same<Scalar, float>::value ? 1e-5 : 1e-12;
    CHECK(double(x[StateIndex::x]) == Approx(1 + 0.5 * t).margin(tol * 10));
    CHECK(double(x[StateIndex::y]) == Approx(-0.25 * t).margin(tol * 10));
    CHECK(double(x[StateIndex::z]) == Approx(10 + 2 * t - 0.5 * g * t * t).margin(tol * 10));
    CHECK(double(x[StateIndex::z_dot]) == Approx(2 - g * t).margin(tol * 10));
    CHECK(double(x[StateIndex::psi]) == Approx(0.3).margin(tol));
    for (int i = 0; i < 4; ++i) CHECK(quadsmc_test::same_bits(double(x[StateIndex::rotor_speed_0 + i]), 0.0));
  }
}

TEST_CASE("Torque-free rotation conserves kinetic energy and angular momentum in both models", "[model]") {
  // 1/2 etadot^T J etadot = 1/2 w^T I w, and R I w, are invariants without torque.
  Rng rng(3);
  for (const PlantModel model : {PlantModel::paper, PlantModel::rigid_body}) {
    VehicleParams<double> v = presets::paper<double>();
    v.inertia = Vector3<double>(0.004, 0.006, 0.009);
    BodyState<double> s = BodyState<double>::Zero();
    s[StateIndex::theta] = 0.2;
    s[StateIndex::phi] = -0.3;
    s[StateIndex::psi_dot] = 0.4;
    s[StateIndex::theta_dot] = -0.7;
    s[StateIndex::phi_dot] = 0.9;
    const auto energy_momentum = [&](const BodyState<double>& b, double& energy, Vector3<double>& momentum) {
      const auto a = AttitudeTrig<double>::from(b[StateIndex::theta], b[StateIndex::phi]);
      const Vector3<double> w = body_rates(a, euler_rates(b));
      energy = 0.5 * w.dot(v.inertia.cwiseProduct(w));
      momentum = rotation_matrix(b[StateIndex::psi], a) * v.inertia.cwiseProduct(w);
    };
    double e0;
    Vector3<double> h0;
    energy_momentum(s, e0, h0);
    BodyDisturbance<double> none;
    none.aerodynamic_friction = false;
    const Vector3<double> no_torque = Vector3<double>::Zero();
    const auto f = [&](double, const BodyState<double>& b) -> BodyState<double> {
      return model == PlantModel::paper ? paper_model_derivative(v, b, 0.0, no_torque)
                                        : rigid_body_derivative(v, b, 0.0, no_torque, none);
    };
    for (int k = 0; k < 2000; ++k) s = rk4_step(f, k * 1e-3, s, 1e-3);
    double e1;
    Vector3<double> h1;
    energy_momentum(s, e1, h1);
    CHECK(e1 == Approx(e0).epsilon(1e-9));
    CHECK((h1 - h0).norm() <= 1e-9 * h0.norm());
  }
}
