// quadsmc: the reference the controller tracks: x, y, z and yaw with their derivatives.
#pragma once

#include "quadsmc/core/types.hpp"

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
    return {position.template cast<Other>(), velocity.template cast<Other>(), acceleration.template cast<Other>(),
            Other(yaw), Other(yaw_rate), Other(yaw_accel)};
  }
};

}  // namespace quadsmc
