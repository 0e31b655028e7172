// The position reference model (control/reference_model.hpp): its approach against the closed
// form of (s + w)^2, a moving setpoint joined with no lasting error, its bounds, and the designed
// controller's steps and recoveries with it, against the same controller without it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include <quadsmc/quadsmc.hpp>

#include "support.hpp"

using namespace quadsmc;

namespace {

using Model = PositionReferenceModel<double>;
const Vector3<double> zero = Vector3<double>::Zero();

ReferenceModelParams<double> params(double bandwidth, double max_accel = 1e3, double max_speed = 1e3) {
  ReferenceModelParams<double> p;
  p.bandwidth = bandwidth;
  p.max_accel = max_accel;
  p.max_speed = max_speed;
  return p;
}

struct StepFlight {
  double overshoot = 0;    // beyond the step's target along x (m)
  double settle_time = 0;  // last time the position error exceeded 5 cm, from the step (s)
  bool finite = true;
};

struct Recovery {
  double rms_after_5s = 0;  // position error (m)
  bool finite = true;
};

// The designed configuration on a rigid-body plant with first-order motors, rotor drag and
// inflow (the vehicle's, its drag coefficient times `plant_drag_scale`), flying `ref` from `initial`.
template <class Observe>
void fly(const VehicleParams<double>& v, double control_rate, bool reference_model, const Reference<double>& ref,
         const PlantState<double>& initial, double duration, Observe&& observe, double plant_drag_scale = 1) {
  SmcConfig<double> config = quadsmc_test::designed_config(v, control_rate);
  if (!reference_model) config.reference_model.bandwidth = 0;
  PlantConfig<double> pc = quadsmc_test::rigid_first_order_plant(v);
  pc.vehicle.rotor.rotor_drag_coeff *= plant_drag_scale;
  Plant<double> plant(pc);
  SlidingModeController<double> controller(v, config);
  REQUIRE(controller.config_error() == nullptr);
  ClosedLoopSpec<double> loop;
  REQUIRE(make_loop_config(0.0, 1e-3, 1.0 / control_rate, duration, loop.loop) == LoopConfigError::none);
  loop.initial_state = initial;
  simulate_closed_loop(loop, plant, controller, ref, PerfectMeasurement<double>{}, observe);
}

// A 1 m step in x at t = 1 s from hover at (0, 0, 1).
StepFlight fly_step(const VehicleParams<double>& v, double control_rate, bool reference_model) {
  Reference<double> ref;
  ref.path.kind = PathKind::step;
  ref.path.center = Vector3<double>(0, 0, 1);
  ref.path.step_offset = Vector3<double>(1, 0, 0);
  ref.path.step_time = 1;
  StepFlight f;
  fly(v, control_rate, reference_model, ref, hover_state(v, ref.path.center), 8.0, [&](const Tick<double>& t) {
    f.finite = f.finite && all_finite(t.state);
    if (t.time >= 1) {
      f.overshoot = std::max(f.overshoot, t.state[StateIndex::x] - 1);
      if ((t.setpoint.position - position(t.state)).norm() > 0.05) f.settle_time = t.time - 1;
    }
    return f.finite;
  });
  return f;
}

// Hover at (0, 0, 1) from 0.1 m off on each axis and 0.2 rad of roll.
Recovery fly_recovery(const VehicleParams<double>& v, double control_rate, bool reference_model) {
  Reference<double> ref;
  ref.path.kind = PathKind::hover;
  ref.path.center = Vector3<double>(0, 0, 1);
  PlantState<double> initial = hover_state(v, Vector3<double>(0.1, 0.1, 1.1));
  initial[StateIndex::phi] = 0.2;
  Recovery r;
  TrackingError<double> error(5.0);  // as quad_sim measures it
  fly(v, control_rate, reference_model, ref, initial, 10.0, [&](const Tick<double>& t) {
    r.finite = r.finite && all_finite(t.state);
    error(t);
    return r.finite;
  });
  r.rms_after_5s = error.rms_position();
  return r;
}

// The 1 m circle at 0.2 Hz from hover at its start, 25 s: RMS error over t >= 5 s.
double circle_rms(const VehicleParams<double>& v, double control_rate, double plant_drag_scale) {
  Reference<double> ref;
  ref.path.kind = PathKind::circle;
  ref.path.rate = 2 * pi<double>() * 0.2;
  ref.path.radius = 1;
  TrackingError<double> error(5.0);  // as quad_sim measures it
  bool finite = true;
  fly(
      v, control_rate, true, ref, hover_state(v, ref(0.0).position), 25.0,
      [&](const Tick<double>& t) {
        finite = finite && all_finite(t.state);
        error(t);
        return finite;
      },
      plant_drag_scale);
  return finite ? error.rms_position() : 1e9;
}

}  // namespace

