// quadsmc: the paper's model, eq. (1): translation m xdd = -u s_theta, m ydd = u c_theta s_phi,
// m zdd = u c_theta c_phi - m g, and the rotation J(eta) etadd + C etadot = T^T tau_b, evaluated
// in its equal Newton-Euler form (docs/model.md; tests hold model/euler_lagrange.hpp to it at 1e-10).
#pragma once

#include "quadsmc/model/detail/body_dynamics.hpp"

namespace quadsmc {

namespace detail {
template <class Scalar>
Vector3<Scalar> paper_translational_acceleration(const VehicleParams<Scalar>& p, const BodyConstants<Scalar>& k,
                                                 const AttitudeTrig<Scalar>& a, Scalar thrust) {
  const Scalar u_over_m = thrust * k.inv_mass;
  return {-u_over_m * a.s_theta, u_over_m * a.c_theta * a.s_phi, u_over_m * a.c_theta * a.c_phi - p.gravity};
}

template <class State, class Scalar>
inline QUADSMC_ALWAYS_INLINE void paper_model_derivative(BodyState<Scalar>& d, const VehicleParams<Scalar>& p,
                                                         const BodyConstants<Scalar>& k, const State& s, Scalar thrust,
                                                         const Vector3<Scalar>& torque) {
  const AttitudeTrig<Scalar> a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
  write_body_derivative(d, s, paper_translational_acceleration(p, k, a, thrust),
                        newton_euler_angular_acceleration(p, k, a, euler_rates(s), torque));
}
}  // namespace detail

/// Translational acceleration of eq. (1) for thrust u (N).
template <class Scalar>
Vector3<Scalar> paper_translational_acceleration(const VehicleParams<Scalar>& p, const AttitudeTrig<Scalar>& a,
                                                 Scalar thrust) {
  return detail::paper_translational_acceleration(p, detail::BodyConstants<Scalar>::from(p), a, thrust);
}

/// d/dt of the body state for thrust u (N) and body torque tau_b (N m).
template <class Scalar>
BodyState<Scalar> paper_model_derivative(const VehicleParams<Scalar>& p, const BodyState<Scalar>& s, Scalar thrust,
                                         const Vector3<Scalar>& torque) {
  BodyState<Scalar> d;
  detail::paper_model_derivative(d, p, detail::BodyConstants<Scalar>::from(p), s, thrust, torque);
  return d;
}

}  // namespace quadsmc
