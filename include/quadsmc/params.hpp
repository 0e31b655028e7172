// quadsmc: vehicle and rotor parameters, the paper's preset, and their validation.
// Firmware-facing: plain aggregates, no allocation.
#pragma once

#include <cmath>

#include "quadsmc/math.hpp"

namespace quadsmc {

/// DC motor and propeller of one rotor, eqs. (9)-(14). Rotor speeds in rad/s, voltages in V.
template <class Scalar>
struct RotorParams {
  Scalar thrust_coeff;    ///< kf: thrust F = kf w^2 (N s^2)
  Scalar drag_coeff;      ///< kd: reaction torque kd w^2 (N m s^2)
  Scalar rotor_inertia;   ///< Jr: rotor and propeller inertia about its axis (kg m^2)
  Scalar motor_gain;      ///< b in eq. (14): wdot = b V - beta0 - beta1 w - beta2 w^2 (rad/s^2/V)
  Scalar friction_const;  ///< beta0 (rad/s^2)
  Scalar friction_lin;    ///< beta1 (1/s)
  Scalar friction_quad;   ///< beta2 (1/rad)
  Scalar voltage_max;     ///< V_max: supply voltage, 0 <= V <= V_max (V)

  template <class Other>
  RotorParams<Other> cast() const {
    return {Other(thrust_coeff),   Other(drag_coeff),   Other(rotor_inertia),
            Other(motor_gain),     Other(friction_const), Other(friction_lin),
            Other(friction_quad),  Other(voltage_max)};
  }
};

/// Rigid airframe in the plus layout (MODEL.md, "Rotors and forces").
template <class Scalar>
struct VehicleParams {
  Scalar mass;                         ///< m (kg)
  Scalar arm_length;                   ///< l: centre of mass to rotor axis (m)
  Scalar gravity;                      ///< g (m/s^2)
  Vector3<Scalar> inertia;             ///< (Ixx, Iyy, Izz) principal inertia (kg m^2)
  Vector3<Scalar> rotational_friction; ///< Kfa: body torque -Kfa w|w| (N m s^2), rigid-body model
  Vector3<Scalar> translational_drag;  ///< Kft: force -Kft v (N s/m), rigid-body model
  RotorParams<Scalar> rotor;