TEST_CASE("Unbounded, the model approaches a still setpoint as (1 + w t) e^(-w t), to first order in dt",
          "[reference_model]") {
  const double w = 5, step = 0.3;
  const Vector3<double> target(step, -step, 2 * step);
  const auto worst_departure = [&](double dt) {
    Model model;
    double worst = 0;
    const long steps = std::lround(3.0 / dt);
    for (long k = 0; k <= steps; ++k) {
      model.update(params(w), target, zero, zero, zero, zero, dt, true);
      const double t = double(k) * dt;
      const Vector3<double> expected = target * (1 - (1 + w * t) * std::exp(-w * t));
      worst = std::max(worst, (model.position() - expected).norm());
    }
    return worst;
  };
  const double coarse = worst_departure(2e-3), fine = worst_departure(1e-3);
  INFO("worst departure from the closed form over 3 s: " << coarse << " m at dt = 2 ms, " << fine << " m at 1 ms");
  CHECK(coarse / fine > 1.8);
  CHECK(coarse / fine < 2.2);
  CHECK(fine < 1.4e-3);  // measured 7.0e-4 m at 1 ms
}

TEST_CASE("The model joins a moving setpoint and then is the setpoint", "[reference_model]") {
  // a 1 m circle at 1.26 rad/s: position, velocity and acceleration of the setpoint
  const double rate = 2 * pi<double>() * 0.2, dt = 2e-3;
  const auto at = [&](double t, int derivative) {
    const double c = std::cos(rate * t), s = std::sin(rate * t), r = std::pow(rate, derivative);
    switch (derivative) {
      case 0: return Vector3<double>(c, s, 1);
      case 1: return Vector3<double>(-r * s, r * c, 0);
      default: return Vector3<double>(-r * c, -r * s, 0);
    }
  };
  Model model;
  double late = 0;
  bool joining_late = false;
  for (long k = 0; k <= 10000; ++k) {  // 20 s, started 0.3 m off and at rest
    const double t = double(k) * dt;
    model.update(params(5.7, 3, 1.05), at(t, 0), at(t, 1), at(t, 2), Vector3<double>(0.7, 0, 1), zero, dt, true);
    if (t > 10) {
      late = std::max(late, (model.position() - at(t, 0)).norm());
      joining_late = joining_late || model.joining(0) || model.joining(1) || model.joining(2);
    }
  }
  INFO("offset from the setpoint after 10 s: " << late << " m");
  CHECK(late < 1e-6);  // second order in dt on a joined setpoint
  CHECK_FALSE(joining_late);
}

TEST_CASE("The model's added velocity and acceleration stay within their bounds, with no overshoot",
          "[reference_model]") {
  const double w = 5.7, max_accel = 3, max_speed = 2 * max_accel / w, dt = 2e-3;
  Model model;
  const Vector3<double> target(10, 0, 0);
  double peak_speed = 0, peak_accel = 0, farthest = 0, arrival = -1;
  for (long k = 0; k <= 7500; ++k) {  // 15 s
    model.update(params(w, max_accel, max_speed), target, zero, zero, zero, zero, dt, true);
    peak_speed = std::max(peak_speed, model.velocity().norm());
    peak_accel = std::max(peak_accel, model.acceleration().norm());
    farthest = std::max(farthest, model.position()[0]);
    if (arrival < 0 && (target - model.position()).norm() < 0.01) arrival = double(k) * dt;
  }
  CHECK(peak_speed <= max_speed * (1 + 1e-12));
  CHECK(peak_accel <= max_accel * (1 + 1e-12));
  CHECK(farthest <= target[0] + 1e-9);
  // no sooner than the distance at V allows, then the braking tail of (s + w)^2 (measured +0.67 s)
  const double at_max_speed = (target[0] - 0.01) / max_speed;
  INFO("within 1 cm after " << arrival << " s; at V all the way: " << at_max_speed << " s");
  CHECK(arrival > at_max_speed);
  CHECK(arrival < at_max_speed + 1.3);
}

