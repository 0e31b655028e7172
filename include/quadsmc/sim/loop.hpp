// quadsmc: the deterministic fixed-step loop. Physics steps of dt, a controller that runs
// every `control_every` steps with a zero-order hold in between, time t = t0 + k dt.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "quadsmc/sim/rk4.hpp"

namespace quadsmc {

template <class Scalar>
struct LoopConfig {
  Scalar t0 = Scalar(0);           ///< start time (s)
  Scalar dt = Scalar(0.001);       ///< physics step (s)
  std::int64_t steps = 0;          ///< number of physics steps; the run covers [t0, t0 + steps dt]
  std::int64_t control_every = 1;  ///< controller period in physics steps (>= 1)
};

enum class LoopConfigError : std::uint8_t {
  none = 0,
  step_not_positive,            ///< dt must be finite and > 0
  control_period_too_short,     ///< controller period must be >= dt
  control_period_not_multiple,  ///< controller period must be a whole multiple of dt
  duration_negative,            ///< duration must be finite and >= 0
  duration_not_multiple,        ///< duration must be a whole number of physics steps
  too_many_steps,               ///< duration / dt exceeds the step counter
};

inline const char* describe(LoopConfigError e) {
  switch (e) {
    case LoopConfigError::none: return "ok";
    case LoopConfigError::step_not_positive: return "physics step must be finite and > 0";
    case LoopConfigError::control_period_too_short: return "controller period must be at least one physics step";
    case LoopConfigError::control_period_not_multiple:
      return "controller period must be a whole multiple of the physics step";
    case LoopConfigError::duration_negative: return "duration must be finite and >= 0";
    case LoopConfigError::duration_not_multiple: return "duration must be a whole number of physics steps";
    case LoopConfigError::too_many_steps: return "duration / physics step is too large";
  }
  return "unknown";
}

namespace detail {
/// n when value / unit is a whole number n >= 0 up to the rounding of the two Scalars
/// (8 ulp of Scalar relative), -1 when it is not, -2 when it is too large to count.
template <class Scalar>
std::int64_t whole_multiple(Scalar value, Scalar unit) {
  using std::fabs;
  using std::round;
  const double ratio = double(value) / double(unit);
  if (!(ratio < 9.0e15)) return -2;
  const double n = round(ratio);
  const double tolerance = 8.0 * double(std::numeric_limits<Scalar>::epsilon()) * (n > 1.0 ? n : 1.0);
  return fabs(ratio - n) <= tolerance ? static_cast<std::int64_t>(n) : -1;
}
}  // namespace detail

/// Checks and builds a loop configuration from times in seconds.
template <class Scalar>
LoopConfigError make_loop_config(Scalar t0, Scalar dt, Scalar control_period, Scalar duration,
                                 LoopConfig<Scalar>& out) {
  using std::isfinite;
  if (!(isfinite(dt) && dt > Scalar(0))) return LoopConfigError::step_not_positive;
  if (!(isfinite(control_period) && control_period >= dt * Scalar(1 - 1e-9)))
    return LoopConfigError::control_period_too_short;
  if (!(isfinite(duration) && duration >= Scalar(0))) return LoopConfigError::duration_negative;
  const std::int64_t every = detail::whole_multiple(control_period, dt);
  if (every < 1) return LoopConfigError::control_period_not_multiple;
  const std::int64_t steps = detail::whole_multiple(duration, dt);
  if (steps == -2) return LoopConfigError::too_many_steps;
  if (steps < 0) return LoopConfigError::duration_not_multiple;
  out.t0 = t0;
  out.dt = dt;
  out.steps = steps;
  out.control_every = every;
  return LoopConfigError::none;
}

template <class State>
struct LoopResult {
  State final_state;
  std::int64_t steps_done = 0;  ///< physics steps integrated
  bool stopped = false;         ///< the observer asked to stop
};

/// Runs the loop:
///   for k = 0..steps: t = t0 + k dt
///     if k % control_every == 0: hold = control(k, t, x)        (zero-order hold)
///     if !observe(k, t, x, hold): stop
///     if k < steps: x = project(rk4_step(f(., ., hold), t, x, dt))
/// `derivative(t, x, hold)` returns xdot; `project(x)` maps a state back onto its
/// admissible set (e.g. rotor speeds >= 0). Same inputs, same bits.
template <class Scalar, class State, class Control, class Derivative, class Observer, class Project>
LoopResult<State> run_fixed_step(const LoopConfig<Scalar>& config, const State& x0, Control&& control,
                                 Derivative&& derivative, Observer&& observe, Project&& project) {
  LoopResult<State> result{x0, 0, false};
  State& x = result.final_state;
  using Hold = std::decay_t<decltype(control(std::int64_t(0), config.t0, x0))>;
  Hold hold = control(std::int64_t(0), config.t0, x0);
  for (std::int64_t k = 0; k <= config.steps; ++k) {
    // time from the step count, not by accumulating dt: no drift, same bits on every run
    const Scalar t = config.t0 + Scalar(k) * config.dt;
    if (k > 0 && k % config.control_every == 0) hold = control(k, t, x);
    if (!observe(k, t, static_cast<const State&>(x), static_cast<const Hold&>(hold))) {
      result.stopped = true;
      break;
    }
    if (k == config.steps) break;
    const auto f = [&](Scalar tau, const State& y) -> State { return derivative(tau, y, hold); };
    x = project(rk4_step(f, t, static_cast<const State&>(x), config.dt));
    result.steps_done = k + 1;
  }
  return result;
}

}  // namespace quadsmc
