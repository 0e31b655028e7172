// quadsmc: the two plants, as pure derivative functions of the body state (eq. (22)).
//  - paper model: eq. (1) translation verbatim, rotation J(eta) etadd + C etadot = T^T tau_b;
//  - rigid-body model: thrust u R e3 with yaw (ZYX), Newton-Euler rotation, gyroscopic
//    term of the rotors, optional friction and drag, external force and torque.
// Simulator side (the controller does not include it), but allocation-free as well.
#pragma once

#include <cmath>

#include <Eigen/LU>  // inverse() of the fixed 3x3 J

#include "quadsmc/kinematics.hpp"
#include "quadsmc/params.hpp"
#include "quadsmc/state.hpp"

namespace quadsmc {

/// Inputs to the body dynamics besides thrust and torque (rigid-body model only).
template <class Scalar>
struct BodyDisturbance {
  Vector3<Scalar> force = Vector3<Scalar>::Zero();   ///< external force, inertial frame (N): wind, push
  Vector3<Scalar> torque = Vector3<Scalar>::Zero();  ///< external torque, body frame (N m)
  Scalar rotor_momentum_speed = Scalar(0);           ///< Omega_r = -w1 + w2 - w3 + w4 (rad/s), gyroscopic term
  bool aerodynamic_friction = true;                  ///< apply Kfa and Kft of VehicleParams
};

/// Reciprocals of the vehicle's mass and inertia, worked out once for a hot loop (the model
/// functions that take only VehicleParams compute them on each call).
template <class Scalar>
struct BodyConstants {
  Scalar inv_mass;              ///< 1/m (1/kg)
  Vector3<Scalar> inv_inertia;  ///< 1/Ixx, 1/Iyy, 1/Izz (1/(kg m^2))
  static BodyConstants from(const VehicleParams<Scalar>& p) {
    return {Scalar(1) / p.mass, p.inertia.cwiseInverse()};
  }
};

namespace detail {
// The body part of a derivative. `s` is a BodyState or a PlantState (the body indices are the
// same), so the plant reads its state in place, without a copy of the body part.
template <class State, class Scalar>
inline QUADSMC_ALWAYS_INLINE void write_body_derivative(BodyState<Scalar>& d, const State& s,
                                                        const Vector3<Scalar>& accel, const Vector3<Scalar>& eta_ddot) {
  d[StateIndex::x] = s[StateIndex::x_dot];
  d[StateIndex::y] = s[StateIndex::y_dot];
  d[StateIndex::z] = s[StateIndex::z_dot];
  d[StateIndex::psi] = s[StateIndex::psi_dot];
  d[StateIndex::theta] = s[StateIndex::theta_dot];
  d[StateIndex::phi] = s[StateIndex::phi_dot];
  d[StateIndex::x_dot] = accel[0];
  d[StateIndex::y_dot] = accel[1];
  d[StateIndex::z_dot] = accel[2];
  d[StateIndex::psi_dot] = eta_ddot[0];
  d[StateIndex::theta_dot] = eta_ddot[1];
  d[StateIndex::phi_dot] = eta_ddot[2];
}
}  // namespace detail

/// Translational acceleration of the paper model, eq. (1):
/// m xdd = -u s_theta, m ydd = u c_theta s_phi, m zdd = u c_theta c_phi - m g.
template <class Scalar>
Vector3<Scalar> paper_translational_acceleration(const VehicleParams<Scalar>& p, const BodyConstants<Scalar>& k,
                                                 const AttitudeTrig<Scalar>& a, Scalar thrust) {
  const Scalar u_over_m = thrust * k.inv_mass;
  return {-u_over_m * a.s_theta, u_over_m * a.c_theta * a.s_phi, u_over_m * a.c_theta * a.c_phi - p.gravity};
}
template <class Scalar>
Vector3<Scalar> paper_translational_acceleration(const VehicleParams<Scalar>& p, const AttitudeTrig<Scalar>& a,
                                                 Scalar thrust) {
  return paper_translational_acceleration(p, BodyConstants<Scalar>::from(p), a, thrust);
}

/// Euler-Lagrange rotation (MODEL.md): etadd = J^-1 (T^T tau_b - C etadot), with J = T^T I T
/// and C from the Christoffel symbols of J. Singular at cos(theta) = 0.
template <class Scalar>
Vector3<Scalar> euler_lagrange_angular_acceleration(const VehicleParams<Scalar>& p, const AttitudeTrig<Scalar>& a,
                                                    const Vector3<Scalar>& eta_dot, const Vector3<Scalar>& torque) {
  const Matrix3<Scalar> t = euler_rate_matrix(a);
  const Matrix3<Scalar> j = euler_inertia(a, p.inertia);
  const Matrix3<Scalar> c = coriolis_matrix(a, p.inertia, eta_dot);
  const Vector3<Scalar> rhs = t.transpose() * torque - c * eta_dot;
  return j.inverse() * rhs;  // fixed 3x3: closed-form cofactor inverse, no allocation
}

/// Newton-Euler rotation: I wdot = tau_b - w x I w + tau_extra, then
/// etadd = T^-1 (wdot - Tdot etadot). Equal to the Euler-Lagrange form (MODEL.md).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Vector3<Scalar> newton_euler_angular_acceleration(const VehicleParams<Scalar>& p,
                                                                               const BodyConstants<Scalar>& k,
                                                                               const AttitudeTrig<Scalar>& a,
                                                                               const Vector3<Scalar>& eta_dot,
                                                                               const Vector3<Scalar>& torque) {
  const Vector3<Scalar> w = body_rates(a, eta_dot);
  const Vector3<Scalar> gyro = gyroscopic_term(w, p.inertia);
  const Vector3<Scalar> tdot = euler_rate_matrix_dot_times(a, eta_dot);
  // element by element (see gyroscopic_term): wdot - Tdot etadot
  const Vector3<Scalar> rhs((torque[0] - gyro[0]) * k.inv_inertia[0] - tdot[0],
                            (torque[1] - gyro[1]) * k.inv_inertia[1] - tdot[1],
                            (torque[2] - gyro[2]) * k.inv_inertia[2] - tdot[2]);
  return solve_euler_rate_matrix(a, rhs);
}
template <class Scalar>
Vector3<Scalar> newton_euler_angular_acceleration(const VehicleParams<Scalar>& p, const AttitudeTrig<Scalar>& a,
                                                  const Vector3<Scalar>& eta_dot, const Vector3<Scalar>& torque) {
  return newton_euler_angular_acceleration(p, BodyConstants<Scalar>::from(p), a, eta_dot, torque);
}

