// quadsmc: one rotor, its motor and propeller: eqs. (9)-(14)'s DC motor or a first-order speed
// lag, the propeller's aerodynamic coefficients, and the motor's steady states.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/core/math.hpp"
#include "quadsmc/core/range.hpp"

namespace quadsmc {

/// How a rotor's speed follows its command.
enum class RotorModel : std::uint8_t {
  ideal,        ///< the speed is the command at once
  dc_motor,     ///< eq. (14), driven by a voltage
  first_order,  ///< wdot = (w_cmd - w) / time_constant, w_cmd in [speed_min, speed_max]: most ESCs and simulators
};

/// Motor and propeller of one rotor, eqs. (9)-(14). Rotor speeds in rad/s, voltages in V.
/// `model` says which motor constants apply: the DC motor's (motor_gain ... voltage_max) or the
/// first-order lag's (time_constant, speed_min, speed_max).
template <class Scalar>
struct RotorParams {
  Scalar thrust_coeff;                      ///< kf: thrust F = kf w^2 (N s^2)
  Scalar drag_coeff;                        ///< kd: reaction torque kd w^2 (N m s^2)
  Scalar rotor_inertia;                     ///< Jr: rotor and propeller inertia about its axis (kg m^2)
  Scalar motor_gain;                        ///< b in eq. (14): wdot = b V - beta0 - beta1 w - beta2 w^2 (rad/s^2/V)
  Scalar friction_const;                    ///< beta0 (rad/s^2)
  Scalar friction_lin;                      ///< beta1 (1/s)
  Scalar friction_quad;                     ///< beta2 (1/rad)
  Scalar voltage_max;                       ///< V_max: supply voltage, 0 <= V <= V_max (V)
  RotorModel model = RotorModel::dc_motor;  ///< the motor this rotor has (ideal: none modelled)
  Scalar time_constant = Scalar(0);         ///< first_order: tau (s)
  Scalar speed_min = Scalar(0);             ///< first_order, ideal: lowest speed, e.g. an ESC's idle (rad/s)
  Scalar speed_max = Scalar(0);             ///< first_order, ideal: highest speed (rad/s)
  /// Normalised command u in [0, 1] of a throttle-driven ESC: F / F_max = (1 - a) u + a u^2
  /// (PX4's THR_MDL_FAC). a = 1: speed proportional to u; a = 0: thrust proportional to u.
  Scalar thrust_curve = Scalar(1);
  /// Rotor drag (H-force) of each rotor in its plane: -c_h w v_perp, v_perp the hub's
  /// air-relative velocity in the rotor plane (N s^2/m per rad: N per (m/s) per (rad/s)).
  Scalar rotor_drag_coeff = Scalar(0);
  /// Thrust lost in climb (inflow): F = kf w^2 - c_z w v_axial, v_axial the hub's
  /// air-relative velocity along z_b (N s^2/m per rad).
  Scalar inflow_coeff = Scalar(0);

