// quadsmc: the desired roll and pitch that produce the position laws' acceleration command.
#pragma once

#include <cstdint>

#include "quadsmc/core/math.hpp"
#include "quadsmc/core/trig.hpp"

namespace quadsmc {

/// How the desired roll and pitch are deduced from the position laws.
enum class AttitudeExtraction : std::uint8_t {
  paper_model,  ///< eqs. (33)-(34), corrected: for the paper model's eq. (1), yaw-free
  rigid_body,   ///< from u R e3 = m (u_x, u_y, U_z), with yaw: for the rigid-body model
};

/// Desired pitch theta_d and roll phi_d (rad).
template <class Scalar>
struct DesiredTilt {
  Scalar pitch, roll;
};

/// The tilt that points the thrust along accel = (u_x, u_y, U_z), clamped to +-max_tilt.
/// U_z > 0 (the controller floors it), so every quotient is finite.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE DesiredTilt<Scalar> desired_tilt(AttitudeExtraction extraction,
                                                              const Vector3<Scalar>& accel, Scalar yaw, Scalar cos_roll,
                                                              Scalar max_tilt) {
  Scalar pitch, roll;
  if (extraction == AttitudeExtraction::paper_model) {
    // eq. (33): phi_d = atan(u_y / U_z); eq. (34) corrected: theta_d = atan(-u_x cos(phi) / U_z)
    roll = detail::arctan_not_nan(accel[1] / accel[2]);
    pitch = detail::arctan_not_nan(-accel[0] * cos_roll / accel[2]);
  } else {
    // u R e3 = m a: in the yaw frame R e3 = (s_theta c_phi, -s_phi, c_theta c_phi) (docs/model.md)
    const SinCos<Scalar> heading = sin_cos(yaw);
    const Scalar forward = heading.cos * accel[0] + heading.sin * accel[1];
    const Scalar left = -heading.sin * accel[0] + heading.cos * accel[1];
    pitch = arctan(forward / accel[2]);
    // atan2(-left, r) with r > 0
    roll = arctan(-left / sqrt_nonnegative(forward * forward + accel[2] * accel[2]));
  }
  return {clamp_abs(pitch, max_tilt), clamp_abs(roll, max_tilt)};
}

}  // namespace quadsmc
