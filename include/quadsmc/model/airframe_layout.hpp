// quadsmc: how the four rotors sit on the airframe: the plus layout, the quad X in the numbering of
// the Crazyflie, PX4 and Betaflight, or any other given rotor by rotor (docs/model.md, "Rotors and
// forces"; docs/frames.md, "Rotor numbering and spins").
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/LU>

#include "quadsmc/core/range.hpp"
#include "quadsmc/core/types.hpp"
#include "quadsmc/model/rotor.hpp"

namespace quadsmc {

/// Where the rotors are. Body frame x forward, y left, z up; spin -1 is clockwise seen from
/// above (angular momentum along -z_b), +1 counter-clockwise.
/// Every X layout has its hubs at arm_length from the centre, 45 degrees off the axes, and the
/// same spins by corner: front right and back left counter-clockwise, the other two clockwise.
/// They differ in the numbering only.
enum class AirframeLayout : std::uint8_t {
  plus,               ///< rotor 1 on +x_b, 2 on +y_b, 3 on -x_b, 4 on -y_b, at arm_length; spins -1, +1, -1, +1
  x,                  ///< the Crazyflie's (power_distribution_quadrotor.c): 1 front right, 2 back right,
                      ///< 3 back left, 4 front left; spins +1, -1, +1, -1
  custom,             ///< rotor_x, rotor_y and spin below
  px4_quad_x,         ///< PX4's "Quadrotor x": 1 front right, 2 back left, 3 front left, 4 back right;
                      ///< spins +1, +1, -1, -1
  betaflight_quad_x,  ///< Betaflight's QUAD X, props in: 1 back right, 2 front right, 3 back left,
                      ///< 4 front left; spins -1, +1, +1, -1
};

/// The number of AirframeLayout values (they are 0 to count - 1).
constexpr int airframe_layout_count = 5;

/// The airframe's rotor description. Per-rotor thrust and drag coefficients are the rotor's
/// kf and kd times the scales below (1 where the rotors are alike).
template <class Scalar>
struct Airframe {
  AirframeLayout layout = AirframeLayout::plus;
  Vector4<Scalar> rotor_x = Vector4<Scalar>::Zero();  ///< custom: hub positions along x_b (m)
  Vector4<Scalar> rotor_y = Vector4<Scalar>::Zero();  ///< custom: hub positions along y_b (m)
  Vector4<Scalar> spin = Vector4<Scalar>(Scalar(-1), Scalar(1), Scalar(-1), Scalar(1));  ///< custom: +-1
  Vector4<Scalar> thrust_scale = Vector4<Scalar>::Ones();  ///< kf_i = thrust_scale_i kf (-)
  Vector4<Scalar> drag_scale = Vector4<Scalar>::Ones();    ///< kd_i = drag_scale_i kd (-)
  Scalar rotor_height = Scalar(0);  ///< hubs above the centre of mass along z_b (m): lever of the H-forces

  template <class Other>
  Airframe<Other> cast() const {
    return {layout,
            rotor_x.template cast<Other>(),
            rotor_y.template cast<Other>(),
            spin.template cast<Other>(),
            thrust_scale.template cast<Other>(),
            drag_scale.template cast<Other>(),
            Other(rotor_height)};
  }
};

namespace ranges {
constexpr Range rotor_position = {-1e3, 1e3, false, false}, rotor_scale = {0.1, 10, false, false},
                rotor_height = {-1e3, 1e3, false, false};
}  // namespace ranges

namespace presets {
template <class Scalar>
Airframe<Scalar> plus_airframe() {
  return {};
}
template <class Scalar>
Airframe<Scalar> x_airframe() {
  Airframe<Scalar> a;
  a.layout = AirframeLayout::x;
  return a;
}
}  // namespace presets

template <class Scalar>
struct RotorGeometry;

namespace detail {
/// The corners of an X layout in its numbering: front right (+d, -d) and back left (-d, +d)
/// turn counter-clockwise (+1), back right (-d, -d) and front left (+d, +d) clockwise (-1).
template <class Scalar>
void x_layout_corners(AirframeLayout layout, Scalar d, RotorGeometry<Scalar>& g) {
  const Scalar one(1);
  if (layout == AirframeLayout::px4_quad_x) {  // FR, BL, FL, BR
    g.x = Vector4<Scalar>(d, -d, d, -d);
    g.y = Vector4<Scalar>(-d, d, d, -d);
    g.spin = Vector4<Scalar>(one, one, -one, -one);
  } else if (layout == AirframeLayout::betaflight_quad_x) {  // BR, FR, BL, FL
    g.x = Vector4<Scalar>(-d, d, -d, d);
    g.y = Vector4<Scalar>(-d, -d, d, d);
    g.spin = Vector4<Scalar>(-one, one, one, -one);
  } else {  // the Crazyflie's: FR, BR, BL, FL
    g.x = Vector4<Scalar>(d, -d, -d, d);
    g.y = Vector4<Scalar>(-d, -d, d, d);
    g.spin = Vector4<Scalar>(one, -one, one, -one);
  }
}
}  // namespace detail

/// Each rotor's hub, spin and coefficients, resolved from the vehicle once.
template <class Scalar>
struct RotorGeometry {
  Vector4<Scalar> x, y;          ///< hub positions in the body frame (m)
  Vector4<Scalar> spin;          ///< +1 counter-clockwise from above, -1 clockwise
  Vector4<Scalar> thrust_coeff;  ///< kf_i (N s^2)
  Vector4<Scalar> drag_coeff;    ///< kd_i (N m s^2)
  Scalar height;                 ///< hubs above the centre of mass (m)
  bool paper_plus;               ///< plus layout with identical rotors: eqs. (9)-(12) as printed

