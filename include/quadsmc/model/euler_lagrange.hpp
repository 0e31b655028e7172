// quadsmc: the Euler-Lagrange form of the rotation, eqs. (4)-(8) as corrected in docs/model.md:
// J(eta) etadd + C(eta, etadot) etadot = T^T tau_b. The models evaluate the equal Newton-Euler
// form (model/rigid_body.hpp); this one is what the tests hold it to.
#pragma once

#include <Eigen/LU>  // inverse() of the fixed 3x3 J

#include "quadsmc/model/kinematics.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// dT/dtheta and dT/dphi (dT/dpsi = 0).
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix_dtheta(const AttitudeTrig<Scalar>& a) {
  Matrix3<Scalar> d;
  d << -a.c_theta, Scalar(0), Scalar(0), -a.s_theta * a.s_phi, Scalar(0), Scalar(0), -a.s_theta * a.c_phi, Scalar(0),
      Scalar(0);
  return d;
}
template <class Scalar>
Matrix3<Scalar> euler_rate_matrix_dphi(const AttitudeTrig<Scalar>& a) {
  Matrix3<Scalar> d;
  d << Scalar(0), Scalar(0), Scalar(0), a.c_theta * a.c_phi, -a.s_phi, Scalar(0), -a.c_theta * a.s_phi, -a.c_phi,
      Scalar(0);
  return d;
}

/// J(eta) = T^T I T (docs/model.md: the transpose is missing in the paper's print).
template <class Scalar>
Matrix3<Scalar> euler_inertia(const AttitudeTrig<Scalar>& a, const Vector3<Scalar>& inertia) {
  const Matrix3<Scalar> t = euler_rate_matrix(a);
  return t.transpose() * inertia.asDiagonal() * t;
}

/// C(eta, etadot) from the Christoffel symbols of J (docs/model.md, erratum to eq. (8)):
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

/// Euler-Lagrange rotation (docs/model.md): etadd = J^-1 (T^T tau_b - C etadot). Singular at cos(theta) = 0.
template <class Scalar>
Vector3<Scalar> euler_lagrange_angular_acceleration(const VehicleParams<Scalar>& p, const AttitudeTrig<Scalar>& a,
                                                    const Vector3<Scalar>& eta_dot, const Vector3<Scalar>& torque) {
  const Matrix3<Scalar> t = euler_rate_matrix(a);
  const Matrix3<Scalar> j = euler_inertia(a, p.inertia);
  const Matrix3<Scalar> c = coriolis_matrix(a, p.inertia, eta_dot);
  const Vector3<Scalar> rhs = t.transpose() * torque - c * eta_dot;
  return j.inverse() * rhs;  // fixed 3x3: closed-form cofactor inverse, no allocation
}

}  // namespace quadsmc
