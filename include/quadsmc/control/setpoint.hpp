// quadsmc: the reference the controller tracks: x, y, z and yaw with their derivatives.
#pragma once

#include "quadsmc/core/math.hpp"
#include "quadsmc/core/types.hpp"
#include "quadsmc/model/estimator_state.hpp"

namespace quadsmc {

/// Reference for x, y, z and yaw, with the derivatives the laws use (inertial frame, z up).
template <class Scalar>
struct Setpoint {
  Vector3<Scalar> position = Vector3<Scalar>::Zero();      ///< (m)
  Vector3<Scalar> velocity = Vector3<Scalar>::Zero();      ///< (m/s)
  Vector3<Scalar> acceleration = Vector3<Scalar>::Zero();  ///< (m/s^2)
  Scalar yaw = Scalar(0);                                  ///< psi_d (rad), any number of turns
  Scalar yaw_rate = Scalar(0);                             ///< (rad/s)
  Scalar yaw_accel = Scalar(0);                            ///< (rad/s^2)

  template <class Other>
  Setpoint<Other> cast() const {
    return {position.template cast<Other>(),
            velocity.template cast<Other>(),
            acceleration.template cast<Other>(),
            Other(yaw),
            Other(yaw_rate),
            Other(yaw_accel)};
  }
};

/// A host's setpoint into quadsmc's ENU world, in place (docs/frames.md): in NED the vectors
/// are swapped and the yaw, from north clockwise, becomes the heading from east counter-clockwise.
template <class Scalar>
void setpoint_from_host(Setpoint<Scalar>& sp, FrameConvention c) {
  if (c != FrameConvention::ned_frd) return;
  sp.position = detail::swap_world(sp.position);
  sp.velocity = detail::swap_world(sp.velocity);
  sp.acceleration = detail::swap_world(sp.acceleration);
  sp.yaw = Scalar(0.5) * pi<Scalar>() - sp.yaw;
  sp.yaw_rate = -sp.yaw_rate;
  sp.yaw_accel = -sp.yaw_accel;
}

}  // namespace quadsmc
