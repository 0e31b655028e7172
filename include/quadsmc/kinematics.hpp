// quadsmc: Euler-angle kinematics (ZYX), eq. (3), and the Euler-Lagrange terms J and C
// of eqs. (4)-(8) as corrected in MODEL.md. eta = (psi, theta, phi).
// Firmware-facing: fixed-size, no allocation.
#pragma once

#include <cmath>

#include "quadsmc/math.hpp"
#include "quadsmc/trig.hpp"

namespace quadsmc {

/// Sines and cosines of pitch and roll, computed once per evaluation.
template <class Scalar>
struct AttitudeTrig {
  Scalar s_theta, c_theta, s_phi, c_phi;
  static QUADSMC_ALWAYS_INLINE AttitudeTrig from(Scalar theta, Scalar phi) {
    SinCos<Scalar> t, p;
    sin_cos(theta, phi, t, p);
    return {t.sin, t.cos, p.sin, p.cos};
  }
};

/// T(eta) of eq. (3): body rates w = T etadot.
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix(const AttitudeTrig<Scalar>& a) {
  Matrix3<Scalar> t;
  t << -a.s_theta, Scalar(0), Scalar(1),
       a.c_theta * a.s_phi, a.c_phi, Scalar(0),
       a.c_theta * a.c_phi, -a.s_phi, Scalar(0);
  return t;
}

/// dT/dtheta and dT/dphi (dT/dpsi = 0).
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix_dtheta(const AttitudeTrig<Scalar>& a) {
  Matrix3<Scalar> d;
  d << -a.c_theta, Scalar(0), Scalar(0),
       -a.s_theta * a.s_phi, Scalar(0), Scalar(0),
       -a.s_theta * a.c_phi, Scalar(0), Scalar(0);
  return d;
}
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix_dphi(const AttitudeTrig<Scalar>& a) {
  Matrix3<Scalar> d;
  d << Scalar(0), Scalar(0), Scalar(0),
       a.c_theta * a.c_phi, -a.s_phi, Scalar(0),
       -a.c_theta * a.s_phi, -a.c_phi, Scalar(0);
  return d;
}

/// w = T(eta) etadot, written out.
template <class Scalar>
Vector3<Scalar> body_rates(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& eta_dot) {
  const Scalar psi_dot = eta_dot[0], theta_dot = eta_dot[1], phi_dot = eta_dot[2];
  return {phi_dot - a.s_theta * psi_dot,
          a.c_phi * theta_dot + a.c_theta * a.s_phi * psi_dot,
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

/// J(eta) = T^T I T (MODEL.md: the transpose is missing in the paper's print).
template <class Scalar>
Matrix3<Scalar> euler_inertia(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& inertia) {
  const Matrix3<Scalar> t = euler_rate_matrix(a);
  return t.transpose() * inertia.asDiagonal() * t;
}

/// C(eta, etadot) from the Christoffel symbols of J (MODEL.md, erratum to eq. (8)):
/// C_ij = sum_k 1/2 (dJ_ij/deta_k + dJ_ik/deta_j - dJ_jk/deta_i) etadot_k.
template <class Scalar>
Matrix3<Scalar> coriolis_matrix(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& inertia,
                                const Vector3<Scalar>& eta_dot) {
  const Matrix3<Scalar> t = euler_rate_matrix(a);
  const auto i_diag = inertia.asDiagonal();
  // dJ/deta_k = dT_k^T I T + T^T I dT_k; dJ/dpsi = 0.
  Matrix3<Scalar> dj[3];
  dj[0].setZero();
  const Matrix3<Scalar> dt_theta = euler_rate_matrix_dtheta(a);
  const Matrix3<Scalar> dt_phi = euler_rate_matrix_dphi(a);
  const Matrix3<Scalar> it = i_diag * t;
  dj[1] = dt_theta.transpose() * it + it.transpose() * dt_theta;
  dj[2] = dt_phi.transpose() * it + it.transpose() * dt_phi;
  Matrix3<Scalar> c = Matrix3<Scalar>::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Scalar sum = Scalar(0);
      for (int k = 0; k < 3; ++k) {
        sum += (dj[k](i, j) + dj[j](i, k) - dj[i](j, k)) * eta_dot[k];
      }
      c(i, j) = Scalar(0.5) * sum;
    }
  }
  return c;
}

/// Gyroscopic term w x (I w) for a diagonal inertia, element by element: on x86 the packed code
/// Eigen makes for 3-vectors loads pairs just stored as scalars, which stalls store forwarding
/// (the profile of the models showed it); the same sums as Eigen's cross().
template <class Scalar>
Vector3<Scalar> gyroscopic_term(const Vector3<Scalar>& w, const Vector3<Scalar>& inertia) {
  const Scalar iw0 = inertia[0] * w[0], iw1 = inertia[1] * w[1], iw2 = inertia[2] * w[2];
  return {w[1] * iw2 - w[2] * iw1, w[2] * iw0 - w[0] * iw2, w[0] * iw1 - w[1] * iw0};
}

/// R = Rz(psi) Ry(theta) Rx(phi): body to inertial (MODEL.md, rigid-body model).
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

}  // namespace quadsmc
