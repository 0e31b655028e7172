// quadsmc: the plant the simulator flies: a body model (paper or rigid body) with its four
// rotors (ideal, DC motors or first-order lags) and, on the rigid body, their aerodynamics,
// driven by a held actuator command.
#pragma once

#include <cstdint>
#include <type_traits>

#include "quadsmc/model/airframe.hpp"
#include "quadsmc/model/paper_model.hpp"
#include "quadsmc/model/rigid_body.hpp"
#include "quadsmc/model/rotor_aerodynamics.hpp"
#include "quadsmc/model/rotor.hpp"

namespace quadsmc {

enum class PlantModel : std::uint8_t {
  paper,       ///< eq. (1) translation, Euler-Lagrange rotation (the model the paper designs on)
  rigid_body,  ///< u R e3 with yaw, Newton-Euler, gyroscopic term, friction and drag
};

template <class Scalar>
struct PlantConfig {
  VehicleParams<Scalar> vehicle;
  PlantModel model = PlantModel::paper;
  RotorModel rotors = RotorModel::dc_motor;
  bool aerodynamic_friction = true;     ///< rigid_body: Kfa and Kft of the vehicle
  bool gyroscopic = true;               ///< rigid_body: Jr term of the rotors
  RotorAerodynamics aerodynamics = {};  ///< rigid_body: rotor drag and inflow, with the rotor's coefficients
  Vector3<Scalar> wind_velocity = Vector3<Scalar>::Zero();       ///< air velocity, inertial (m/s), rigid_body
  Vector3<Scalar> wind_force = Vector3<Scalar>::Zero();          ///< constant external force, inertial (N)
  Vector3<Scalar> disturbance_torque = Vector3<Scalar>::Zero();  ///< constant external torque, body (N m)
};

/// What the plant receives from the controller and holds until the next control tick.
template <class Scalar>
struct ActuatorCommand {
  Vector4<Scalar> rotor_speed = Vector4<Scalar>::Zero();  ///< used by RotorModel::ideal and first_order (rad/s)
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
// Whether rotor drag or inflow acts on this plant (both need the rigid body and a coefficient).
template <class Scalar>
bool rotor_aerodynamics_active(const PlantConfig<Scalar>& c) {
  const RotorParams<Scalar>& r = c.vehicle.rotor;
  return c.model == PlantModel::rigid_body && ((c.aerodynamics.rotor_drag && r.rotor_drag_coeff > Scalar(0)) ||
                                               (c.aerodynamics.inflow && r.inflow_coeff > Scalar(0)));
}

template <class Scalar>
inline QUADSMC_ALWAYS_INLINE PlantState<Scalar> plant_derivative(const PlantConfig<Scalar>& c,
                                                                 const BodyConstants<Scalar>& k,
                                                                 const PlantState<Scalar>& x,
                                                                 const ActuatorCommand<Scalar>& cmd,
                                                                 bool aerodynamics_active) {
  const Vector4<Scalar> speed = acting_rotor_speed(c, x, cmd);
  PlantState<Scalar> d;
  QUADSMC_UNROLL
  for (int i = 0; i < 4; ++i) {
    const Scalar w = x[StateIndex::rotor_speed_0 + i];
    d[StateIndex::rotor_speed_0 + i] =
        c.rotors == RotorModel::dc_motor      ? rotor_acceleration(c.vehicle.rotor, w, cmd.voltage[i])
        : c.rotors == RotorModel::first_order ? first_order_rotor_acceleration(c.vehicle.rotor, w, cmd.rotor_speed[i])
                                              : Scalar(0);
  }
  BodyState<Scalar> body;
  if (c.model == PlantModel::paper) {
    const RotorWrench<Scalar> wrench = rotor_wrench(k.rotors, c.vehicle, speed);
    paper_model_derivative(body, c.vehicle, k, x, wrench.thrust, wrench.torque);
  } else {
    BodyDisturbance<Scalar> extra;
    extra.force = c.wind_force;
    extra.torque = c.disturbance_torque;
    extra.rotor_momentum_speed = c.gyroscopic ? rotor_momentum_speed(k.rotors.spin, speed) : Scalar(0);
    extra.aerodynamic_friction = c.aerodynamic_friction;
    extra.wind_velocity = c.wind_velocity;
    if (aerodynamics_active) {
      const AttitudeTrig<Scalar> a = AttitudeTrig<Scalar>::from(x[StateIndex::theta], x[StateIndex::phi]);
      const Matrix3<Scalar> rotation = rotation_matrix(x[StateIndex::psi], a);
      const RotorLoads<Scalar> loads = rotor_loads(k.rotors, c.vehicle.rotor, c.aerodynamics, rotation,
                                                   body_rates(a, Vector3<Scalar>(euler_rates(x))),
                                                   Vector3<Scalar>(velocity(x) - c.wind_velocity), speed);
      extra.force += rotate(rotation, loads.plane_force);  // the H-forces, to the inertial frame
      rigid_body_derivative(body, c.vehicle, k, x, loads.thrust, loads.torque, extra);
    } else {
      const RotorWrench<Scalar> wrench = rotor_wrench(k.rotors, c.vehicle, speed);
      rigid_body_derivative(body, c.vehicle, k, x, wrench.thrust, wrench.torque, extra);
    }
  }
  d.template head<StateIndex::body_size>() = body;
  return d;
}
}  // namespace detail

/// Names what makes a plant configuration unflyable, or nullptr: the vehicle's validate(), and
/// rotor constants for the plant's rotor model (a DC plant needs eq. (14)'s constants, a
/// first-order plant a time constant and a speed range).
template <class Scalar>
const char* validate(const PlantConfig<Scalar>& c) {
  if (const char* e = validate(c.vehicle)) return e;
  if (c.rotors == RotorModel::dc_motor && c.vehicle.rotor.model != RotorModel::dc_motor) {
    return "plant rotors dc_motor: the vehicle's rotor has no DC-motor constants (its model is not dc_motor)";
  }
  if (c.rotors == RotorModel::first_order && c.vehicle.rotor.model != RotorModel::first_order) {
    return "plant rotors first_order: the vehicle's rotor has no time constant (its model is not first_order)";
  }
  return nullptr;
}

/// d/dt of the plant state: the body state of eq. (22) and, for dc_motor, the rotor speeds.
template <class Scalar>
PlantState<Scalar> plant_derivative(const PlantConfig<Scalar>& c, const PlantState<Scalar>& x,
                                    const ActuatorCommand<Scalar>& cmd) {
  return detail::plant_derivative(c, detail::BodyConstants<Scalar>::from(c.vehicle), x, cmd,
                                  detail::rotor_aerodynamics_active(c));
}

/// A plant configuration with the reciprocals of mass and inertia worked out once: what a
/// loop calls at every RK4 stage.
template <class Scalar>
class Plant {
 public:
  explicit Plant(const PlantConfig<Scalar>& c)
      : config_(c),
        constants_(detail::BodyConstants<Scalar>::from(c.vehicle)),
        aerodynamics_active_(detail::rotor_aerodynamics_active(c)) {}
  QUADSMC_ALWAYS_INLINE PlantState<Scalar> derivative(const PlantState<Scalar>& x,
                                                      const ActuatorCommand<Scalar>& cmd) const {
    return detail::plant_derivative(config_, constants_, x, cmd, aerodynamics_active_);
  }
  const PlantConfig<Scalar>& config() const { return config_; }
  /// A time-varying external force (a gust), from the next step on (inertial frame, N).
  void set_wind_force(const Vector3<Scalar>& force) { config_.wind_force = force; }

