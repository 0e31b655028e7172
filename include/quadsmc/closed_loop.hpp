// quadsmc: the plant with its rotors, and the closed loop of reference, controller,
// rotors and plant on the fixed-step loop. Simulator side.
#pragma once

#include <cstdint>
#include <type_traits>

#include "quadsmc/loop.hpp"
#include "quadsmc/models.hpp"
#include "quadsmc/rotors.hpp"
#include "quadsmc/smc.hpp"

namespace quadsmc {

enum class PlantModel : std::uint8_t {
  paper,       ///< eq. (1) translation, Euler-Lagrange rotation (the model the paper designs on)
  rigid_body,  ///< u R e3 with yaw, Newton-Euler, gyroscopic term, friction and drag
};

enum class RotorModel : std::uint8_t {
  ideal,     ///< rotor speeds follow the command at once
  dc_motor,  ///< eq. (14) per rotor, driven by the commanded voltages
};

template <class Scalar>
struct PlantConfig {
  VehicleParams<Scalar> vehicle;
  PlantModel model = PlantModel::paper;
  RotorModel rotors = RotorModel::dc_motor;
  bool aerodynamic_friction = true;   ///< rigid_body: Kfa and Kft of the vehicle
  bool gyroscopic = true;             ///< rigid_body: Jr term of the rotors
  Vector3<Scalar> wind_force = Vector3<Scalar>::Zero();          ///< constant external force, inertial (N)
  Vector3<Scalar> disturbance_torque = Vector3<Scalar>::Zero();  ///< constant external torque, body (N m)
};

/// What the plant receives from the controller and holds until the next control tick.
template <class Scalar>
struct ActuatorCommand {
  Vector4<Scalar> rotor_speed = Vector4<Scalar>::Zero();  ///< used by RotorModel::ideal (rad/s)
  Vector4<Scalar> voltage = Vector4<Scalar>::Zero();      ///< used by RotorModel::dc_motor (V)
};

/// Rotor speeds acting on the body at this instant.
template <class Scalar>
Vector4<Scalar> acting_rotor_speed(const PlantConfig<Scalar>& c, const PlantState<Scalar>& x,
                                   const ActuatorCommand<Scalar>& cmd) {
  return c.rotors == RotorModel::ideal ? cmd.rotor_speed
                                       : Vector4<Scalar>(x.template segment<4>(StateIndex::rotor_speed_0));
}

/// d/dt of the plant state (body state of eq. (22) and, for dc_motor, the rotor speeds), with
/// k = BodyConstants::from(c.vehicle) worked out once by the caller (Plant does).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE PlantState<Scalar> plant_derivative(const PlantConfig<Scalar>& c,
                                                                 const BodyConstants<Scalar>& k,
                                                                 const PlantState<Scalar>& x,
                                                                 const ActuatorCommand<Scalar>& cmd) {
  const bool dc_motor = c.rotors == RotorModel::dc_motor;
  // a whole-vector copy: SLP-vectorised code reads it in packets, which element-wise stores
  // would stall (store forwarding)
  const Vector4<Scalar> speed = acting_rotor_speed(c, x, cmd);
  PlantState<Scalar> d;
  QUADSMC_UNROLL
  for (int i = 0; i < 4; ++i) {
    d[StateIndex::rotor_speed_0 + i] =
        dc_motor ? rotor_acceleration(c.vehicle.rotor, x[StateIndex::rotor_speed_0 + i], cmd.voltage[i]) : Scalar(0);
  }
  const RotorWrench<Scalar> wrench = rotor_wrench(c.vehicle, speed);
  // The body state is read from x in place. Its derivative goes through a local and one block
  // copy: the copy's packet stores are what the RK4 sums then read without a stall.
  BodyState<Scalar> body;
  if (c.model == PlantModel::paper) {
    detail::paper_model_derivative(body, c.vehicle, k, x, wrench.thrust, wrench.torque);
  } else {
    BodyDisturbance<Scalar> extra;
    extra.force = c.wind_force;
    extra.torque = c.disturbance_torque;
    extra.rotor_momentum_speed = c.gyroscopic ? rotor_momentum_speed(speed) : Scalar(0);
    extra.aerodynamic_friction = c.aerodynamic_friction;
    detail::rigid_body_derivative(body, c.vehicle, k, x, wrench.thrust, wrench.torque, extra);
  }
  d.template head<StateIndex::body_size>() = body;
  return d;
}