  template <class Other>
  VehicleParams<Other> cast() const {
    return {Other(mass),
            Other(arm_length),
            Other(gravity),
            inertia.template cast<Other>(),
            rotational_friction.template cast<Other>(),
            translational_drag.template cast<Other>(),
            rotor.template cast<Other>()};
  }
};

namespace presets {

/// Rotor constants of MODEL.md ("Parameters"): the paper gives none; these are the values
/// used for this airframe class in the same research line as the paper's ref. [9].
template <class Scalar>
RotorParams<Scalar> literature_rotor() {
  return {Scalar(2.9842e-5), Scalar(3.2320e-7), Scalar(2.8385e-5), Scalar(280.19),
          Scalar(189.63),    Scalar(6.0612),    Scalar(0.0122),    Scalar(12.0)};
}

/// The paper's vehicle, Table 1: m = 0.52 kg, l = 0.205 m (printed "kg"), g = 9.81 m/s^2,
/// Ixx = Iyy = m l^2, Izz = 2 m l^2 (text under eq. (8)); rotors from literature_rotor();
/// friction and drag constants of MODEL.md (used by the rigid-body model only).
template <class Scalar>
VehicleParams<Scalar> paper() {
  const Scalar mass = Scalar(0.52);
  const Scalar arm = Scalar(0.205);
  const Scalar ixx = mass * arm * arm;
  return {mass,
          arm,
          Scalar(9.81),
          Vector3<Scalar>(ixx, ixx, Scalar(2) * ixx),
          Vector3<Scalar>(Scalar(5.567e-4), Scalar(5.567e-4), Scalar(6.354e-4)),
          Vector3<Scalar>(Scalar(0.032), Scalar(0.032), Scalar(0.048)),
          literature_rotor<Scalar>()};
}

/// As paper(), with the identified inertia of MODEL.md (Ix = Iy = 3.8278e-3,
/// Iz = 7.1345e-3 kg m^2) instead of the paper's m l^2 approximation.
template <class Scalar>
VehicleParams<Scalar> paper_identified_inertia() {
  VehicleParams<Scalar> p = paper<Scalar>();
  p.inertia = Vector3<Scalar>(Scalar(3.8278e-3), Scalar(3.8278e-3), Scalar(7.1345e-3));
  return p;
}

}  // namespace presets

/// Steady-state rotor speed of eq. (14) at a constant voltage: the non-negative root of
/// beta2 w^2 + beta1 w + beta0 - b V = 0, or 0 when b V <= beta0 (the rotor does not turn).
template <class Scalar>
Scalar steady_state_rotor_speed(const RotorParams<Scalar>& r, Scalar voltage) {
  using std::sqrt;
  const Scalar drive = r.motor_gain * voltage - r.friction_const;
  if (!(drive > Scalar(0))) return Scalar(0);
  // 2c / (beta1 + sqrt(beta1^2 + 4 beta2 c)): the root without cancellation, valid at beta2 = 0
  return Scalar(2) * drive /
         (r.friction_lin + sqrt(r.friction_lin * r.friction_lin + Scalar(4) * r.friction_quad * drive));
}

/// Names the first non-physical parameter, or returns nullptr when all are valid.
/// The strings are static: usable in firmware for a log line.
template <class Scalar>
const char* validate(const RotorParams<Scalar>& r) {
  using std::isfinite;
  if (!(isfinite(r.thrust_coeff) && r.thrust_coeff > Scalar(0))) return "rotor.thrust_coeff must be finite and > 0";
  if (!(isfinite(r.drag_coeff) && r.drag_coeff > Scalar(0))) return "rotor.drag_coeff must be finite and > 0";
  if (!(isfinite(r.rotor_inertia) && r.rotor_inertia >= Scalar(0))) return "rotor.rotor_inertia must be finite and >= 0";
  if (!(isfinite(r.motor_gain) && r.motor_gain > Scalar(0))) return "rotor.motor_gain must be finite and > 0";
  if (!(isfinite(r.friction_const) && r.friction_const >= Scalar(0))) return "rotor.friction_const must be finite and >= 0";
  if (!(isfinite(r.friction_lin) && r.friction_lin >= Scalar(0))) return "rotor.friction_lin must be finite and >= 0";
  if (!(isfinite(r.friction_quad) && r.friction_quad >= Scalar(0))) return "rotor.friction_quad must be finite and >= 0";
  if (!(r.friction_lin > Scalar(0) || r.friction_quad > Scalar(0))) return "rotor.friction_lin and rotor.friction_quad cannot both be 0 (no finite steady speed)";
  if (!(isfinite(r.voltage_max) && r.voltage_max > Scalar(0))) return "rotor.voltage_max must be finite and > 0";
  if (!(r.motor_gain * r.voltage_max > r.friction_const)) return "rotor.voltage_max too low: the motor cannot overcome friction_const (b V_max <= beta0)";
  return nullptr;
}

template <class Scalar>
const char* validate(const VehicleParams<Scalar>& p) {
  using std::isfinite;
  if (!(isfinite(p.mass) && p.mass > Scalar(0))) return "mass must be finite and > 0";
  if (!(isfinite(p.arm_length) && p.arm_length > Scalar(0))) return "arm_length must be finite and > 0";
  if (!(isfinite(p.gravity) && p.gravity > Scalar(0))) return "gravity must be finite and > 0";
  for (int i = 0; i < 3; ++i) {
    if (!(isfinite(p.inertia[i]) && p.inertia[i] > Scalar(0))) return "inertia components must be finite and > 0";
  }
  // A rigid body's principal moments obey the triangle inequality.
  if (p.inertia[0] + p.inertia[1] < p.inertia[2] || p.inertia[1] + p.inertia[2] < p.inertia[0] ||
      p.inertia[0] + p.inertia[2] < p.inertia[1]) {
    return "inertia violates the triangle inequality (Ixx + Iyy >= Izz, ...)";
  }
  for (int i = 0; i < 3; ++i) {
    if (!(isfinite(p.rotational_friction[i]) && p.rotational_friction[i] >= Scalar(0))) return "rotational_friction components must be finite and >= 0";
    if (!(isfinite(p.translational_drag[i]) && p.translational_drag[i] >= Scalar(0))) return "translational_drag components must be finite and >= 0";
  }
  if (const char* rotor_error = validate(p.rotor)) return rotor_error;
  const Scalar speed_max = steady_state_rotor_speed(p.rotor, p.rotor.voltage_max);
  if (!(Scalar(4) * p.rotor.thrust_coeff * speed_max * speed_max > p.mass * p.gravity)) {
    return "rotors cannot lift the vehicle: 4 kf w_max^2 <= m g at rotor.voltage_max";
  }
  return nullptr;
}

}  // namespace quadsmc
