// quadsmc: one rotor, its DC motor and propeller, eqs. (9)-(14): parameters, the motor's
// dynamics and its steady states.
#pragma once

#include <cmath>

#include "quadsmc/core/math.hpp"
#include "quadsmc/core/range.hpp"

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

namespace ranges {
constexpr Range thrust_coeff = positive(1e9), drag_coeff = positive(1e9), motor_gain = positive(1e9),
                voltage_max = positive(1e9);
constexpr Range rotor_inertia = non_negative(1e9), friction_const = non_negative(1e9),
                friction_lin = non_negative(1e9), friction_quad = non_negative(1e9);
}  // namespace ranges

namespace presets {
/// Rotor constants of MODEL.md ("Parameters"): the paper gives none; these are the values
/// used for this airframe class in the same research line as the paper's ref. [9].
template <class Scalar>
RotorParams<Scalar> literature_rotor() {
  return {Scalar(2.9842e-5), Scalar(3.2320e-7), Scalar(2.8385e-5), Scalar(280.19),
          Scalar(189.63),    Scalar(6.0612),    Scalar(0.0122),    Scalar(12.0)};
}
}  // namespace presets

/// eq. (14): wdot = b V - beta0 - beta1 w - beta2 w^2, with V clamped to [0, V_max].
/// The rotor cannot turn backwards: at w <= 0 a negative acceleration is cut to 0.
template <class Scalar>
Scalar rotor_acceleration(const RotorParams<Scalar>& r, Scalar rotor_speed, Scalar voltage) {
  const Scalar v = clamp(voltage, Scalar(0), r.voltage_max);
  const Scalar accel = r.motor_gain * v - r.friction_const - r.friction_lin * rotor_speed -
                       r.friction_quad * rotor_speed * rotor_speed;
  return (rotor_speed <= Scalar(0) && accel < Scalar(0)) ? Scalar(0) : accel;
}

/// Voltage that holds a rotor at a constant speed: eq. (14) with wdot = 0.
template <class Scalar>
Scalar steady_state_voltage(const RotorParams<Scalar>& r, Scalar rotor_speed) {
  return (r.friction_const + r.friction_lin * rotor_speed + r.friction_quad * rotor_speed * rotor_speed) /
         r.motor_gain;
}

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

/// Highest steady rotor speed, at V_max (rad/s).
template <class Scalar>
Scalar max_rotor_speed(const RotorParams<Scalar>& r) {
  return steady_state_rotor_speed(r, r.voltage_max);
}

/// Largest thrust of one rotor, kf w_max^2 (N).
template <class Scalar>
Scalar max_rotor_force(const RotorParams<Scalar>& r) {
  const Scalar speed_max = max_rotor_speed(r);
  return r.thrust_coeff * speed_max * speed_max;
}

/// Names the first non-physical parameter, or returns nullptr when all are valid.
/// The strings are static: usable in firmware for a log line.
template <class Scalar>
const char* validate(const RotorParams<Scalar>& r) {
  // propeller
  if (!ranges::thrust_coeff.contains(r.thrust_coeff)) return "rotor.thrust_coeff must be in (0, 1e9] N s^2";
  if (!ranges::drag_coeff.contains(r.drag_coeff)) return "rotor.drag_coeff must be in (0, 1e9] N m s^2";
  if (!ranges::rotor_inertia.contains(r.rotor_inertia)) return "rotor.rotor_inertia must be in [0, 1e9] kg m^2";
  // motor friction, eq. (14): a finite steady speed needs beta1 or beta2
  if (!ranges::friction_const.contains(r.friction_const)) return "rotor.friction_const must be in [0, 1e9] rad/s^2";
  if (!ranges::friction_lin.contains(r.friction_lin)) return "rotor.friction_lin must be in [0, 1e9] 1/s";
  if (!ranges::friction_quad.contains(r.friction_quad)) return "rotor.friction_quad must be in [0, 1e9] 1/rad";
  if (!(r.friction_lin > Scalar(0) || r.friction_quad > Scalar(0))) {
    return "rotor.friction_lin and rotor.friction_quad cannot both be 0 (no finite steady speed)";
  }
  // drive
  if (!ranges::motor_gain.contains(r.motor_gain)) return "rotor.motor_gain must be in (0, 1e9] rad/s^2/V";
  if (!ranges::voltage_max.contains(r.voltage_max)) return "rotor.voltage_max must be in (0, 1e9] V";
  if (!(r.motor_gain * r.voltage_max > r.friction_const)) {
    return "rotor.voltage_max too low: the motor cannot overcome friction_const (b V_max <= beta0)";
  }
  return nullptr;
}

}  // namespace quadsmc
