// quadsmc: the plant the simulator flies: a body model (paper or rigid body) with its four
// rotors (ideal or DC motors), driven by a held actuator command.
#pragma once

#include <cstdint>
#include <type_traits>

#include "quadsmc/model/airframe.hpp"
#include "quadsmc/model/paper_model.hpp"
#include "quadsmc/model/rigid_body.hpp"
#include "quadsmc/model/rotor.hpp"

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

namespace detail {
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE PlantState<Scalar> plant_derivative(const PlantConfig<Scalar>& c,
                                                                 const BodyConstants<Scalar>& k,
                                                                 const PlantState<Scalar>& x,
                                                                 const ActuatorCommand<Scalar>& cmd) {
  const bool dc_motor = c.rotors == RotorModel::dc_motor;
  const Vector4<Scalar> speed = acting_rotor_speed(c, x, cmd);
  PlantState<Scalar> d;
  QUADSMC_UNROLL
  for (int i = 0; i < 4; ++i) {
    d[StateIndex::rotor_speed_0 + i] =
        dc_motor ? rotor_acceleration(c.vehicle.rotor, x[StateIndex::rotor_speed_0 + i], cmd.voltage[i]) : Scalar(0);
  }
  const RotorWrench<Scalar> wrench = rotor_wrench(c.vehicle, speed);
  BodyState<Scalar> body;
  if (c.model == PlantModel::paper) {
    paper_model_derivative(body, c.vehicle, k, x, wrench.thrust, wrench.torque);
  } else {
    BodyDisturbance<Scalar> extra;
    extra.force = c.wind_force;
    extra.torque = c.disturbance_torque;
    extra.rotor_momentum_speed = c.gyroscopic ? rotor_momentum_speed(speed) : Scalar(0);
    extra.aerodynamic_friction = c.aerodynamic_friction;
    rigid_body_derivative(body, c.vehicle, k, x, wrench.thrust, wrench.torque, extra);
  }
  d.template head<StateIndex::body_size>() = body;
  return d;
}
}  // namespace detail

/// d/dt of the plant state: the body state of eq. (22) and, for dc_motor, the rotor speeds.
template <class Scalar>
PlantState<Scalar> plant_derivative(const PlantConfig<Scalar>& c, const PlantState<Scalar>& x,
                                    const ActuatorCommand<Scalar>& cmd) {
  return detail::plant_derivative(c, detail::BodyConstants<Scalar>::from(c.vehicle), x, cmd);
}

/// A plant configuration with the reciprocals of mass and inertia worked out once: what a
/// loop calls at every RK4 stage.
template <class Scalar>
class Plant {
 public:
  explicit Plant(const PlantConfig<Scalar>& c)
      : config_(c), constants_(detail::BodyConstants<Scalar>::from(c.vehicle)) {}
  QUADSMC_ALWAYS_INLINE PlantState<Scalar> derivative(const PlantState<Scalar>& x,
                                                      const ActuatorCommand<Scalar>& cmd) const {
    return detail::plant_derivative(config_, constants_, x, cmd);
  }
  const PlantConfig<Scalar>& config() const { return config_; }
  /// A time-varying external force (a gust), from the next step on (inertial frame, N).
  void set_wind_force(const Vector3<Scalar>& force) { config_.wind_force = force; }

 private:
  PlantConfig<Scalar> config_;
  detail::BodyConstants<Scalar> constants_;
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

}  // namespace quadsmc
