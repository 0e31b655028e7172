// Shared helpers of the tests: per-scalar tolerances and seeded random states.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include <quadsmc/quadsmc.hpp>

namespace quadsmc_test {

/// design_config() of the vehicle at this control rate, with the default budget.
inline quadsmc::SmcConfig<double> designed_config(const quadsmc::VehicleParams<double>& v, double control_rate) {
  quadsmc::DesignSpec<double> spec;
  spec.control_rate = control_rate;
  return quadsmc::design_config(v, spec);
}

/// The vehicle on the rigid-body plant with first-order motors (rotor drag and inflow as the
/// vehicle has them): the plant the designed configurations are measured on.
inline quadsmc::PlantConfig<double> rigid_first_order_plant(const quadsmc::VehicleParams<double>& v) {
  quadsmc::PlantConfig<double> pc;
  pc.vehicle = v;
  pc.model = quadsmc::PlantModel::rigid_body;
  pc.rotors = quadsmc::RotorModel::first_order;
  return pc;
}

/// The 1 m circle at 0.2 Hz (1.26 m/s) the designed configurations are flown on.
inline quadsmc::Reference<double> designed_circle() {
  quadsmc::Reference<double> ref;
  ref.path.kind = quadsmc::PathKind::circle;
  ref.path.rate = 2 * quadsmc::pi<double>() * 0.2;
  ref.path.radius = 1;
  return ref;
}

/// 25 s of `ref` at a physics step of 1 ms and this control rate, from hover at its start.
inline quadsmc::LoopConfigError circle_flight_spec(const quadsmc::VehicleParams<double>& plant_vehicle,
                                                   const quadsmc::Reference<double>& ref, double control_rate,
                                                   quadsmc::ClosedLoopSpec<double>& spec) {
  spec.initial_state = quadsmc::hover_state(plant_vehicle, ref(0.0).position);
  return quadsmc::make_loop_config(0.0, 1e-3, 1.0 / control_rate, 25.0, spec.loop);
}

/// What a flight of designed_circle() from hover at its start (25 s), or of a 1 m step in x at
/// t = 1 s (8 s, from hover at the start), gave: RMS over t >= 5 s as quad_sim measures it, the
/// largest error, the step's overshoot and its last time outside 5 cm after the step.
struct FlightFigures {
  double rms = 0, max_error = 0, overshoot = 0, settle_time = 0;
  bool finite = true;  // also false when the loop could not be set up
  std::uint32_t status = 0;
};

/// One such flight of `controller` (any of quadsmc's) on the rigid body with first-order motors,
/// the plant's mass `1 + mass_error` times the vehicle's.
template <class Controller>
FlightFigures fly_designed_path(const quadsmc::VehicleParams<double>& v, Controller& controller, double control_rate,
                                bool step, double mass_error = 0) {
  using namespace quadsmc;
  PlantConfig<double> pc = rigid_first_order_plant(v);
  pc.vehicle.mass *= 1 + mass_error;
  Plant<double> plant(pc);
  Reference<double> ref = designed_circle();
  ClosedLoopSpec<double> spec;
  FlightFigures f;
  LoopConfigError e;
  if (step) {
    ref.path.kind = PathKind::step;
    ref.path.step_offset = Vector3<double>(1, 0, 0);
    ref.path.step_time = 1;
    e = make_loop_config(0.0, 1e-3, 1.0 / control_rate, 8.0, spec.loop);
    spec.initial_state = hover_state(pc.vehicle, ref(0.0).position);
  } else {
    e = circle_flight_spec(pc.vehicle, ref, control_rate, spec);
  }
  if (e != LoopConfigError::none) {
    f.finite = false;
    return f;
  }
  TrackingError<double> tracking(5.0);
  const auto observe = [&](const Tick<double>& t) {
    f.finite = f.finite && all_finite(t.state);
    tracking(t);
    f.max_error = std::max(f.max_error, (t.setpoint.position - position(t.state)).norm());
    if (step) {
      f.overshoot = std::max(f.overshoot, t.state[StateIndex::x] - 1);
      if (t.time >= 1 && std::fabs(t.state[StateIndex::x] - 1) > 0.05) f.settle_time = t.time - 1;
    }
    if (t.control_tick) f.status |= t.control.status;
    return f.finite;
  };
  simulate_closed_loop(spec, plant, controller, ref, PerfectMeasurement<double>{}, observe);
  if (!step) f.rms = tracking.rms_position();
  return f;
}

/// Bit-for-bit equality of two floating-point values (what == means in these tests, without
/// tripping -Wfloat-equal; -0.0 and 0.0 differ, NaN equals the same NaN).
template <class Scalar>
bool same_bits(Scalar a, Scalar b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Tolerances that depend on the scalar: looser for float.
template <class Scalar>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double relative = 1e-10;
  static constexpr double loose = 1e-8;
};
template <>
struct Tol<float> {
  static constexpr float relative = 2e-4f;
  static constexpr float loose = 2e-3f;
};

/// Every test draws from its own fixed seed: the same numbers on every run.
class Rng {
 public:
  explicit Rng(std::uint32_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine_); }
  template <class Scalar>
  quadsmc::Vector3<Scalar> vec3(double lo, double hi) {
    return {Scalar(uniform(lo, hi)), Scalar(uniform(lo, hi)), Scalar(uniform(lo, hi))};
  }

 private:
  std::mt19937 engine_;
};

/// A random body state away from gimbal lock (|theta| <= 1.2 rad).
template <class Scalar>
quadsmc::BodyState<Scalar> random_body_state(Rng& rng) {
  using quadsmc::Vector3;
  const Vector3<Scalar> eta(Scalar(rng.uniform(-3.1, 3.1)), Scalar(rng.uniform(-1.2, 1.2)),
                            Scalar(rng.uniform(-3.1, 3.1)));
  return quadsmc::make_body_state<Scalar>(rng.vec3<Scalar>(-5, 5), rng.vec3<Scalar>(-3, 3), eta,
                                          rng.vec3<Scalar>(-4, 4));
}

/// A random diagonal inertia that satisfies the triangle inequality.
template <class Scalar>
quadsmc::Vector3<Scalar> random_inertia(Rng& rng) {
  const double a = rng.uniform(0.002, 0.05), b = rng.uniform(0.002, 0.05);
  const double c = rng.uniform(0.5 * (a + b) * 0.3, a + b);
  return {Scalar(a), Scalar(b), Scalar(c)};
}

}  // namespace quadsmc_test
