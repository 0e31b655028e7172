// quadsmc: the state vector of eq. (22) and named access to it.
#pragma once

#include "quadsmc/core/types.hpp"

namespace quadsmc {

/// Index of each entry of the body state, in the order of eq. (22):
/// X = [x, xdot, y, ydot, z, zdot, psi, psidot, theta, thetadot, phi, phidot].
/// Positions in m and m/s (inertial frame, z up); angles in rad, ZYX (yaw, pitch, roll).
struct StateIndex {
  enum : int {
    x = 0,
    x_dot,
    y,
    y_dot,
    z,
    z_dot,
    psi,
    psi_dot,
    theta,
    theta_dot,
    phi,
    phi_dot,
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

namespace detail {
// The three entries first, first + 2, first + 4: eq. (22) interleaves each value with its rate.
template <class Derived>
Vector3<typename Derived::Scalar> every_other(const Eigen::MatrixBase<Derived>& s, int first) {
  return {s[first], s[first + 2], s[first + 4]};
}
}  // namespace detail

/// (x, y, z), (xdot, ydot, zdot), eta = (psi, theta, phi) and etadot of a body or plant state.
template <class D>
using Vector3Of = Vector3<typename D::Scalar>;
template <class D>
Vector3Of<D> position(const Eigen::MatrixBase<D>& s) {
  return detail::every_other(s, StateIndex::x);
}
template <class D>
Vector3Of<D> velocity(const Eigen::MatrixBase<D>& s) {
  return detail::every_other(s, StateIndex::x_dot);
}
template <class D>
Vector3Of<D> euler_angles(const Eigen::MatrixBase<D>& s) {
  return detail::every_other(s, StateIndex::psi);
}
template <class D>
Vector3Of<D> euler_rates(const Eigen::MatrixBase<D>& s) {
  return detail::every_other(s, StateIndex::psi_dot);
}

/// Builds a body state from position, velocity, eta = (psi, theta, phi) and etadot.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE BodyState<Scalar> make_body_state(const Vector3<Scalar>& p, const Vector3<Scalar>& v,
                                                               const Vector3<Scalar>& eta,
                                                               const Vector3<Scalar>& eta_dot) {
  BodyState<Scalar> s;
  s << p[0], v[0], p[1], v[1], p[2], v[2], eta[0], eta_dot[0], eta[1], eta_dot[1], eta[2], eta_dot[2];
  return s;
}

}  // namespace quadsmc
