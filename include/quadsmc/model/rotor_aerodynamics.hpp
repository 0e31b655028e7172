// quadsmc: the rotors' loads with the aerodynamics that dominate small vehicles at speed, rotor
// by rotor from the air-relative velocity of each hub: rotor drag (the H-force in the rotor plane,
// proportional to the rotor speed and the in-plane velocity; Faessler, Franchi and Scaramuzza,
// RA-L 2018) and the thrust lost in climb (linear inflow; Bangura and Mahony).
//
// Hub i at r_i = (x_i, y_i, h) moves through the air at v_i = R^T (v - v_wind) + w x r_i (body
// frame). Its loads, body frame: F_i = (-c_h w_i v_i,x, -c_h w_i v_i,y, kf_i w_i^2 - c_z w_i v_i,z),
// torque r_i x F_i, and the drag torque -s_i kd_i w_i^2 about z_b. w x r_i has an axial part
// (w_x y_i - w_y x_i), so a roll or pitch rate loses thrust on the rising side and is damped.
#pragma once

#include "quadsmc/model/airframe.hpp"
#include "quadsmc/model/kinematics.hpp"

namespace quadsmc {

/// Which aerodynamic terms act (their coefficients are the rotor's).
struct RotorAerodynamics {
  bool rotor_drag = true;  ///< H-force, rotor.rotor_drag_coeff
  bool inflow = true;      ///< thrust lost in climb, rotor.inflow_coeff
};

/// The four rotors' loads on the body.
template <class Scalar>
struct RotorLoads {
  Scalar thrust;                ///< sum of the axial forces along z_b (N)
  Vector3<Scalar> torque;       ///< about the centre of mass, body frame (N m)
  Vector3<Scalar> plane_force;  ///< sum of the H-forces, body frame (z component 0) (N)
};

/// Loads of rotors at `rotor_speed` on a body at rotation R (body to world) and body rates w,
/// flying at air-relative velocity `air_velocity` (world frame, v - v_wind).
template <class Scalar>
RotorLoads<Scalar> rotor_loads(const RotorGeometry<Scalar>& g, const RotorParams<Scalar>& rotor,
                               const RotorAerodynamics& terms, const Matrix3<Scalar>& rotation,
                               const Vector3<Scalar>& body_rate, const Vector3<Scalar>& air_velocity,
                               const Vector4<Scalar>& rotor_speed) {
  const Vector3<Scalar> air_body = rotate_transposed(rotation, air_velocity);
  const Scalar drag = terms.rotor_drag ? rotor.rotor_drag_coeff : Scalar(0);
  const Scalar inflow = terms.inflow ? rotor.inflow_coeff : Scalar(0);
  RotorLoads<Scalar> loads{Scalar(0), Vector3<Scalar>::Zero(), Vector3<Scalar>::Zero()};
  for (int i = 0; i < 4; ++i) {
    const Scalar w = select(rotor_speed[i] > Scalar(0), rotor_speed[i], Scalar(0));
    const Vector3<Scalar> hub(g.x[i], g.y[i], g.height);
    const Vector3<Scalar> hub_velocity = air_body + body_rate.cross(hub);
    const Vector3<Scalar> force(-drag * w * hub_velocity[0], -drag * w * hub_velocity[1],
                                g.thrust_coeff[i] * w * w - inflow * w * hub_velocity[2]);
    loads.thrust += force[2];
    loads.plane_force[0] += force[0];
    loads.plane_force[1] += force[1];
    loads.torque += hub.cross(force);
    loads.torque[2] -= g.spin[i] * g.drag_coeff[i] * w * w;
  }
  return loads;
}

}  // namespace quadsmc
