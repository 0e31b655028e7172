// quadsmc: the vehicle's parameters, the paper's preset, and their validation.
#pragma once

#include <cmath>

#include "quadsmc/core/range.hpp"
#include "quadsmc/core/types.hpp"
#include "quadsmc/model/airframe_layout.hpp"
#include "quadsmc/model/rotor.hpp"

namespace quadsmc {

/// The rigid vehicle: body, rotors and their layout (docs/model.md, "Rotors and forces").
template <class Scalar>
struct VehicleParams {
  Scalar mass;                          ///< m (kg)
  Scalar arm_length;                    ///< l: centre of mass to rotor axis (m)
  Scalar gravity;                       ///< g (m/s^2)
  Vector3<Scalar> inertia;              ///< (Ixx, Iyy, Izz) principal inertia (kg m^2)
  Vector3<Scalar> rotational_friction;  ///< Kfa: body torque -Kfa w|w| (N m s^2), rigid-body model
  Vector3<Scalar> translational_drag;   ///< Kft: force -Kft v (N s/m), rigid-body model
  RotorParams<Scalar> rotor;            ///< every rotor's motor and propeller (airframe scales kf, kd per rotor)
  Airframe<Scalar> airframe = {};       ///< rotor layout: plus (the paper's), X or given rotor by rotor