  template <class Other>
  RotorParams<Other> cast() const {
    return {Other(thrust_coeff),  Other(drag_coeff),       Other(rotor_inertia),
            Other(motor_gain),    Other(friction_const),   Other(friction_lin),
            Other(friction_quad), Other(voltage_max),      model,
            Other(time_constant), Other(speed_min),        Other(speed_max),
            Other(thrust_curve),  Other(rotor_drag_coeff), Other(inflow_coeff)};
  }
};

namespace ranges {
constexpr Range thrust_coeff = positive(1e9), drag_coeff = positive(1e9);
constexpr Range rotor_inertia = non_negative(1e9), friction_const = non_negative(1e9), friction_lin = non_negative(1e9),
                friction_quad = non_negative(1e9);
// 0 where the model has none (a DC motor's time constant and speed range, the drive of a
// first-order motor); validate() asks for > 0 where it has
constexpr Range motor_gain = non_negative(1e9), voltage_max = non_negative(1e9);
constexpr Range time_constant = non_negative(10), speed_min = non_negative(1e6), speed_max = non_negative(1e6),
                thrust_curve = non_negative(1), rotor_drag_coeff = non_negative(1e3), inflow_coeff = non_negative(1e3);
}  // namespace ranges

namespace presets {
/// Rotor constants of docs/model.md ("Parameters"): the paper gives none; these are the values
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
  const Scalar accel =
      r.motor_gain * v - r.friction_const - r.friction_lin * rotor_speed - r.friction_quad * rotor_speed * rotor_speed;
  return select(rotor_speed <= Scalar(0) && accel < Scalar(0), Scalar(0), accel);
}

/// Voltage that holds a rotor at a constant speed: eq. (14) with wdot = 0.
template <class Scalar>
Scalar steady_state_voltage(const RotorParams<Scalar>& r, Scalar rotor_speed) {
  return (r.friction_const + r.friction_lin * rotor_speed + r.friction_quad * rotor_speed * rotor_speed) / r.motor_gain;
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

/// Highest rotor speed: the steady speed at V_max for a DC motor, speed_max otherwise (rad/s).
template <class Scalar>
Scalar max_rotor_speed(const RotorParams<Scalar>& r) {
  return r.model == RotorModel::dc_motor ? steady_state_rotor_speed(r, r.voltage_max) : r.speed_max;
}

/// Lowest commanded rotor speed: 0 for a DC motor, speed_min otherwise (rad/s).
template <class Scalar>
Scalar min_rotor_speed(const RotorParams<Scalar>& r) {
  return r.model == RotorModel::dc_motor ? Scalar(0) : r.speed_min;
}

/// First-order lag: wdot = (w_cmd - w) / tau, w_cmd clamped to [speed_min, speed_max].
template <class Scalar>
Scalar first_order_rotor_acceleration(const RotorParams<Scalar>& r, Scalar rotor_speed, Scalar speed_command) {
  return (clamp(speed_command, r.speed_min, r.speed_max) - rotor_speed) / r.time_constant;
}

/// Largest thrust of one rotor, kf w_max^2 (N).
template <class Scalar>
Scalar max_rotor_force(const RotorParams<Scalar>& r) {
  const Scalar speed_max = max_rotor_speed(r);
  return r.thrust_coeff * speed_max * speed_max;
}

/// Names the first invalid DC-motor constant of eq. (14), or nullptr.
template <class Scalar>
const char* validate_dc_motor(const RotorParams<Scalar>& r) {
  // motor friction, eq. (14): a finite steady speed needs beta1 or beta2
  if (!ranges::friction_const.contains(r.friction_const)) return "rotor.friction_const must be in [0, 1e9] rad/s^2";
  if (!ranges::friction_lin.contains(r.friction_lin)) return "rotor.friction_lin must be in [0, 1e9] 1/s";
  if (!ranges::friction_quad.contains(r.friction_quad)) return "rotor.friction_quad must be in [0, 1e9] 1/rad";
  if (!(r.friction_lin > Scalar(0) || r.friction_quad > Scalar(0))) {
    return "rotor.friction_lin and rotor.friction_quad cannot both be 0 (no finite steady speed)";
  }
  // drive
  if (!(ranges::motor_gain.contains(r.motor_gain) && r.motor_gain > Scalar(0))) {
    return "rotor.motor_gain must be in (0, 1e9] rad/s^2/V";
  }
  if (!(ranges::voltage_max.contains(r.voltage_max) && r.voltage_max > Scalar(0))) {
    return "rotor.voltage_max must be in (0, 1e9] V";
  }
  if (!(r.motor_gain * r.voltage_max > r.friction_const)) {
    return "rotor.voltage_max too low: the motor cannot overcome friction_const (b V_max <= beta0)";
  }
  return nullptr;
}

/// Names the first invalid first-order (or ideal) motor constant, or nullptr.
template <class Scalar>
const char* validate_speed_range(const RotorParams<Scalar>& r, bool with_time_constant) {
  if (with_time_constant && !(ranges::time_constant.contains(r.time_constant) && r.time_constant > Scalar(0))) {
    return "rotor.time_constant must be in (0, 10] s";
  }
  if (!(ranges::speed_max.contains(r.speed_max) && r.speed_max > Scalar(0)))
    return "rotor.speed_max must be in (0, 1e6] rad/s";
  if (!ranges::speed_min.contains(r.speed_min)) return "rotor.speed_min must be in [0, 1e6] rad/s";
  if (!(r.speed_min < r.speed_max)) return "rotor.speed_min must be below rotor.speed_max";
  return nullptr;
}

/// Names the first non-physical parameter, or returns nullptr when all are valid.
/// The strings are static: usable in firmware for a log line.
template <class Scalar>
const char* validate(const RotorParams<Scalar>& r) {
  // propeller
  if (!ranges::thrust_coeff.contains(r.thrust_coeff)) return "rotor.thrust_coeff must be in (0, 1e9] N s^2";
  if (!ranges::drag_coeff.contains(r.drag_coeff)) return "rotor.drag_coeff must be in (0, 1e9] N m s^2";
  if (!ranges::rotor_inertia.contains(r.rotor_inertia)) return "rotor.rotor_inertia must be in [0, 1e9] kg m^2";
  if (!ranges::thrust_curve.contains(r.thrust_curve)) return "rotor.thrust_curve must be in [0, 1]";
  if (!ranges::rotor_drag_coeff.contains(r.rotor_drag_coeff))
    return "rotor.rotor_drag_coeff must be in [0, 1e3] N s^2/m";
  if (!ranges::inflow_coeff.contains(r.inflow_coeff)) return "rotor.inflow_coeff must be in [0, 1e3] N s^2/m";
  switch (r.model) {
    case RotorModel::dc_motor: return validate_dc_motor(r);
    case RotorModel::first_order: return validate_speed_range(r, true);
    case RotorModel::ideal: return validate_speed_range(r, false);
  }
  return "rotor.model is not one of ideal, dc_motor, first_order";
}

}  // namespace quadsmc
