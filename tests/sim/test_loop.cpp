// The fixed-step loop and the closed loop: every make_loop_config error, time from the step
// count, and the zero-order hold between control ticks.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::same_bits;

TEST_CASE("make_loop_config refuses every invalid timing with its own error", "[loop]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  LoopConfig<double> out;
  struct Case {
    double dt, period, duration;
    LoopConfigError expected;
  };
  const std::vector<Case> cases = {
      {0.0, 1e-3, 1.0, LoopConfigError::step_not_positive},
      {-1e-3, 1e-3, 1.0, LoopConfigError::step_not_positive},
      {nan, 1e-3, 1.0, LoopConfigError::step_not_positive},
      {inf, 1e-3, 1.0, LoopConfigError::step_not_positive},
      {1e-3, 0.5e-3, 1.0, LoopConfigError::control_period_too_short},
      {1e-3, nan, 1.0, LoopConfigError::control_period_too_short},
      {1e-3, 2.5e-3, 1.0, LoopConfigError::control_period_not_multiple},
      {1e-3, 1e-3 * (1 + 1e-6), 1.0, LoopConfigError::control_period_not_multiple},
      {1e-3, 1e-3, -1.0, LoopConfigError::duration_negative},
      {1e-3, 1e-3, nan, LoopConfigError::duration_negative},
      {1e-3, 1e-3, inf, LoopConfigError::duration_negative},
      {1e-3, 1e-3, 1.0005, LoopConfigError::duration_not_multiple},
      {1e-9, 1e-9, 1e7, LoopConfigError::too_many_steps},
  };
  for (const Case& c : cases) {
    INFO("dt " << c.dt << ", period " << c.period << ", duration " << c.duration);
    out.steps = -7;
    CHECK(make_loop_config(0.0, c.dt, c.period, c.duration, out) == c.expected);
    CHECK(out.steps == -7);  // a refused configuration leaves the output alone
  }
  // each error has its own description
  std::set<std::string> texts;
  for (const Case& c : cases) texts.insert(describe(c.expected));
  CHECK(texts.size() == 6);
  CHECK(std::string(describe(LoopConfigError::none)) == "ok");
}

TEST_CASE("make_loop_config counts whole steps and control periods, exactly at the rounding of decimal inputs",
          "[loop]") {
  LoopConfig<double> out;
  REQUIRE(make_loop_config(2.0, 1e-3, 5e-3, 20.0, out) == LoopConfigError::none);
  CHECK(out.steps == 20000);
  CHECK(out.control_every == 5);
  CHECK(same_bits(out.t0, 2.0));
  // 0.1 / 0.001 is 100.00000000000001 in double: still 100 steps
  REQUIRE(make_loop_config(0.0, 0.001, 0.001, 0.1, out) == LoopConfigError::none);
  CHECK(out.steps == 100);
  LoopConfig<float> in_float;
  REQUIRE(make_loop_config(0.0f, 1e-3f, 4e-3f, 1.0f, in_float) == LoopConfigError::none);
  CHECK(in_float.steps == 1000);
  CHECK(in_float.control_every == 4);
}

TEST_CASE("Time comes from the step count: t = t0 + k dt, bit for bit", "[loop]") {
  LoopConfig<double> loop;
  REQUIRE(make_loop_config(0.25, 1e-3, 1e-3, 3.0, loop) == LoopConfigError::none);
  std::int64_t mismatches = 0, observed = 0;
  run_fixed_step(
      loop, 0.0, [](std::int64_t, double, double) { return 0.0; }, [](double, double, double) { return 0.0; },
      [&](std::int64_t k, double t, double, double) {
        mismatches += !same_bits(t, 0.25 + double(k) * 1e-3);
        ++observed;
        return true;
      },
      [](double x) { return x; });
  CHECK(observed == 3001);
  CHECK(mismatches == 0);
}

