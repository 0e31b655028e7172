// quadsmc: the plus airframe's geometry (MODEL.md, "Rotors and forces"): thrust and torques of
// the four rotors, eqs. (9)-(12), and their angular momentum.
//
// Layout: rotor 1 on +x_b, 2 on +y_b, 3 on -x_b, 4 on -y_b, arm length l.
// Spin: rotors 1 and 3 turn clockwise seen from above (angular velocity along -z_b),
// 2 and 4 counter-clockwise (+z_b). The drag torque on the body opposes each rotor's
// spin, so tau_z = kd (w1^2 - w2^2 + w3^2 - w4^2), and the rotors' angular momentum
// is Jr * (-w1 + w2 - w3 + w4) along z_b.
#pragma once

#include "quadsmc/core/types.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// Total thrust and body torque of the four rotors, eqs. (9)-(12).
template <class Scalar>
struct RotorWrench {
  Scalar thrust;                  ///< u = sum F_i along z_b (N)
  Vector3<Scalar> torque;         ///< tau_b = (tau_x, tau_y, tau_z), body frame (N m)
};

/// Sign of each rotor's angular momentum along z_b (see the file comment).
template <class Scalar>
constexpr Scalar rotor_spin_sign(int rotor) {
  return (rotor % 2 == 0) ? Scalar(-1) : Scalar(1);
}

/// Thrust and torques from rotor speeds, eqs. (9)-(12). Negative speeds count as 0.
template <class Scalar>
RotorWrench<Scalar> rotor_wrench(const VehicleParams<Scalar>& p, const Vector4<Scalar>& rotor_speed) {
  Vector4<Scalar> force;
  Scalar yaw = Scalar(0);
  for (int i = 0; i < 4; ++i) {
    const Scalar w = rotor_speed[i] > Scalar(0) ? rotor_speed[i] : Scalar(0);
    force[i] = p.rotor.thrust_coeff * w * w;
    yaw -= rotor_spin_sign<Scalar>(i) * p.rotor.drag_coeff * w * w;
  }
  // u summed in a written order: the same bits however the compiler vectorises
  return {(force[0] + force[2]) + (force[1] + force[3]),
          Vector3<Scalar>(p.arm_length * (force[1] - force[3]), p.arm_length * (force[2] - force[0]), yaw)};
}

/// Signed sum of rotor speeds, Omega_r = -w1 + w2 - w3 + w4: the rotors' angular momentum
/// is Jr Omega_r along z_b (gyroscopic term of the rigid-body model).
template <class Scalar>
Scalar rotor_momentum_speed(const Vector4<Scalar>& rotor_speed) {
  Scalar sum = Scalar(0);
  for (int i = 0; i < 4; ++i) sum += rotor_spin_sign<Scalar>(i) * rotor_speed[i];
  return sum;
}

}  // namespace quadsmc
