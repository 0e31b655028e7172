// Closed loop on the paper's experiment: circle of radius 1 m at 0.5 rad/s, 20 s, dt = 1 ms,
// from rest on the ground at the origin. RMS position error over t > 5 s.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "support.hpp"

using namespace quadsmc;

namespace {

struct Flight {
  double rms_position = 0;   // m, over t >= 5 s
  double max_position = 0;   // m, over t >= 5 s
  double rms_yaw = 0;        // rad, over t >= 5 s
  std::uint32_t status = 0;  // union of the controller's status over the flight
  PlantState<double> final_state;
  bool finite = true;
};

struct FlightSetup {
  PlantModel model = PlantModel::paper;
  RotorModel rotors = RotorModel::dc_motor;
  YawKind yaw = YawKind::constant;
  double control_period = 1e-3;
};

Reference<double> paper_circle(YawKind yaw) {
  Reference<double> ref;
  ref.path.kind = PathKind::circle;
  ref.path.center = Vector3<double>(0, 0, 1);
  ref.path.radius = 1;
  ref.path.rate = 0.5;
  ref.yaw.kind = yaw;
  return ref;
}

// The error figures of a run from t = 5 s on, as quad_sim computes them (quadsmc::TrackingError).
template <class Tracked>
void write_errors(const Tracked& stats, Flight& f) {
  REQUIRE(stats.samples() == 15001);  // every physics step of t = 5 s to 20 s
  f.rms_position = stats.rms_position();
  f.rms_yaw = stats.rms_yaw();
  f.max_position = stats.max_position();
}

Flight fly(const FlightSetup& setup) {
  PlantConfig<double> config;
  config.vehicle = presets::paper<double>();
  config.model = setup.model;
  config.rotors = setup.rotors;
  Plant<double> plant(config);
  SlidingModeController<double> ctl(config.vehicle, presets::paper_config<double>(extraction_for(setup.model)));
  const Reference<double> ref = paper_circle(setup.yaw);
  ClosedLoopSpec<double> spec;
  REQUIRE(make_loop_config(0.0, 1e-3, setup.control_period, 20.0, spec.loop) == LoopConfigError::none);
  spec.initial_state = hover_state(config.vehicle, Vector3<double>::Zero());
  Flight f;
  TrackingError<double> stats(5.0);
  const auto result =
      simulate_closed_loop(spec, plant, ctl, ref, PerfectMeasurement<double>{}, [&](const Tick<double>& tick) {
        f.status |= tick.control.status;
        stats(tick);
        f.finite = f.finite && all_finite(tick.state);
        return f.finite;
      });
  REQUIRE(result.steps_done == 20000);
  write_errors(stats, f);
  f.final_state = result.final_state;
  return f;
}

}  // namespace

// The bounds are about twice what was measured, so that a regression shows.
TEST_CASE("Paper model, ideal actuators: RMS position error over t > 5 s at most 0.6 mm", "[closed-loop]") {
  // measured 0.31 mm RMS, 0.34 mm max, yaw 1e-9 rad RMS
  const Flight f = fly({PlantModel::paper, RotorModel::ideal, YawKind::constant});
  INFO("RMS " << f.rms_position * 1e3 << " mm, max " << f.max_position * 1e3 << " mm, yaw RMS " << f.rms_yaw);
  CHECK(f.rms_position <= 0.6e-3);
  CHECK(f.max_position <= 0.7e-3);
  CHECK(f.rms_yaw <= 2e-9);
}

TEST_CASE("Paper model, DC rotors in the loop: RMS position error over t > 5 s at most 0.6 mm", "[closed-loop]") {
  // measured 0.31 mm RMS, 0.34 mm max, yaw 6e-8 rad RMS
  const Flight f = fly({PlantModel::paper, RotorModel::dc_motor, YawKind::constant});
  INFO("RMS " << f.rms_position * 1e3 << " mm, max " << f.max_position * 1e3 << " mm, yaw RMS " << f.rms_yaw);
  CHECK(f.rms_position <= 0.6e-3);
  CHECK(f.max_position <= 0.7e-3);
  CHECK(f.rms_yaw <= 1.2e-7);
  for (int i = 0; i < 4; ++i) CHECK(f.final_state[StateIndex::rotor_speed_0 + i] > 150);
}

TEST_CASE("Rigid-body model, DC rotors, sinusoidal yaw reference: tracks within 4 mm RMS and 3e-5 rad of yaw",
          "[closed-loop]") {
  // measured at the paper gains: 2.2 mm RMS (the boundary layer's offset under drag), 2.3 mm
  // max, 1.5e-5 rad RMS of yaw; with a yaw ramp 2.3 mm and 3.6e-6 rad
  const Flight f = fly({PlantModel::rigid_body, RotorModel::dc_motor, YawKind::sinusoid});
  INFO("RMS " << f.rms_position * 1e3 << " mm, max " << f.max_position * 1e3 << " mm, yaw RMS " << f.rms_yaw);
  CHECK(f.rms_position <= 4e-3);
  CHECK(f.max_position <= 4.5e-3);
  CHECK(f.rms_yaw <= 3e-5);
  const Flight ramp = fly({PlantModel::rigid_body, RotorModel::dc_motor, YawKind::ramp});
  INFO("yaw ramp: RMS " << ramp.rms_position * 1e3 << " mm, yaw RMS " << ramp.rms_yaw);
  CHECK(ramp.rms_position <= 4.5e-3);
  CHECK(ramp.rms_yaw <= 8e-6);
}