  static RotorGeometry from(const Airframe<Scalar>& a, Scalar arm_length, const RotorParams<Scalar>& rotor) {
    RotorGeometry g;
    const Scalar l = arm_length;
    if (a.layout == AirframeLayout::plus) {
      g.x = Vector4<Scalar>(l, Scalar(0), -l, Scalar(0));
      g.y = Vector4<Scalar>(Scalar(0), l, Scalar(0), -l);
      g.spin = Airframe<Scalar>{}.spin;  // -1, +1, -1, +1
    } else if (a.layout == AirframeLayout::custom) {
      g.x = a.rotor_x;
      g.y = a.rotor_y;
      g.spin = a.spin;
    } else {
      detail::x_layout_corners(a.layout, l * Scalar(0.70710678118654752440), g);  // l cos(45 deg)
    }
    g.thrust_coeff = a.thrust_scale * rotor.thrust_coeff;
    g.drag_coeff = a.drag_scale * rotor.drag_coeff;
    g.height = a.rotor_height;
    g.paper_plus = a.layout == AirframeLayout::plus && all_exactly(a.thrust_scale, Scalar(1)) &&
                   all_exactly(a.drag_scale, Scalar(1));
    return g;
  }
};

/// The allocation matrix B of the rotor forces: (u, tau_x, tau_y, tau_z) = B F, F_i = kf_i w_i^2.
/// Its yaw row is -s_i kd_i / kf_i (the drag torque per newton of thrust).
template <class Scalar>
Eigen::Matrix<Scalar, 4, 4> allocation_matrix(const RotorGeometry<Scalar>& g) {
  Eigen::Matrix<Scalar, 4, 4> b;
  for (int i = 0; i < 4; ++i) {
    b(0, i) = Scalar(1);
    b(1, i) = g.y[i];
    b(2, i) = -g.x[i];
    b(3, i) = -g.spin[i] * g.drag_coeff[i] / g.thrust_coeff[i];
  }
  return b;
}

/// Names the first airframe entry that cannot fly, or nullptr: positions and scales in range,
/// spins of +-1, an invertible allocation in which a pure thrust loads every rotor (else hover
/// needs a negative force). `rotor` must be valid.
template <class Scalar>
const char* validate(const Airframe<Scalar>& a, Scalar arm_length, const RotorParams<Scalar>& rotor) {
  for (int i = 0; i < 4; ++i) {
    if (!ranges::rotor_scale.contains(a.thrust_scale[i]))
      return "airframe.thrust_scale components must be in [0.1, 10]";
    if (!ranges::rotor_scale.contains(a.drag_scale[i])) return "airframe.drag_scale components must be in [0.1, 10]";
    if (a.layout == AirframeLayout::custom) {
      if (!ranges::rotor_position.contains(a.rotor_x[i]) || !ranges::rotor_position.contains(a.rotor_y[i])) {
        return "airframe.rotor_x and rotor_y components must be in [-1e3, 1e3] m";
      }
      if (!(exactly(a.spin[i], Scalar(1)) || exactly(a.spin[i], Scalar(-1))))
        return "airframe.spin components must be +1 or -1";
    }
  }
  if (!ranges::rotor_height.contains(a.rotor_height)) return "airframe.rotor_height must be in [-1e3, 1e3] m";
  if (!(static_cast<int>(a.layout) < airframe_layout_count)) {
    return "airframe.layout is not one of plus, x, custom, px4_quad_x, betaflight_quad_x";
  }
  const RotorGeometry<Scalar> g = RotorGeometry<Scalar>::from(a, arm_length, rotor);
  // the hubs' spread across their principal line against the spread along it (metres over
  // metres, so no unit or size enters): under 1/10, one of roll and pitch has next to no lever
  {
    const Scalar mean_x = g.x.mean(), mean_y = g.y.mean();
    Scalar sxx = Scalar(0), syy = Scalar(0), sxy = Scalar(0);
    for (int i = 0; i < 4; ++i) {
      sxx += (g.x[i] - mean_x) * (g.x[i] - mean_x);
      syy += (g.y[i] - mean_y) * (g.y[i] - mean_y);
      sxy += (g.x[i] - mean_x) * (g.y[i] - mean_y);
    }
    const Scalar half_trace = Scalar(0.5) * (sxx + syy);
    const Scalar root = std::sqrt(Scalar(0.25) * (sxx - syy) * (sxx - syy) + sxy * sxy);
    const Scalar along = half_trace + root, across = half_trace - root;  // eigenvalues of the spread
    if (!(across > Scalar(0.01) * along)) {
      return "airframe: the rotors are nearly collinear (their hubs spread across their line by under a tenth of "
             "their spread along it): no roll or pitch authority";
    }
  }
  const Eigen::Matrix<Scalar, 4, 4> b = allocation_matrix(g);
  // invertible and not nearly singular: |det B| against Hadamard's bound, the product of the
  // row norms (1 for orthogonal rows), so that the test does not depend on the units
  Scalar hadamard = Scalar(1);
  for (int r = 0; r < 4; ++r) hadamard *= b.row(r).norm();
  if (!(std::fabs(b.determinant()) > Scalar(1e-4) * hadamard)) {
    return "airframe: the rotors cannot produce thrust, roll, pitch and yaw independently (singular allocation)";
  }
  const Eigen::Matrix<Scalar, 4, 4> inverse = b.inverse();  // closed form for 4 x 4: no allocation
  for (int i = 0; i < 4; ++i) {
    if (!(inverse(i, 0) > Scalar(0)))
      return "airframe: a pure thrust needs a negative force on a rotor (centre of mass outside the rotors)";
  }
  return nullptr;
}

}  // namespace quadsmc