 private:
  PlantConfig<Scalar> config_;
  detail::BodyConstants<Scalar> constants_;
  bool aerodynamics_active_;  // rotor drag or inflow acts (worked out once)
};

/// Keeps the plant state admissible after a step: rotor speeds >= 0.
template <class Scalar>
PlantState<Scalar> project_plant_state(PlantState<Scalar> x) {
  for (int i = 0; i < 4; ++i) {
    const Scalar speed = x[StateIndex::rotor_speed_0 + i];
    x[StateIndex::rotor_speed_0 + i] = select(speed < Scalar(0), Scalar(0), speed);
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
  const Airframe<Scalar>& a = v.airframe;
  if (a.layout != AirframeLayout::custom && all_exactly(a.thrust_scale, Scalar(1))) {
    const Scalar speed = hover_rotor_speed(v);
    for (int i = 0; i < 4; ++i) x[StateIndex::rotor_speed_0 + i] = speed;
  } else {  // the forces that give m g and no torque: B^-1 (m g, 0, 0, 0)
    const RotorGeometry<Scalar> g = rotor_geometry(v);
    const Eigen::Matrix<Scalar, 4, 4> inverse = allocation_matrix(g).inverse();
    for (int i = 0; i < 4; ++i) {
      x[StateIndex::rotor_speed_0 + i] = sqrt_nonnegative(inverse(i, 0) * v.mass * v.gravity / g.thrust_coeff[i]);
    }
  }
  return x;
}

}  // namespace quadsmc
