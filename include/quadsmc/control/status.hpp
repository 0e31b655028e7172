// quadsmc: what one controller update returns: the commands, the quantities behind them, and
// the status bits that say which guard or limit acted.
#pragma once

#include <cstdint>

#include "quadsmc/core/types.hpp"

namespace quadsmc {

/// Status bits of one update. 0 means the laws ran as written.
enum ControlStatus : std::uint32_t {
  status_ok = 0,
  status_config_invalid = 1u << 0,          ///< the configuration or vehicle failed validate(): safe output
  status_state_nonfinite = 1u << 1,         ///< NaN or infinity in the state: safe output
  status_setpoint_nonfinite = 1u << 2,      ///< NaN or infinity in the setpoint: last valid setpoint held
  status_dt_invalid = 1u << 3,              ///< dt not in (0, max_dt]: command filter frozen
  status_tilt_limited = 1u << 4,            ///< desired tilt clamped to max_tilt
  status_vertical_accel_limited = 1u << 5,  ///< U_z raised to min_vertical_accel (commanded free fall)
  status_thrust_tilt_limited = 1u << 6,     ///< cos(theta)cos(phi) < min_thrust_cosine: thrust ramped down
  status_attitude_singular = 1u << 7,       ///< |cos(theta)| tiny: the Euler-angle model's gimbal lock
  status_thrust_saturated = 1u << 8,        ///< mixer changed the collective thrust
  status_roll_pitch_saturated = 1u << 9,    ///< mixer reduced roll/pitch torque
  status_yaw_saturated = 1u << 10,          ///< mixer reduced yaw torque
  status_rotor_feedback_invalid =
      1u << 11,  ///< measured rotor speeds not finite or beyond 2 w_max: feed-forward voltages used
  status_internal_nonfinite = 1u << 12,     ///< a law overflowed: safe output
  status_state_out_of_range = 1u << 13,     ///< finite state beyond the plausibility limits: safe output
  status_setpoint_out_of_range = 1u << 14,  ///< finite setpoint beyond the limits: last valid one held
  status_tracking_lost = 1u << 15,  ///< |position error| > limits.max_tracking_error or tilt > limits.max_tracking_tilt
};

/// Status bits after which the output is the safe fallback rather than the laws' result.
constexpr std::uint32_t status_fallback_mask =
    status_config_invalid | status_state_nonfinite | status_internal_nonfinite | status_state_out_of_range;

/// Status bits of the mixer's saturation.
constexpr std::uint32_t status_mixer_saturated_mask =
    status_thrust_saturated | status_roll_pitch_saturated | status_yaw_saturated;

template <class Scalar>
struct ControlOutput {
  Scalar thrust = Scalar(0);                                 ///< u the rotor speeds below produce (N)
  Vector3<Scalar> torque = Vector3<Scalar>::Zero();          ///< tau_b they produce, body frame (N m)
  Scalar thrust_request = Scalar(0);                         ///< u asked by the laws, before the mixer (N)
  Vector3<Scalar> torque_request = Vector3<Scalar>::Zero();  ///< tau_b asked, before the mixer (N m)
  Vector4<Scalar> rotor_speed = Vector4<Scalar>::Zero();     ///< commanded w_i (rad/s)
  Vector4<Scalar> voltage = Vector4<Scalar>::Zero();  ///< commanded V_i in [0, V_max] (V); 0 without a DC-motor model
  Vector4<Scalar> motor_command =
      Vector4<Scalar>::Zero();  ///< normalised command u_i in [0, 1]: rotor.thrust_curve of F_i / F_max
  Vector6<Scalar> surface = Vector6<Scalar>::Zero();                ///< S_x, S_y, S_z, S_psi, S_theta, S_phi
  Vector3<Scalar> accel_command = Vector3<Scalar>::Zero();          ///< (u_x, u_y, U_z) of eq. (25) (m/s^2)
  Vector3<Scalar> angular_accel_command = Vector3<Scalar>::Zero();  ///< tau~ = (psidd, thetadd, phidd) (rad/s^2)
  Scalar theta_ref = Scalar(0);                                     ///< desired pitch used by the attitude law (rad)
  Scalar phi_ref = Scalar(0);                                       ///< desired roll used by the attitude law (rad)
  std::uint32_t status = status_ok;                                 ///< ControlStatus bits

  bool is_fallback() const { return (status & status_fallback_mask) != 0; }

  /// Back to the default values, in place.
  void clear() {
    thrust = thrust_request = theta_ref = phi_ref = Scalar(0);
    torque.setZero();
    torque_request.setZero();
    rotor_speed.setZero();
    voltage.setZero();
    motor_command.setZero();
    surface.setZero();
    accel_command.setZero();
    angular_accel_command.setZero();
    status = status_ok;
  }
};

}  // namespace quadsmc
