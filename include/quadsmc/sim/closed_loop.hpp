// quadsmc: the closed loop of reference, measurement, controller, actuator command and plant on
// the fixed-step loop, with observers that see every physics step.
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>

#include "quadsmc/control/attitude_extraction.hpp"
#include "quadsmc/control/setpoint.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/model/plant.hpp"
#include "quadsmc/sim/loop.hpp"

namespace quadsmc {

/// The desired-tilt formula that belongs to a plant model: the paper's eqs. (33)-(34) for the
/// paper model, the rigid-body one (with yaw) for the rigid body.
constexpr AttitudeExtraction extraction_for(PlantModel model) {
  return model == PlantModel::paper ? AttitudeExtraction::paper_model : AttitudeExtraction::rigid_body;
}

/// What the plant receives from a controller output: its rotor speeds and voltages, in the
/// plant's scalar.
template <class PlantScalar, class ControlScalar>
ActuatorCommand<PlantScalar> actuator_command(const ControlOutput<ControlScalar>& out) {
  return {out.rotor_speed.template cast<PlantScalar>(), out.voltage.template cast<PlantScalar>()};
}

template <class Scalar>
struct ClosedLoopSpec {
  LoopConfig<Scalar> loop;           ///< physics step, controller period, duration
  PlantState<Scalar> initial_state;  ///< e.g. hover_state(...)
  bool rotor_speed_feedback = true;  ///< DC rotors: the true rotor speeds go to the controller's speed loop
};

/// What an observer sees at physics step k, t = t0 + k dt, before that step is integrated.
template <class Scalar, class ControlScalar = Scalar>
struct Tick {
  std::int64_t step;                            ///< k
  Scalar time;                                  ///< t (s)
  bool control_tick;                            ///< the controller ran at this step
  const PlantState<Scalar>& state;              ///< true plant state
  const Setpoint<Scalar>& setpoint;             ///< reference(t)
  const ControlOutput<ControlScalar>& control;  ///< held output of the last control tick
  const ActuatorCommand<Scalar>& command;       ///< held command the plant receives
};

namespace detail {
// Calls an observer; one that returns void never stops the loop.
template <class Observer, class TickType>
bool observe(Observer& observer, const TickType& tick) {
  if constexpr (std::is_void_v<decltype(observer(tick))>) {
    observer(tick);
    return true;
  } else {
    return observer(tick);
  }
}
}  // namespace detail

/// Flies the closed loop. At every control tick (zero-order hold in between):
///   setpoint = reference(t), measured = measure(k, t, x),
///   controller.update(control, measured, setpoint, control period, measured rotor speeds),
///   command = actuator_command(control).
/// Then every physics step each observer(tick) is called in order (one that returns false stops
/// the flight after all have seen the step), and the plant integrates one RK4 step.
/// `Controller` is any type with `Scalar` and SlidingModeController's in-place update(); a
/// controller in another scalar (a float controller on a double plant) gets its inputs cast.
/// Observers may change the plant's time-varying inputs (Plant::set_wind_force) for the next step.
template <class Scalar, class Controller, class ReferenceFn, class MeasureFn, class... Observers>
LoopResult<PlantState<Scalar>> simulate_closed_loop(const ClosedLoopSpec<Scalar>& spec, Plant<Scalar>& plant,
                                                    Controller& controller, ReferenceFn&& reference,
                                                    MeasureFn&& measure, Observers&&... observers) {
  using ControlScalar = typename Controller::Scalar;
  struct Hold {
    Setpoint<Scalar> setpoint;
    ControlOutput<ControlScalar> control;
    ActuatorCommand<Scalar> command;
  };
  const ControlScalar period = ControlScalar(spec.loop.dt * Scalar(spec.loop.control_every));
  const bool feedback = spec.rotor_speed_feedback && plant.config().rotors == RotorModel::dc_motor;
  const auto control = [&](std::int64_t k, Scalar t, const PlantState<Scalar>& x) {
    Hold hold;
    hold.setpoint = reference(t);
    const Vector4<ControlScalar> rotor_speed =
        x.template segment<4>(StateIndex::rotor_speed_0).template cast<ControlScalar>();
    const Vector4<ControlScalar>* speed = feedback ? &rotor_speed : nullptr;
    if constexpr (std::is_same_v<ControlScalar, Scalar>) {
      controller.update(hold.control, measure(k, t, x), hold.setpoint, period, speed);
    } else {
      const BodyState<ControlScalar> measured = measure(k, t, x).template cast<ControlScalar>();
      controller.update(hold.control, measured, hold.setpoint.template cast<ControlScalar>(), period, speed);
    }
    hold.command = actuator_command<Scalar>(hold.control);
    return hold;
  };
  const auto derivative = [&](Scalar, const PlantState<Scalar>& x, const Hold& h) {
    return plant.derivative(x, h.command);
  };
  const auto observe_all = [&](std::int64_t k, Scalar t, const PlantState<Scalar>& x, const Hold& h) {
    const bool control_tick = k % spec.loop.control_every == 0;
    const Setpoint<Scalar> between = control_tick ? Setpoint<Scalar>{} : reference(t);
    const Tick<Scalar, ControlScalar> tick{k, t, control_tick, x, control_tick ? h.setpoint : between, h.control,
                                           h.command};
    bool go_on = true;
    ((go_on = detail::observe(observers, tick) && go_on), ...);
    static_cast<void>(tick);  // no observers
    return go_on;
  };
  return run_fixed_step(spec.loop, spec.initial_state, control, derivative, observe_all,
                        [](const PlantState<Scalar>& x) { return project_plant_state(x); });
}

/// Perfect measurement: the body part of the plant state.
template <class Scalar>
struct PerfectMeasurement {
  BodyState<Scalar> operator()(std::int64_t, Scalar, const PlantState<Scalar>& x) const {
    return x.template head<StateIndex::body_size>();
  }
};

}  // namespace quadsmc
