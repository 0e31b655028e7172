// The designed configuration flown on a second, independent plant: a quaternion rigid body
// integrated in NED/FRD (PX4's frames) with its own rotor layout, first-order motors, rotor drag
// and inflow, written here from the physics and sharing no code with quadsmc's Euler-angle plant.
// The controller sees it only through from_estimator(), as a flight stack's estimator would.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include <quadsmc/quadsmc.hpp>

namespace {

using Vec3 = Eigen::Vector3d;

// p (NED), v (NED), q (body FRD to NED, w x y z), body rate (FRD), four rotor speeds
using QuatState = Eigen::Matrix<double, 17, 1>;

struct QuadrotorNedFrd {
  double mass, gravity, kf, kd, drag, inflow, time_constant, speed_max;
  Vec3 inertia;
  Vec3 hub[4];     // FRD
  double spin[4];  // +1: angular momentum along +z_FRD (clockwise seen from above)

  static QuadrotorNedFrd crazyflie() {
    // the same published figures as presets::crazyflie(), typed in again
    QuadrotorNedFrd q{
        0.027, 9.81, 2.8816e-8, 7.2404e-10, 9.1785e-7, 10.311e-7, 0.072, 2274, Vec3(1.4e-5, 1.4e-5, 2.17e-5), {}, {}};
    const double d = 0.0397 / std::sqrt(2.0);
    // front right, back right, back left, front left (crazyflie-firmware M1 to M4); front right and
    // back left counter-clockwise seen from above: angular momentum along -z_FRD
    q.hub[0] = Vec3(d, d, 0);
    q.hub[1] = Vec3(-d, d, 0);
    q.hub[2] = Vec3(-d, -d, 0);
    q.hub[3] = Vec3(d, -d, 0);
    q.spin[0] = -1;
    q.spin[1] = 1;
    q.spin[2] = -1;
    q.spin[3] = 1;
    return q;
  }

  QuatState derivative(const QuatState& s, const Eigen::Vector4d& command) const {
    const Vec3 v = s.segment<3>(3);
    const Eigen::Quaterniond q(s[6], s[7], s[8], s[9]);
    const Vec3 w = s.segment<3>(10);
    const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
    const Vec3 air_body = r.transpose() * v;
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    QuatState d;
    for (int i = 0; i < 4; ++i) {
      const double speed = std::max(s[13 + i], 0.0);
      const Vec3 hub_velocity = air_body + w.cross(hub[i]);
      const double thrust = kf * speed * speed + inflow * speed * hub_velocity.z();  // climbing is -z
      const Vec3 f(-drag * speed * hub_velocity.x(), -drag * speed * hub_velocity.y(), -thrust);
      force += f;
      torque += hub[i].cross(f);
      torque.z() -= spin[i] * kd * speed * speed;
      d[13 + i] = (std::clamp(command[i], 0.0, speed_max) - s[13 + i]) / time_constant;
    }
    d.segment<3>(0) = v;
    d.segment<3>(3) = r * force / mass + Vec3(0, 0, gravity);
    const Eigen::Quaterniond q_dot_half = q * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
    d[6] = 0.5 * q_dot_half.w();
    d[7] = 0.5 * q_dot_half.x();
    d[8] = 0.5 * q_dot_half.y();
    d[9] = 0.5 * q_dot_half.z();
    d.segment<3>(10) = inertia.cwiseInverse().cwiseProduct(torque - w.cross(inertia.cwiseProduct(w)));
    return d;
  }
};

double fly_independent_circle(double control_rate) {
  const QuadrotorNedFrd quad = QuadrotorNedFrd::crazyflie();
  const quadsmc::VehicleParams<double> vehicle = quadsmc::presets::crazyflie<double>();
  quadsmc::SlidingModeController<double> controller(vehicle, quadsmc::presets::crazyflie_config<double>(control_rate));
  REQUIRE(controller.config_error() == nullptr);
  quadsmc::Reference<double> reference;  // ENU, as the controller works
  reference.path.kind = quadsmc::PathKind::circle;
  reference.path.radius = 1;
  reference.path.rate = 2 * quadsmc::pi<double>() * 0.2;
  const quadsmc::Vector3<double> start = reference(0.0).position;
  QuatState s = QuatState::Zero();
  s.segment<3>(0) = Vec3(start[1], start[0], -start[2]);  // ENU to NED
  s[6] = 1;
  const double hover = std::sqrt(quad.mass * quad.gravity / (4 * quad.kf));
  for (int i = 0; i < 4; ++i) s[13 + i] = hover;
  const double dt = 1e-3;
  const std::int64_t control_every = std::llround(1.0 / (control_rate * dt)), steps = 25000;
  Eigen::Vector4d command = Eigen::Vector4d::Constant(hover);
  double sum = 0;
  long samples = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    const double t = double(k) * dt;
    if (k % control_every == 0) {
      quadsmc::EstimatorState<double> estimate;
      estimate.position_W = s.segment<3>(0);
      estimate.velocity_W = s.segment<3>(3);
      estimate.q_WB = {s[6], s[7], s[8], s[9]};
      estimate.rate_B = s.segment<3>(10);
      const quadsmc::ConvertedState<double> converted =
          quadsmc::from_estimator(estimate, quadsmc::FrameConvention::ned_frd);
      const quadsmc::Setpoint<double> setpoint = reference(t);
      const quadsmc::ControlOutput<double> out = controller.update(converted.state, setpoint, 1.0 / control_rate);
      command = out.rotor_speed;  // the X preset's rotor order is this plant's
      if (t > 5) {
        sum += (setpoint.position - quadsmc::position(converted.state)).squaredNorm();
        ++samples;
      }
    }
    const auto f = [&](const QuatState& x) { return quad.derivative(x, command); };
    const QuatState k1 = f(s), k2 = f(s + 0.5 * dt * k1), k3 = f(s + 0.5 * dt * k2), k4 = f(s + dt * k3);
    s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    s.segment<4>(6).normalize();
  }
  return std::sqrt(sum / double(samples));
}

}  // namespace