  template <class Other>
  VehicleParams<Other> cast() const {
    return {Other(mass),
            Other(arm_length),
            Other(gravity),
            inertia.template cast<Other>(),
            rotational_friction.template cast<Other>(),
            translational_drag.template cast<Other>(),
            rotor.template cast<Other>(),
            airframe.template cast<Other>()};
  }
};

namespace ranges {
constexpr Range mass = positive(1e9), arm_length = positive(1e9), gravity = positive(1e9);
constexpr Range inertia = positive(1e9);  ///< each principal moment
constexpr Range rotational_friction = non_negative(1e9), translational_drag = non_negative(1e9);  ///< each component
}  // namespace ranges

/// A principal moment may exceed the sum of the other two by this fraction of that sum and still
/// be accepted (with a warning): identified inertias of real vehicles often do by about 1 %, e.g.
/// the Crazyflie 2.0's, whose Izz is 1 % above Ixx + Iyy. A rigid body cannot, so beyond it the
/// inertia is refused.
constexpr double inertia_triangle_tolerance = 0.05;

namespace detail {
// How far the inertia is from the triangle inequality: max over the axes of I_k / (I_i + I_j) - 1.
template <class Scalar>
Scalar triangle_excess(const Vector3<Scalar>& i) {
  const Scalar a = i[2] / (i[0] + i[1]), b = i[0] / (i[1] + i[2]), c = i[1] / (i[0] + i[2]);
  return (a > b ? (a > c ? a : c) : (b > c ? b : c)) - Scalar(1);
}
}  // namespace detail

namespace presets {

/// The paper's vehicle, Table 1: m = 0.52 kg, l = 0.205 m (printed "kg"), g = 9.81 m/s^2,
/// Ixx = Iyy = m l^2, Izz = 2 m l^2 (text under eq. (8)); rotors from literature_rotor();
/// friction and drag constants of docs/model.md (used by the rigid-body model only).
template <class Scalar>
VehicleParams<Scalar> paper() {
  const Scalar mass = Scalar(0.52);
  const Scalar arm = Scalar(0.205);
  const Scalar ixx = mass * arm * arm;
  return {mass,
          arm,
          Scalar(9.81),
          Vector3<Scalar>(ixx, ixx, Scalar(2) * ixx),
          Vector3<Scalar>(Scalar(5.567e-4), Scalar(5.567e-4), Scalar(6.354e-4)),
          Vector3<Scalar>(Scalar(0.032), Scalar(0.032), Scalar(0.048)),
          literature_rotor<Scalar>()};
}

/// As paper(), with the identified inertia of docs/model.md (Ix = Iy = 3.8278e-3,
/// Iz = 7.1345e-3 kg m^2) instead of the paper's m l^2 approximation.
template <class Scalar>
VehicleParams<Scalar> paper_identified_inertia() {
  VehicleParams<Scalar> p = paper<Scalar>();
  p.inertia = Vector3<Scalar>(Scalar(3.8278e-3), Scalar(3.8278e-3), Scalar(7.1345e-3));
  return p;
}

/// Crazyflie 2.x nano quadrotor, X layout, first-order motors. Body and propeller figures of
/// J. Foerster, "System Identification of the Crazyflie 2.0 Nano Quadrocopter" (ETH Zurich, 2015),
/// as compiled in gym-pybullet-drones' cf2x.urdf (Panerati et al., IROS 2021): m = 0.027 kg,
/// arm 0.0397 m, I = (1.4e-5, 1.4e-5, 2.17e-5) kg m^2, kf = 3.16e-10 N/rpm^2 = 2.8816e-8 N s^2,
/// km = 7.94e-12 N m/rpm^2 = 7.2404e-10 N m s^2, thrust-to-weight 2.25 (w_max = 2274 rad/s),
/// rotor drag 9.1785e-7 N s^2/m in the rotor plane and 10.311e-7 along z_b (per rotor and rad/s,
/// the inflow coefficient here). Not identified there: the motor time constant (72 ms here, a
/// deliberately slow lag for brushed motors: measure yours) and Jr (0: no gyroscopic term).
template <class Scalar>
VehicleParams<Scalar> crazyflie() {
  VehicleParams<Scalar> p;
  p.mass = Scalar(0.027);
  p.arm_length = Scalar(0.0397);
  p.gravity = Scalar(9.81);
  p.inertia = Vector3<Scalar>(Scalar(1.4e-5), Scalar(1.4e-5), Scalar(2.17e-5));
  p.rotational_friction.setZero();
  p.translational_drag.setZero();
  p.rotor = RotorParams<Scalar>{Scalar(2.8816e-8), Scalar(7.2404e-10), Scalar(0), Scalar(0),
                                Scalar(0),         Scalar(0),          Scalar(0), Scalar(0)};
  p.rotor.model = RotorModel::first_order;
  p.rotor.time_constant = Scalar(0.072);
  p.rotor.speed_min = Scalar(0);
  p.rotor.speed_max = Scalar(2274);
  p.rotor.thrust_curve = Scalar(1);
  p.rotor.rotor_drag_coeff = Scalar(9.1785e-7);
  p.rotor.inflow_coeff = Scalar(10.311e-7);
  p.airframe = presets::x_airframe<Scalar>();
  return p;
}

/// A 0.68 kg quadrotor with the AscTec Hummingbird's figures of the RotorS simulator
/// (rotors_description/urdf/hummingbird.xacro, ETH Zurich ASL): arm 0.17 m, I = (0.007, 0.007,
/// 0.012) kg m^2, kf = 8.54858e-6 N s^2, kd = 0.016 m x kf, w_max = 838 rad/s, rotor drag
/// 8.06428e-5 N s^2/m, time constant 25 ms (RotorS: 12.5 ms up, 25 ms down; the slower is kept),
/// rotors 10 mm above the centre of mass, Jr = 7.67e-6 kg m^2 (RotorS's 9 g rotor as a
/// 0.1 m x 15 mm plate), flown here in X layout. RotorS models no inflow.
template <class Scalar>
VehicleParams<Scalar> hummingbird() {
  VehicleParams<Scalar> p;
  p.mass = Scalar(0.68);
  p.arm_length = Scalar(0.17);
  p.gravity = Scalar(9.81);
  p.inertia = Vector3<Scalar>(Scalar(0.007), Scalar(0.007), Scalar(0.012));
  p.rotational_friction.setZero();
  p.translational_drag.setZero();
  p.rotor = RotorParams<Scalar>{
      Scalar(8.54858e-6), Scalar(0.016 * 8.54858e-6), Scalar(7.67e-6), Scalar(0), Scalar(0), Scalar(0), Scalar(0),
      Scalar(0)};
  p.rotor.model = RotorModel::first_order;
  p.rotor.time_constant = Scalar(0.025);
  p.rotor.speed_min = Scalar(0);
  p.rotor.speed_max = Scalar(838);
  p.rotor.rotor_drag_coeff = Scalar(8.06428e-5);
  p.airframe = presets::x_airframe<Scalar>();
  p.airframe.rotor_height = Scalar(0.01);
  return p;
}

}  // namespace presets

/// Rotor speed at hover with four equal rotors, sqrt(m g / (4 kf)) (rad/s).
template <class Scalar>
Scalar hover_rotor_speed(const VehicleParams<Scalar>& p) {
  using std::sqrt;
  return sqrt(p.mass * p.gravity / (Scalar(4) * p.rotor.thrust_coeff));
}

/// Names the first non-physical parameter, or returns nullptr when all are valid.
template <class Scalar>
const char* validate(const VehicleParams<Scalar>& p) {
  if (!ranges::mass.contains(p.mass)) return "mass must be in (0, 1e9] kg";
  if (!ranges::arm_length.contains(p.arm_length)) return "arm_length must be in (0, 1e9] m";
  if (!ranges::gravity.contains(p.gravity)) return "gravity must be in (0, 1e9] m/s^2";
  for (int i = 0; i < 3; ++i) {
    if (!ranges::inertia.contains(p.inertia[i])) return "inertia components must be in (0, 1e9] kg m^2";
  }
  // A rigid body's principal moments obey the triangle inequality; a measured one, nearly.
  if (detail::triangle_excess(p.inertia) > Scalar(inertia_triangle_tolerance)) {
    return "inertia violates the triangle inequality (Ixx + Iyy >= Izz, ...) by more than 5 %";
  }
  for (int i = 0; i < 3; ++i) {
    if (!ranges::rotational_friction.contains(p.rotational_friction[i]))
      return "rotational_friction components must be in [0, 1e9] N m s^2";
    if (!ranges::translational_drag.contains(p.translational_drag[i]))
      return "translational_drag components must be in [0, 1e9] N s/m";
  }
  if (const char* rotor_error = validate(p.rotor)) return rotor_error;
  if (const char* airframe_error = validate(p.airframe, p.arm_length, p.rotor)) return airframe_error;
  if (!(p.airframe.thrust_scale.sum() * max_rotor_force(p.rotor) > p.mass * p.gravity)) {
    return "rotors cannot lift the vehicle: sum kf_i w_max^2 <= m g";
  }
  // each rotor's share of a level hover, F_h = B^-1 (m g, 0, 0, 0), within what it can give
  const RotorGeometry<Scalar> g = RotorGeometry<Scalar>::from(p.airframe, p.arm_length, p.rotor);
  const Eigen::Matrix<Scalar, 4, 4> inverse = allocation_matrix(g).inverse();
  const Scalar lowest_speed = min_rotor_speed(p.rotor);
  for (int i = 0; i < 4; ++i) {
    const Scalar hover_force = inverse(i, 0) * p.mass * p.gravity;
    if (!(hover_force < p.airframe.thrust_scale[i] * max_rotor_force(p.rotor))) {
      return "a rotor cannot give its share of a level hover (B^-1 (m g, 0, 0, 0) reaches kf_i w_max^2)";
    }
    if (!(hover_force > g.thrust_coeff[i] * lowest_speed * lowest_speed)) {
      return "rotor.speed_min is at or above a rotor's hover speed (idle thrust kf_i w_min^2 reaches its share of a "
             "level hover): the vehicle cannot hover or descend";
    }
  }
  return nullptr;
}

/// What is accepted but worth a look in valid parameters, or nullptr.
template <class Scalar>
const char* warning(const VehicleParams<Scalar>& p) {
  if (detail::triangle_excess(p.inertia) > Scalar(0)) {
    return "inertia violates the triangle inequality by less than 5 %: accepted as a measured inertia";
  }
  return nullptr;
}

}  // namespace quadsmc