TEST_CASE("Multi-rate: controller at 200 Hz over 1 kHz physics, zero-order hold, still tracks", "[closed-loop]") {
  // measured 0.10 mm RMS
  const Flight f = fly({PlantModel::paper, RotorModel::dc_motor, YawKind::constant, 5e-3});
  INFO("RMS " << f.rms_position * 1e3 << " mm");
  CHECK(f.rms_position <= 0.2e-3);
}

TEST_CASE("Same inputs, same bits", "[closed-loop][determinism]") {
  const Flight a = fly({PlantModel::rigid_body, RotorModel::dc_motor, YawKind::sinusoid});
  const Flight b = fly({PlantModel::rigid_body, RotorModel::dc_motor, YawKind::sinusoid});
  CHECK(std::memcmp(a.final_state.data(), b.final_state.data(), sizeof(double) * StateIndex::plant_size) == 0);
}

TEST_CASE("A float controller flies the double plant as firmware would", "[closed-loop][float]") {
  PlantConfig<double> config;
  config.vehicle = presets::paper<double>();
  Plant<double> plant(config);
  SlidingModeController<float> ctl(config.vehicle.cast<float>(), presets::paper_config<float>());
  const Reference<double> ref = paper_circle(YawKind::constant);
  ClosedLoopSpec<double> spec;
  REQUIRE(make_loop_config(0.0, 1e-3, 1e-3, 20.0, spec.loop) == LoopConfigError::none);
  spec.initial_state = hover_state(config.vehicle, Vector3<double>::Zero());
  TrackingError<double, float> stats(5.0);
  const auto result = simulate_closed_loop(spec, plant, ctl, ref, PerfectMeasurement<double>{},
                                           [&](const Tick<double, float>& tick) { stats(tick); });
  REQUIRE(result.steps_done == 20000);
  Flight f;
  write_errors(stats, f);
  INFO("float controller: RMS " << f.rms_position * 1e3 << " mm");
  CHECK(f.rms_position <= 0.6e-3);  // measured 0.31 mm, as the double controller
}

namespace {

// The laws as the paper prints them, on the paper model with ideal actuators, so the errata
// of docs/model.md stay documented by a test: the switching term's sign in (25) and eq. (34).
// Returns the largest position error after the first 10 s (the start transient left out),
// or infinity / > 100 m once the flight has diverged.
double fly_printed(bool printed_switching_sign, bool printed_pitch_sign) {
  const VehicleParams<double> v = presets::paper<double>();
  const SmcGains<double> g = presets::paper_gains<double>();
  const Reference<double> ref = paper_circle(YawKind::constant);
  BodyState<double> x = hover_state(v, Vector3<double>(1, 0, 1)).head<StateIndex::body_size>();
  const double switching_sign = printed_switching_sign ? -1.0 : 1.0;
  const double pitch_sign = printed_pitch_sign ? 1.0 : -1.0;
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * 1e-3;
    const Setpoint<double> sp = ref(t);
    const auto law = [&](int c, double e, double edot, double accel) {
      const double s = edot + g.lambda[c] * e;
      return accel + g.lambda[c] * edot + switching_sign * g.k[c] * clamp(s / g.boundary_layer[c], -1.0, 1.0);
    };
    const double ux =
        law(0, sp.position[0] - x[StateIndex::x], sp.velocity[0] - x[StateIndex::x_dot], sp.acceleration[0]);
    const double uy =
        law(1, sp.position[1] - x[StateIndex::y], sp.velocity[1] - x[StateIndex::y_dot], sp.acceleration[1]);
    const double uz =
        law(2, sp.position[2] - x[StateIndex::z], sp.velocity[2] - x[StateIndex::z_dot], sp.acceleration[2]) +
        v.gravity;
    const double phi_d = std::atan(uy / uz);
    const double theta_d = pitch_sign * std::atan(ux * std::cos(x[StateIndex::phi]) / uz);
    const Vector3<double> angular(law(3, -x[StateIndex::psi], -x[StateIndex::psi_dot], 0),
                                  law(4, theta_d - x[StateIndex::theta], -x[StateIndex::theta_dot], 0),
                                  law(5, phi_d - x[StateIndex::phi], -x[StateIndex::phi_dot], 0));
    const auto a = AttitudeTrig<double>::from(x[StateIndex::theta], x[StateIndex::phi]);
    const double thrust = v.mass * uz / (a.c_theta * a.c_phi);
    const Vector3<double> w = body_rates(a, euler_rates(x));
    const Vector3<double> torque =
        v.inertia.cwiseProduct(euler_rate_matrix(a) * angular + euler_rate_matrix_dot_times(a, euler_rates(x))) +
        w.cross(v.inertia.cwiseProduct(w));
    const auto f = [&](double, const BodyState<double>& s) { return paper_model_derivative(v, s, thrust, torque); };
    x = rk4_step(f, t, x, 1e-3);
    const double error = (ref(t + 1e-3).position - position(x)).norm();
    if (!std::isfinite(error) || !all_finite(x)) return std::numeric_limits<double>::infinity();
    if (error > 100) return error;
    if (t >= 10) worst = std::max(worst, error);
  }
  return worst;
}

}  // namespace

TEST_CASE("The paper's printed signs diverge while the corrected ones of docs/model.md track",
          "[closed-loop][errata]") {
  const double corrected = fly_printed(false, false);
  const double printed_switching = fly_printed(true, false);
  const double printed_pitch = fly_printed(false, true);
  INFO("max position error after 10 s: corrected " << corrected << " m, printed switching sign " << printed_switching
                                                   << " m, printed eq. (34) " << printed_pitch << " m");
  CHECK(corrected < 4e-3);  // measured 1.9 mm
  CHECK(printed_switching > 10);
  CHECK(printed_pitch > 10);
}
