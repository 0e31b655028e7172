// quadsmc: the rigid-body model (docs/model.md): m a = u R e3 - m g e3 - Kft (v - v_wind) + F_ext, and
// I wdot = tau_b - w x I w - Jr Omega_r (w x e3) - Kfa w|w| + tau_ext, with R = Rz Ry Rx (ZYX).
// The plant adds the rotors' in-plane drag R F_H (rotor_aerodynamics.hpp) to F_ext.
#pragma once

#include <cmath>

#include "quadsmc/model/detail/body_dynamics.hpp"

namespace quadsmc {

/// Inputs to the rigid body besides thrust and torque.
template <class Scalar>
struct BodyDisturbance {
  Vector3<Scalar> force = Vector3<Scalar>::Zero();   ///< external force, inertial frame (N): wind, push
  Vector3<Scalar> torque = Vector3<Scalar>::Zero();  ///< external torque, body frame (N m)
  Scalar rotor_momentum_speed = Scalar(0);           ///< Omega_r = sum s_i w_i (rad/s), gyroscopic term
  bool aerodynamic_friction = true;                  ///< apply Kfa and Kft of VehicleParams
  Vector3<Scalar> wind_velocity =
      Vector3<Scalar>::Zero();  ///< air velocity, inertial frame (m/s): Kft acts on v - v_wind
};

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
  const Scalar thrust_axis[3] = {c_psi * a.s_theta * a.c_phi + s_psi * a.s_phi,
                                 s_psi * a.s_theta * a.c_phi - c_psi * a.s_phi, a.c_theta * a.c_phi};
  // element by element: a vector op here loads pairs of values just stored one by one, a
  // store-forwarding stall (docs/performance.md)
  Scalar force[3];
  for (int i = 0; i < 3; ++i) force[i] = thrust * thrust_axis[i] + extra.force[i];
  force[2] -= p.mass * p.gravity;
  const Vector3<Scalar> eta_dot = euler_rates(s);
  const Vector3<Scalar> w = body_rates(a, eta_dot);
  Vector3<Scalar> body_torque;
  for (int i = 0; i < 3; ++i) body_torque[i] = torque[i] + extra.torque[i];
  // gyroscopic: -w x (Jr Omega_r e3) = -Jr Omega_r (q, -p, 0)
  const Scalar gyro = p.rotor.rotor_inertia * extra.rotor_momentum_speed;
  body_torque[0] -= gyro * w[1];
  body_torque[1] += gyro * w[0];
  if (extra.aerodynamic_friction) {
    for (int i = 0; i < 3; ++i) {
      force[i] -= p.translational_drag[i] * (s[StateIndex::x_dot + 2 * i] - extra.wind_velocity[i]);
      body_torque[i] -= p.rotational_friction[i] * w[i] * abs(w[i]);
    }
  }
  write_body_derivative(d, s, Vector3<Scalar>(force[0] * k.inv_mass, force[1] * k.inv_mass, force[2] * k.inv_mass),
                        newton_euler_angular_acceleration(p, k, a, eta_dot, body_torque));
}
}  // namespace detail

/// d/dt of the body state for thrust u (N), body torque tau_b (N m) and the disturbances.
template <class Scalar>
BodyState<Scalar> rigid_body_derivative(const VehicleParams<Scalar>& p, const BodyState<Scalar>& s, Scalar thrust,
                                        const Vector3<Scalar>& torque, const BodyDisturbance<Scalar>& extra) {
  BodyState<Scalar> d;
  detail::rigid_body_derivative(d, p, detail::BodyConstants<Scalar>::from(p), s, thrust, torque, extra);
  return d;
}

}  // namespace quadsmc
