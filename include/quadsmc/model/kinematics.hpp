// quadsmc: Euler-angle kinematics (ZYX), eq. (3): body rates from Euler rates and back, the
// rotation matrix, the gyroscopic term. eta = (psi, theta, phi).
#pragma once

#include <cmath>

#include "quadsmc/core/trig.hpp"
#include "quadsmc/core/types.hpp"

namespace quadsmc {

/// Sines and cosines of pitch and roll, computed once per evaluation.
template <class Scalar>
struct AttitudeTrig {
  Scalar s_theta, c_theta, s_phi, c_phi;
  static QUADSMC_ALWAYS_INLINE AttitudeTrig from(Scalar theta, Scalar phi) {
    SinCos<Scalar> t, p;
    detail::sin_cos_pair(theta, phi, t, p);
    return {t.sin, t.cos, p.sin, p.cos};
  }
};

/// T(eta) of eq. (3): body rates w = T etadot.
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix(const AttitudeTrig<Scalar>& a) {
  Matrix3<Scalar> t;
  t << -a.s_theta, Scalar(0), Scalar(1), a.c_theta * a.s_phi, a.c_phi, Scalar(0), a.c_theta * a.c_phi, -a.s_phi,
      Scalar(0);
  return t;
}

/// w = T(eta) etadot, written out.
template <class Scalar>
Vector3<Scalar> body_rates(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& eta_dot) {
  const Scalar psi_dot = eta_dot[0], theta_dot = eta_dot[1], phi_dot = eta_dot[2];
  return {phi_dot - a.s_theta * psi_dot, a.c_phi * theta_dot + a.c_theta * a.s_phi * psi_dot,
          -a.s_phi * theta_dot + a.c_theta * a.c_phi * psi_dot};
}

/// Tdot(eta, etadot) etadot: the term of wdot = T etadd + Tdot etadot.
template <class Scalar>
Vector3<Scalar> euler_rate_matrix_dot_times(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& eta_dot) {
  const Scalar psi_dot = eta_dot[0], theta_dot = eta_dot[1], phi_dot = eta_dot[2];
  return {-a.c_theta * theta_dot * psi_dot,
          -a.s_phi * phi_dot * theta_dot + (a.c_theta * a.c_phi * phi_dot - a.s_theta * a.s_phi * theta_dot) * psi_dot,
          -a.c_phi * phi_dot * theta_dot - (a.c_theta * a.s_phi * phi_dot + a.s_theta * a.c_phi * theta_dot) * psi_dot};
}

/// Solves T(eta) v = w for v (eta-rate coordinates of a body vector). Singular at
/// cos(theta) = 0, the gimbal lock of the Euler-angle model; the caller guards it.
template <class Scalar>
Vector3<Scalar> solve_euler_rate_matrix(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& w) {
  const Scalar yaw_part = (a.s_phi * w[1] + a.c_phi * w[2]) / a.c_theta;
  return {yaw_part, a.c_phi * w[1] - a.s_phi * w[2], w[0] + a.s_theta * yaw_part};
}

/// Gyroscopic term w x (I w) for a diagonal inertia (the same sums as Eigen's cross()).
template <class Scalar>
Vector3<Scalar> gyroscopic_term(const Vector3<Scalar>& w, const Vector3<Scalar>& inertia) {
  const Scalar iw0 = inertia[0] * w[0], iw1 = inertia[1] * w[1], iw2 = inertia[2] * w[2];
  return {w[1] * iw2 - w[2] * iw1, w[2] * iw0 - w[0] * iw2, w[0] * iw1 - w[1] * iw0};
}

/// R = Rz(psi) Ry(theta) Rx(phi): body to inertial (docs/model.md, "Translational dynamics").
template <class Scalar>
Matrix3<Scalar> rotation_matrix(Scalar psi, const AttitudeTrig<Scalar>& a) {
  const SinCos<Scalar> yaw = sin_cos(psi);
  const Scalar s_psi = yaw.sin, c_psi = yaw.cos;
  Matrix3<Scalar> r;
  r << c_psi * a.c_theta, c_psi * a.s_theta * a.s_phi - s_psi * a.c_phi, c_psi * a.s_theta * a.c_phi + s_psi * a.s_phi,
      s_psi * a.c_theta, s_psi * a.s_theta * a.s_phi + c_psi * a.c_phi, s_psi * a.s_theta * a.c_phi - c_psi * a.s_phi,
      -a.s_theta, a.c_theta * a.s_phi, a.c_theta * a.c_phi;
  return r;
}

/// R v, each row's sum in the written order (r0 v0 + r1 v1) + r2 v2: the same bits whatever
/// Eigen's vectorisation does with a product, and on the simulator's lanes of flights.
template <class Scalar>
Vector3<Scalar> rotate(const Matrix3<Scalar>& r, const Vector3<Scalar>& v) {
  return {(r(0, 0) * v[0] + r(0, 1) * v[1]) + r(0, 2) * v[2], (r(1, 0) * v[0] + r(1, 1) * v[1]) + r(1, 2) * v[2],
          (r(2, 0) * v[0] + r(2, 1) * v[1]) + r(2, 2) * v[2]};
}

/// R^T v, in the same written order.
template <class Scalar>
Vector3<Scalar> rotate_transposed(const Matrix3<Scalar>& r, const Vector3<Scalar>& v) {
  return {(r(0, 0) * v[0] + r(1, 0) * v[1]) + r(2, 0) * v[2], (r(0, 1) * v[0] + r(1, 1) * v[1]) + r(2, 1) * v[2],
          (r(0, 2) * v[0] + r(1, 2) * v[1]) + r(2, 2) * v[2]};
}

}  // namespace quadsmc
