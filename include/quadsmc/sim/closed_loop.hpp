// quadsmc: the closed loop of reference, measurement, controller, actuator command and plant on
// the fixed-step loop, with observers that see every physics step.
#pragma once

#include <cstdint>
#include <tuple>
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

/// The two halves of a closed-loop step, on one flight's state: the control tick and the
/// observers. simulate_closed_loop runs them on the fixed-step loop; the simulator's batch engine
/// runs them flight by flight around its own integration of many plants at once.
template <class Scalar, class Controller, class ReferenceFn, class MeasureFn, class... Observers>
class ClosedLoopSteps {
 public:
  using ControlScalar = typename Controller::Scalar;
  /// What a control tick holds until the next one.
  struct Hold {
    Setpoint<Scalar> setpoint;
    ControlOutput<ControlScalar> control;
    ActuatorCommand<Scalar> command;
  };

  ClosedLoopSteps(const ClosedLoopSpec<Scalar>& spec, const PlantConfig<Scalar>& plant, Controller& controller,
                  ReferenceFn& reference, MeasureFn& measure, Observers&... observers)
      : control_every_(spec.loop.control_every),
        period_(ControlScalar(spec.loop.dt * Scalar(spec.loop.control_every))),
        feedback_(spec.rotor_speed_feedback && plant.rotors == RotorModel::dc_motor),
        controller_(controller),
        reference_(reference),
        measure_(measure),
        observers_(observers...) {}

  /// Control tick at step k, time t: setpoint = reference(t), measured = measure(k, t, x),
  /// controller.update(control, measured, setpoint, control period, measured rotor speeds),
  /// command = actuator_command(control).
  Hold control(std::int64_t k, Scalar t, const PlantState<Scalar>& x) {
    Hold hold;
    hold.setpoint = reference_(t);
    const Vector4<ControlScalar> rotor_speed =
        x.template segment<4>(StateIndex::rotor_speed_0).template cast<ControlScalar>();
    const Vector4<ControlScalar>* speed = feedback_ ? &rotor_speed : nullptr;
    if constexpr (std::is_same_v<ControlScalar, Scalar>) {
      controller_.update(hold.control, measure_(k, t, x), hold.setpoint, period_, speed);
    } else {
      const BodyState<ControlScalar> measured = measure_(k, t, x).template cast<ControlScalar>();
      controller_.update(hold.control, measured, hold.setpoint.template cast<ControlScalar>(), period_, speed);
    }
    hold.command = actuator_command<Scalar>(hold.control);
    return hold;
  }

  /// Every observer sees step k in order; false when one of them stops the flight.
  bool observe(std::int64_t k, Scalar t, const PlantState<Scalar>& x, const Hold& h) {
    const bool control_tick = k % control_every_ == 0;
    const Setpoint<Scalar> between = control_tick ? Setpoint<Scalar>{} : reference_(t);
    const Tick<Scalar, ControlScalar> tick{k,         t,        control_tick, x, control_tick ? h.setpoint : between,
                                           h.control, h.command};
    return std::apply(
        [&](auto&... observer) {
          bool go_on = true;
          ((go_on = detail::observe(observer, tick) && go_on), ...);
          return go_on;
        },
        observers_);
  }

 private:
  std::int64_t control_every_;
  ControlScalar period_;
  bool feedback_;
  Controller& controller_;
  ReferenceFn& reference_;
  MeasureFn& measure_;
  std::tuple<Observers&...> observers_;
};

/// Flies the closed loop. At every control tick (zero-order hold in between) ClosedLoopSteps'
/// control(); then every physics step each observer(tick) is called in order (one that returns
/// false stops the flight after all have seen the step), and the plant integrates one RK4 step.
/// `Controller` is any type with `Scalar` and SlidingModeController's in-place update(); a
/// controller in another scalar (a float controller on a double plant) gets its inputs cast.
/// Observers may change the plant's time-varying inputs (Plant::set_wind_force) for the next step.
template <class Scalar, class Controller, class ReferenceFn, class MeasureFn, class... Observers>
LoopResult<PlantState<Scalar>> simulate_closed_loop(const ClosedLoopSpec<Scalar>& spec, Plant<Scalar>& plant,
                                                    Controller& controller, ReferenceFn&& reference,
                                                    MeasureFn&& measure, Observers&&... observers) {
  using Steps = ClosedLoopSteps<Scalar, Controller, std::remove_reference_t<ReferenceFn>,
                                std::remove_reference_t<MeasureFn>, std::remove_reference_t<Observers>...>;
  Steps steps(spec, plant.config(), controller, reference, measure, observers...);
  using Hold = typename Steps::Hold;
  const auto control = [&](std::int64_t k, Scalar t, const PlantState<Scalar>& x) { return steps.control(k, t, x); };
  const auto derivative = [&](Scalar, const PlantState<Scalar>& x, const Hold& h) {
    return plant.derivative(x, h.command);
  };
  const auto observe_all = [&](std::int64_t k, Scalar t, const PlantState<Scalar>& x, const Hold& h) {
    return steps.observe(k, t, x, h);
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