/// The same, working out the constants on each call.
template <class Scalar>
PlantState<Scalar> plant_derivative(const PlantConfig<Scalar>& c, const PlantState<Scalar>& x,
                                    const ActuatorCommand<Scalar>& cmd) {
  return plant_derivative(c, BodyConstants<Scalar>::from(c.vehicle), x, cmd);
}

/// A plant configuration with its constants worked out once: what a loop calls at every RK4 stage.
template <class Scalar>
class Plant {
 public:
  explicit Plant(const PlantConfig<Scalar>& c) : config_(c), constants_(BodyConstants<Scalar>::from(c.vehicle)) {}
  QUADSMC_ALWAYS_INLINE PlantState<Scalar> derivative(const PlantState<Scalar>& x,
                                                      const ActuatorCommand<Scalar>& cmd) const {
    return plant_derivative(config_, constants_, x, cmd);
  }
  const PlantConfig<Scalar>& config() const { return config_; }

 private:
  PlantConfig<Scalar> config_;
  BodyConstants<Scalar> constants_;
};

/// Keeps the plant state admissible after a step: rotor speeds >= 0.
template <class Scalar>
PlantState<Scalar> project_plant_state(PlantState<Scalar> x) {
  for (int i = 0; i < 4; ++i) {
    if (x[StateIndex::rotor_speed_0 + i] < Scalar(0)) x[StateIndex::rotor_speed_0 + i] = Scalar(0);
  }
  return x;
}

/// The plant state at hover: position p, yaw psi, everything at rest, rotors at hover speed.
template <class Scalar>
PlantState<Scalar> hover_state(const VehicleParams<Scalar>& v, const std::common_type_t<Vector3<Scalar>>& p,
                               std::common_type_t<Scalar> psi = Scalar(0)) {
  using std::sqrt;
  PlantState<Scalar> x = PlantState<Scalar>::Zero();
  x[StateIndex::x] = p[0];
  x[StateIndex::y] = p[1];
  x[StateIndex::z] = p[2];
  x[StateIndex::psi] = psi;
  const Scalar speed = sqrt(v.mass * v.gravity / (Scalar(4) * v.rotor.thrust_coeff));
  for (int i = 0; i < 4; ++i) x[StateIndex::rotor_speed_0 + i] = speed;
  return x;
}

/// What one control tick decided: the reference it used and the controller's output.
template <class Scalar>
struct ControlSample {
  Setpoint<Scalar> setpoint;
  ControlOutput<Scalar> control;
  ActuatorCommand<Scalar> command;
};

/// Closes the loop: every control tick, setpoint = reference(t), measured = measure(k, t, x),
/// control = controller.update(measured, setpoint, control period, measured rotor speeds);
/// the plant integrates with the command held. observe(k, t, x, sample) -> bool (false stops).
template <class Scalar, class ReferenceFn, class Measure, class Observer>
LoopResult<PlantState<Scalar>> simulate_closed_loop(const PlantConfig<Scalar>& plant,
                                                    SlidingModeController<Scalar>& controller,
                                                    ReferenceFn&& reference, const LoopConfig<Scalar>& loop,
                                                    const PlantState<Scalar>& x0, Measure&& measure,
                                                    Observer&& observe, bool rotor_speed_feedback = true) {
  const Scalar control_period = loop.dt * Scalar(loop.control_every);
  const auto control = [&](std::int64_t k, Scalar t, const PlantState<Scalar>& x) {
    ControlSample<Scalar> sample;
    sample.setpoint = reference(t);
    const BodyState<Scalar> measured = measure(k, t, x);
    const Vector4<Scalar> rotor_speed = x.template segment<4>(StateIndex::rotor_speed_0);
    const bool feedback = rotor_speed_feedback && plant.rotors == RotorModel::dc_motor;
    sample.control = controller.update(measured, sample.setpoint, control_period, feedback ? &rotor_speed : nullptr);
    sample.command.rotor_speed = sample.control.rotor_speed;
    sample.command.voltage = sample.control.voltage;
    return sample;
  };
  const Plant<Scalar> model(plant);
  const auto derivative = [&](Scalar, const PlantState<Scalar>& x, const ControlSample<Scalar>& s) {
    return model.derivative(x, s.command);
  };
  return run_fixed_step(loop, x0, control, derivative, observe,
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
