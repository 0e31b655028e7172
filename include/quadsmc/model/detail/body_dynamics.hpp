// quadsmc: what both body models share: the Newton-Euler rotation, the reciprocals of mass and
// inertia worked out once per plant, and the layout of a body-state derivative.
#pragma once

#include "quadsmc/model/kinematics.hpp"
#include "quadsmc/model/state.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc::detail {

/// 1/m and 1/I of a vehicle, and its rotor geometry. The plant uses them at every RK4 stage; the
/// models' public functions work them out per call (the same bits).
template <class Scalar>
struct BodyConstants {
  Scalar inv_mass;              ///< 1/m (1/kg)
  Vector3<Scalar> inv_inertia;  ///< 1/Ixx, 1/Iyy, 1/Izz (1/(kg m^2))
  RotorGeometry<Scalar> rotors;
  static BodyConstants from(const VehicleParams<Scalar>& p) {
    return {Scalar(1) / p.mass, p.inertia.cwiseInverse(),
            RotorGeometry<Scalar>::from(p.airframe, p.arm_length, p.rotor)};
  }
};

/// Newton-Euler rotation (docs/model.md): I wdot = tau_b - w x I w, etadd = T^-1 (wdot - Tdot etadot).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Vector3<Scalar> newton_euler_angular_acceleration(const VehicleParams<Scalar>& p,
                                                                               const BodyConstants<Scalar>& k,
                                                                               const AttitudeTrig<Scalar>& a,
                                                                               const Vector3<Scalar>& eta_dot,
                                                                               const Vector3<Scalar>& torque) {
  const Vector3<Scalar> w = body_rates(a, eta_dot);
  const Vector3<Scalar> gyro = gyroscopic_term(w, p.inertia);
  const Vector3<Scalar> tdot = euler_rate_matrix_dot_times(a, eta_dot);
  const Vector3<Scalar> rhs((torque[0] - gyro[0]) * k.inv_inertia[0] - tdot[0],
                            (torque[1] - gyro[1]) * k.inv_inertia[1] - tdot[1],
                            (torque[2] - gyro[2]) * k.inv_inertia[2] - tdot[2]);
  return solve_euler_rate_matrix(a, rhs);
}

/// d/dt of the body state in the order of eq. (22). `s` is a BodyState or a PlantState (the
/// body indices are the same), read in place.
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

}  // namespace quadsmc::detail

namespace quadsmc {

/// Newton-Euler rotation of both models (docs/model.md): I wdot = tau_b - w x I w, then
/// etadd = T^-1 (wdot - Tdot etadot). Equal to the Euler-Lagrange form.
template <class Scalar>
Vector3<Scalar> newton_euler_angular_acceleration(const VehicleParams<Scalar>& p, const AttitudeTrig<Scalar>& a,
                                                  const Vector3<Scalar>& eta_dot, const Vector3<Scalar>& torque) {
  return detail::newton_euler_angular_acceleration(p, detail::BodyConstants<Scalar>::from(p), a, eta_dot, torque);
}

}  // namespace quadsmc