TEST_CASE("Zero-order hold: the controller runs every control_every steps and its command holds in between", "[loop]") {
  LoopConfig<double> loop;
  REQUIRE(make_loop_config(0.0, 1e-3, 4e-3, 1.0, loop) == LoopConfigError::none);
  REQUIRE(loop.control_every == 4);
  std::vector<std::int64_t> control_steps;
  std::int64_t held_wrong = 0, derivative_wrong = 0;
  // the hold is the step at which the controller ran; x integrates xdot = hold
  const auto result = run_fixed_step(
      loop, 0.0,
      [&](std::int64_t k, double, double) {
        control_steps.push_back(k);
        return double(k);
      },
      [&](double, double, double hold) {
        derivative_wrong += !same_bits(hold, double(control_steps.back()));
        return hold;
      },
      [&](std::int64_t k, double, double, double hold) {
        held_wrong += !same_bits(hold, double(k - k % 4));
        return true;
      },
      [](double x) { return x; });
  CHECK(result.steps_done == 1000);
  CHECK(control_steps.size() == std::size_t(loop.steps / loop.control_every + 1));
  CHECK(control_steps.front() == 0);
  CHECK(control_steps.back() == 1000);
  for (std::size_t i = 1; i < control_steps.size(); ++i) CHECK(control_steps[i] - control_steps[i - 1] == 4);
  CHECK(held_wrong == 0);
  CHECK(derivative_wrong == 0);
  // x(1 s) = sum over the 250 hold periods of 4 dt * (step of the tick), exact for RK4 on a constant
  double expected = 0;
  for (std::int64_t k = 0; k < 1000; k += 4) expected += 4e-3 * double(k);
  CHECK(result.final_state == Approx(expected).epsilon(1e-12));
}

namespace {
// Counts its updates and records the dt it is given; flies the paper controller.
struct CountingController {
  using Scalar = double;
  SlidingModeController<double> inner;
  std::int64_t updates = 0;
  double last_dt = 0;
  void update(ControlOutput<double>& out, const BodyState<double>& s, const Setpoint<double>& sp, double dt,
              const Vector4<double>* speed) {
    ++updates;
    last_dt = dt;
    inner.update(out, s, sp, dt, speed);
  }
};
}  // namespace

TEST_CASE("The closed loop holds controller output and actuator command between control ticks", "[loop][closed-loop]") {
  PlantConfig<double> config;
  config.vehicle = presets::paper<double>();
  Plant<double> plant(config);
  CountingController controller{{config.vehicle, presets::paper_config<double>()}};
  Reference<double> reference;
  ClosedLoopSpec<double> spec;
  REQUIRE(make_loop_config(0.0, 1e-3, 5e-3, 2.0, spec.loop) == LoopConfigError::none);
  spec.initial_state = hover_state(config.vehicle, Vector3<double>::Zero());
  ActuatorCommand<double> held;
  Setpoint<double> at_tick;
  std::int64_t ticks = 0, changed_between = 0, wrong_setpoint = 0, wrong_command = 0;
  simulate_closed_loop(spec, plant, controller, reference, PerfectMeasurement<double>{}, [&](const Tick<double>& tick) {
    const ActuatorCommand<double> expected = actuator_command<double>(tick.control);
    wrong_command += !(tick.command.voltage == expected.voltage && tick.command.rotor_speed == expected.rotor_speed);
    if (tick.control_tick) {
      ++ticks;
      held = tick.command;
    } else {
      changed_between += !(tick.command.voltage == held.voltage);
    }
    // the observers see the reference at t, between ticks too
    at_tick = reference(tick.time);
    wrong_setpoint += !(tick.setpoint.position == at_tick.position && same_bits(tick.setpoint.yaw, at_tick.yaw));
  });
  CHECK(controller.updates == 2000 / 5 + 1);
  CHECK(ticks == controller.updates);
  CHECK(controller.last_dt == Approx(5e-3).epsilon(1e-15));
  CHECK(changed_between == 0);
  CHECK(wrong_command == 0);
  CHECK(wrong_setpoint == 0);
}

TEST_CASE("An observer that returns false stops the flight after every observer has seen that step", "[loop]") {
  PlantConfig<double> config;
  config.vehicle = presets::paper<double>();
  Plant<double> plant(config);
  SlidingModeController<double> controller(config.vehicle, presets::paper_config<double>());
  ClosedLoopSpec<double> spec;
  REQUIRE(make_loop_config(0.0, 1e-3, 1e-3, 1.0, spec.loop) == LoopConfigError::none);
  spec.initial_state = hover_state(config.vehicle, Vector3<double>::Zero());
  std::int64_t first_seen = -1, second_seen = -1;
  const auto r = simulate_closed_loop(
      spec, plant, controller, Reference<double>{}, PerfectMeasurement<double>{},
      [&](const Tick<double>& t) {
        first_seen = t.step;
        return t.step < 123;
      },
      [&](const Tick<double>& t) { second_seen = t.step; });
  CHECK(r.stopped);
  CHECK(r.steps_done == 123);
  CHECK(first_seen == 123);
  CHECK(second_seen == 123);
}
