// quadsmc: the state vector of eq. (22) and named access to it.
#pragma once

#include "quadsmc/core/types.hpp"

namespace quadsmc {

/// Index of each entry of the body state, in the order of eq. (22):
/// X = [x, xdot, y, ydot, z, zdot, psi, psidot, theta, thetadot, phi, phidot].
/// Positions in m and m/s (inertial frame, z up); angles in rad, ZYX (yaw, pitch, roll).
struct StateIndex {
  enum : int {
    x = 0, x_dot, y, y_dot, z, z_dot,
    psi, psi_dot, theta, theta_dot, phi, phi_dot,
    body_size,
    /// Plant state = body state + the four rotor speeds (rad/s).
    rotor_speed_0 = body_size,
    plant_size = body_size + 4
  };
};

template <class Scalar>
using BodyState = Eigen::Matrix<Scalar, StateIndex::body_size, 1>;
template <class Scalar>
using PlantState = Eigen::Matrix<Scalar, StateIndex::plant_size, 1>;

template <class Derived>
Vector3<typename Derived::Scalar> position(const Eigen::MatrixBase<Derived>& s) {
  return {s[StateIndex::x], s[StateIndex::y], s[StateIndex::z]};
}
template <class Derived>
Vector3<typename Derived::Scalar> velocity(const Eigen::MatrixBase<Derived>& s) {
  return {s[StateIndex::x_dot], s[StateIndex::y_dot], s[StateIndex::z_dot]};
}
/// eta = (psi, theta, phi)
template <class Derived>
Vector3<typename Derived::Scalar> euler_angles(const Eigen::MatrixBase<Derived>& s) {
  return {s[StateIndex::psi], s[StateIndex::theta], s[StateIndex::phi]};
}
/// etadot = (psidot, thetadot, phidot)
template <class Derived>
Vector3<typename Derived::Scalar> euler_rates(const Eigen::MatrixBase<Derived>& s) {
  return {s[StateIndex::psi_dot], s[StateIndex::theta_dot], s[StateIndex::phi_dot]};
}

/// Builds a body state from position, velocity, eta = (psi, theta, phi) and etadot.
template <class Scalar>
BodyState<Scalar> make_body_state(const Vector3<Scalar>& p, const Vector3<Scalar>& v,
                                  const Vector3<Scalar>& eta, const Vector3<Scalar>& eta_dot) {
  BodyState<Scalar> s;
  s << p[0], v[0], p[1], v[1], p[2], v[2], eta[0], eta_dot[0], eta[1], eta_dot[1], eta[2], eta_dot[2];
  return s;
}

}  // namespace quadsmc