// Measured: 3.5 mm at 100 Hz, 3.8 mm at 500 Hz (3.5 and 3.9 mm on quadsmc's own plant, whose
// derivative the next test holds equal to this one's).
TEST_CASE("Designed gains fly the circle on an independent quaternion plant in NED/FRD",
          "[design][flight][independent]") {
  for (const double rate : {100.0, 500.0}) {
    const double rms = fly_independent_circle(rate);
    INFO(rate << " Hz: RMS " << rms << " m");
    CHECK(rms < 8e-3);
  }
}

TEST_CASE("The independent plant and quadsmc's rigid body have the same derivative", "[independent]") {
  const QuadrotorNedFrd quad = QuadrotorNedFrd::crazyflie();
  quadsmc::PlantConfig<double> pc;
  pc.vehicle = quadsmc::presets::crazyflie<double>();
  pc.model = quadsmc::PlantModel::rigid_body;
  pc.rotors = quadsmc::RotorModel::first_order;
  const quadsmc::Plant<double> plant(pc);
  quadsmc::Random random(5);
  for (int n = 0; n < 200; ++n) {
    quadsmc::PlantState<double> x;
    for (int i = 0; i < 16; ++i) x[i] = random.uniform(-1, 1);
    for (int i = 12; i < 16; ++i) x[i] = random.uniform(1000, 2200);
    quadsmc::ActuatorCommand<double> cmd;
    for (int i = 0; i < 4; ++i) cmd.rotor_speed[i] = random.uniform(0, 2274);
    const quadsmc::PlantState<double> d = plant.derivative(x, cmd);
    // the same state in NED/FRD
    quadsmc::EstimatorState<double> e = quadsmc::to_estimator(x.head<12>().eval(), quadsmc::FrameConvention::ned_frd);
    QuatState s;
    s.segment<3>(0) = e.position_W;
    s.segment<3>(3) = e.velocity_W;
    s.segment<4>(6) = Eigen::Vector4d(e.q_WB.w, e.q_WB.x, e.q_WB.y, e.q_WB.z);
    s.segment<3>(10) = e.rate_B;
    s.segment<4>(13) = x.segment<4>(12);
    const QuatState ds = quad.derivative(s, cmd.rotor_speed);
    // acceleration: ENU = (y, x, -z) of NED
    const Vec3 accel_enu(ds[4], ds[3], -ds[5]);
    for (int i = 0; i < 3; ++i) CHECK(d[quadsmc::StateIndex::x_dot + 2 * i] == Approx(accel_enu[i]).margin(1e-9));
    for (int i = 0; i < 4; ++i) CHECK(d[12 + i] == Approx(ds[13 + i]).epsilon(1e-12));
    // angular acceleration: wdot = T etadd + Tdot etadot (eq. (3) differentiated), FRD = (x, -y, -z) of FLU
    const auto a = quadsmc::AttitudeTrig<double>::from(x[quadsmc::StateIndex::theta], x[quadsmc::StateIndex::phi]);
    const quadsmc::Vector3<double> eta_ddot(d[quadsmc::StateIndex::psi_dot], d[quadsmc::StateIndex::theta_dot],
                                            d[quadsmc::StateIndex::phi_dot]);
    const quadsmc::Vector3<double> w_dot =
        quadsmc::body_rates(a, eta_ddot) + quadsmc::euler_rate_matrix_dot_times(a, quadsmc::euler_rates(x).eval());
    const Vec3 w_dot_frd(ds[10], ds[11], ds[12]);
    CHECK(w_dot[0] == Approx(w_dot_frd[0]).margin(1e-9 * 1e4));
    CHECK(w_dot[1] == Approx(-w_dot_frd[1]).margin(1e-9 * 1e4));
    CHECK(w_dot[2] == Approx(-w_dot_frd[2]).margin(1e-9 * 1e4));
  }
}
