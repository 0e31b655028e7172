// quadsmc: the airframe's geometry worked out rotor by rotor (docs/model.md, "Rotors and forces"):
// thrust and torques of the four rotors, eqs. (9)-(12) on any layout, and their angular momentum.
//
// A rotor i at hub (x_i, y_i) with spin s_i (+1 counter-clockwise from above) and force
// F_i = kf_i w_i^2 gives u = sum F_i, tau_x = sum y_i F_i, tau_y = -sum x_i F_i and, its drag
// torque opposing its spin, tau_z = -sum s_i kd_i w_i^2. The rotors' angular momentum is
// Jr sum s_i w_i along z_b. In the plus layout (rotor 1 on +x_b, 2 on +y_b, spins -1, +1, -1, +1)
// these are the paper's eqs. (9)-(12): tau_x = l (F2 - F4), tau_y = l (F3 - F1),
// tau_z = kd (w1^2 - w2^2 + w3^2 - w4^2).
#pragma once

#include <cmath>

#include "quadsmc/core/types.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// Total thrust and body torque of the four rotors, eqs. (9)-(12).
template <class Scalar>
struct RotorWrench {
  Scalar thrust;           ///< u = sum F_i along z_b (N)
  Vector3<Scalar> torque;  ///< tau_b = (tau_x, tau_y, tau_z), body frame (N m)
};

/// The vehicle's rotor geometry (airframe_layout.hpp).
template <class Scalar>
RotorGeometry<Scalar> rotor_geometry(const VehicleParams<Scalar>& p) {
  return RotorGeometry<Scalar>::from(p.airframe, p.arm_length, p.rotor);
}

namespace detail {
template <class Scalar>
RotorWrench<Scalar> rotor_wrench(const RotorGeometry<Scalar>& g, const VehicleParams<Scalar>& p,
                                 const Vector4<Scalar>& rotor_speed) {
  Vector4<Scalar> force;
  Scalar yaw = Scalar(0);
  if (g.paper_plus) {
    for (int i = 0; i < 4; ++i) {
      const Scalar w = select(rotor_speed[i] > Scalar(0), rotor_speed[i], Scalar(0));
      force[i] = p.rotor.thrust_coeff * w * w;
      yaw -= g.spin[i] * p.rotor.drag_coeff * w * w;
    }
    // u summed in a written order: the same bits however the compiler vectorises
    return {(force[0] + force[2]) + (force[1] + force[3]),
            Vector3<Scalar>(p.arm_length * (force[1] - force[3]), p.arm_length * (force[2] - force[0]), yaw)};
  }
  Vector3<Scalar> torque = Vector3<Scalar>::Zero();
  for (int i = 0; i < 4; ++i) {
    const Scalar w = select(rotor_speed[i] > Scalar(0), rotor_speed[i], Scalar(0));
    force[i] = g.thrust_coeff[i] * w * w;
    torque[0] += g.y[i] * force[i];
    torque[1] -= g.x[i] * force[i];
    torque[2] -= g.spin[i] * g.drag_coeff[i] * w * w;
  }
  return {(force[0] + force[2]) + (force[1] + force[3]), torque};
}
}  // namespace detail

/// Thrust and torques from rotor speeds, eqs. (9)-(12) on the vehicle's airframe. Negative
/// speeds count as 0.
template <class Scalar>
RotorWrench<Scalar> rotor_wrench(const VehicleParams<Scalar>& p, const Vector4<Scalar>& rotor_speed) {
  return detail::rotor_wrench(rotor_geometry(p), p, rotor_speed);
}

/// Signed sum of rotor speeds, Omega_r = sum s_i w_i (= -w1 + w2 - w3 + w4 in the plus and X
/// layouts): the rotors' angular momentum is Jr Omega_r along z_b (gyroscopic term).
template <class Scalar>
Scalar rotor_momentum_speed(const Vector4<Scalar>& spin, const Vector4<Scalar>& rotor_speed) {
  Scalar sum = Scalar(0);
  for (int i = 0; i < 4; ++i) sum += spin[i] * rotor_speed[i];
  return sum;
}

}  // namespace quadsmc