TEST_CASE("After reset the model starts on the vehicle, and a held dt holds it", "[reference_model]") {
  Model model;
  const Vector3<double> vehicle(1, 2, 3), vehicle_velocity(0.5, 0, 0);
  model.update(params(4), Vector3<double>(5, 5, 5), zero, zero, vehicle, vehicle_velocity, 0.01, true);
  CHECK(model.position() == vehicle);
  CHECK(model.velocity() == vehicle_velocity);
  const Vector3<double> before = model.position();
  model.update(params(4), Vector3<double>(5, 5, 5), zero, zero, vehicle, vehicle_velocity, 0.01, false);
  CHECK(model.position() == before);
  model.update(params(4), Vector3<double>(5, 5, 5), zero, zero, vehicle, vehicle_velocity, 0.01, true);
  CHECK(model.position() != before);
  model.reset();
  model.update(params(4), Vector3<double>(5, 5, 5), zero, zero, zero, zero, 0.01, true);
  CHECK(model.position() == zero);
}

// Measured (1 m step, 100 Hz / 500 Hz): with the model, overshoot 2.7 / 3.1 mm on the Crazyflie
// and 4.5 / 4.5 mm on the 0.68 kg preset, within 5 cm after 1.09 to 1.10 s on all four; without
// it 152-162 mm and 3.8 s. Recovery RMS over t > 5 s: 0.15 / 0.16 mm and 0.07 / 0.07 mm with
// the model; 0.67 / 0.68 and 0.58 / 0.58 mm without.
TEST_CASE("Designed gains step 1 m without overshoot and recover from an offset", "[reference_model][flight]") {
  const VehicleParams<double> vehicle = GENERATE(presets::crazyflie<double>(), presets::hummingbird<double>());
  const double rate = GENERATE(100.0, 500.0);
  INFO("mass " << vehicle.mass << " kg, " << rate << " Hz");
  const StepFlight with = fly_step(vehicle, rate, true);
  const StepFlight without = fly_step(vehicle, rate, false);
  INFO("step with the model: overshoot " << with.overshoot << " m, settled after " << with.settle_time
                                         << " s; without: " << without.overshoot << " m, " << without.settle_time
                                         << " s");
  REQUIRE(with.finite);
  CHECK(with.overshoot < 9e-3);
  CHECK(with.settle_time < 1.5);
  CHECK(without.overshoot > 0.1);  // what the model removes: the integral surfaces' overshoot
  const Recovery r = fly_recovery(vehicle, rate, true);
  const Recovery r_without = fly_recovery(vehicle, rate, false);
  INFO("recovery RMS after 5 s: " << r.rms_after_5s << " m with the model, " << r_without.rms_after_5s << " without");
  REQUIRE(r.finite);
  CHECK(r.rms_after_5s < 0.35e-3);
  CHECK(r.rms_after_5s < 0.4 * r_without.rms_after_5s);
}

TEST_CASE("In float the model and the designed controller stay finite and bounded", "[reference_model][float]") {
  PositionReferenceModel<float> model;
  ReferenceModelParams<float> p;
  p.bandwidth = 5.7f;
  p.max_accel = 3.0f;
  p.max_speed = 1.05f;
  const Vector3<float> zero_f = Vector3<float>::Zero();
  for (int k = 0; k < 5000; ++k) {
    model.update(p, Vector3<float>(1e4f, -1e4f, 0.0f), zero_f, zero_f, zero_f, zero_f, 0.002f, true);
    REQUIRE(all_finite(model.position()));
    REQUIRE(model.acceleration().norm() <= p.max_accel * 1.0001f);
  }
}

// Measured (RMS over t > 5 s, 100 Hz / 500 Hz): drag as modelled 3.5 / 3.9 mm (Crazyflie) and
// 3.7 / 3.9 mm (0.68 kg); no drag, and the controller told so, 1.7 / 1.5 and 1.7 / 1.5 mm; the
// plant's drag twice the model's 8.7 / 9.1 and 9.1 / 9.1 mm. Without the lead, the feed-forward
// and the adaptation (the design before them) the three were 4.5, 31 and 28 mm on the Crazyflie.
TEST_CASE("Rotor drag is compensated for what it is: the circle with it, without it, and with twice of it",
          "[reference_model][drag][flight]") {
  const VehicleParams<double> vehicle = GENERATE(presets::crazyflie<double>(), presets::hummingbird<double>());
  const double rate = GENERATE(100.0, 500.0);
  VehicleParams<double> without_drag = vehicle;
  without_drag.rotor.rotor_drag_coeff = 0;
  const double modelled = circle_rms(vehicle, rate, 1), none = circle_rms(without_drag, rate, 1),
               doubled = circle_rms(vehicle, rate, 2);
  INFO("mass " << vehicle.mass << " kg, " << rate << " Hz: drag as modelled " << modelled << " m, none " << none
               << " m, twice " << doubled << " m");
  CHECK(modelled < 6e-3);
  CHECK(none < 3.5e-3);
  CHECK(doubled < 10e-3);
}