namespace detail {
template <class State, class Scalar>
inline QUADSMC_ALWAYS_INLINE void paper_model_derivative(BodyState<Scalar>& d, const VehicleParams<Scalar>& p,
                                                         const BodyConstants<Scalar>& k, const State& s, Scalar thrust,
                                                         const Vector3<Scalar>& torque) {
  const AttitudeTrig<Scalar> a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
  write_body_derivative(d, s, paper_translational_acceleration(p, k, a, thrust),
                        newton_euler_angular_acceleration(p, k, a, euler_rates(s), torque));
}
}  // namespace detail
/// Paper model: d/dt of the body state for thrust u (N) and body torque tau_b (N m).
/// The rotation J(eta) etadd + C etadot = T^T tau_b is evaluated in its Newton-Euler form
/// (MODEL.md: identical; tests hold euler_lagrange_angular_acceleration to it at 1e-10),
/// which needs no 3x3 inverse and no Christoffel sums.
template <class Scalar>
BodyState<Scalar> paper_model_derivative(const VehicleParams<Scalar>& p, const BodyConstants<Scalar>& k,
                                         const BodyState<Scalar>& s, Scalar thrust, const Vector3<Scalar>& torque) {
  BodyState<Scalar> d;
  detail::paper_model_derivative(d, p, k, s, thrust, torque);
  return d;
}
template <class Scalar>
BodyState<Scalar> paper_model_derivative(const VehicleParams<Scalar>& p, const BodyState<Scalar>& s,
                                         Scalar thrust, const Vector3<Scalar>& torque) {
  return paper_model_derivative(p, BodyConstants<Scalar>::from(p), s, thrust, torque);
}

namespace detail {
template <class State, class Scalar>
void rigid_body_derivative(BodyState<Scalar>& d, const VehicleParams<Scalar>& p, const BodyConstants<Scalar>& k,
                           const State& s, Scalar thrust, const Vector3<Scalar>& torque,
                           const BodyDisturbance<Scalar>& extra) {
  using std::abs;
  const AttitudeTrig<Scalar> a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
  const SinCos<Scalar> yaw = sin_cos(s[StateIndex::psi]);
  const Scalar s_psi = yaw.sin, c_psi = yaw.cos;
  // R e3 = [cpsi stheta cphi + spsi sphi, spsi stheta cphi - cpsi sphi, ctheta cphi]
  const Vector3<Scalar> thrust_axis(c_psi * a.s_theta * a.c_phi + s_psi * a.s_phi,
                                    s_psi * a.s_theta * a.c_phi - c_psi * a.s_phi, a.c_theta * a.c_phi);
  Vector3<Scalar> force = thrust * thrust_axis + extra.force;
  force[2] -= p.mass * p.gravity;
  const Vector3<Scalar> eta_dot = euler_rates(s);
  const Vector3<Scalar> w = body_rates(a, eta_dot);
  Vector3<Scalar> body_torque = torque + extra.torque;
  // gyroscopic: -w x (Jr Omega_r e3) = -Jr Omega_r (q, -p, 0)
  const Scalar gyro = p.rotor.rotor_inertia * extra.rotor_momentum_speed;
  body_torque[0] -= gyro * w[1];
  body_torque[1] += gyro * w[0];
  if (extra.aerodynamic_friction) {
    force -= p.translational_drag.cwiseProduct(velocity(s));
    for (int i = 0; i < 3; ++i) body_torque[i] -= p.rotational_friction[i] * w[i] * abs(w[i]);
  }
  write_body_derivative(d, s, Vector3<Scalar>(force * k.inv_mass),
                        newton_euler_angular_acceleration(p, k, a, eta_dot, body_torque));
}
}  // namespace detail
/// Rigid-body model (MODEL.md): m a = u R e3 - m g e3 - Kft v + F_ext, and
/// I wdot = tau_b - w x I w - Jr Omega_r (w x e3) - Kfa w|w| + tau_ext.
template <class Scalar>
BodyState<Scalar> rigid_body_derivative(const VehicleParams<Scalar>& p, const BodyConstants<Scalar>& k,
                                        const BodyState<Scalar>& s, Scalar thrust, const Vector3<Scalar>& torque,
                                        const BodyDisturbance<Scalar>& extra) {
  BodyState<Scalar> d;
  detail::rigid_body_derivative(d, p, k, s, thrust, torque, extra);
  return d;
}
template <class Scalar>
BodyState<Scalar> rigid_body_derivative(const VehicleParams<Scalar>& p, const BodyState<Scalar>& s, Scalar thrust,
                                        const Vector3<Scalar>& torque, const BodyDisturbance<Scalar>& extra) {
  return rigid_body_derivative(p, BodyConstants<Scalar>::from(p), s, thrust, torque, extra);
}

}  // namespace quadsmc
