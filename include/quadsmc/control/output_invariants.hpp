// quadsmc: what every controller output must satisfy, whatever the input: finite, and inside
// what the rotors and limits allow. The tests, the fuzzers and the fault campaign check these,
// and a firmware can too.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "quadsmc/control/smc_config.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/core/math.hpp"
#include "quadsmc/model/airframe.hpp"
#include "quadsmc/model/rotor.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// One bit per invariant an output can break.
enum OutputInvariant : std::uint32_t {
  invariant_finite = 1u << 0,        ///< every command finite
  invariant_thrust = 1u << 1,        ///< thrust in [0, sum of F_max,i]
  invariant_torque = 1u << 2,        ///< each torque within what forces in [0, F_max,i] can give (OutputBounds)
  invariant_rotor_speed = 1u << 3,   ///< rotor speeds in [0, w_max]
  invariant_voltage = 1u << 4,       ///< voltages in [0, V_max]
  invariant_desired_tilt = 1u << 5,  ///< |theta_ref|, |phi_ref| <= max_tilt (without SmcConfig::command_filter_lead)
};

/// The largest commands the rotors can give. With forces F_i in [0, F_max,i] a torque row
/// sum_i b_i F_i reaches at most max(sum of the positive b_i F_max,i, minus the sum of the
/// negative ones): on the plus layout l F_max for roll and pitch, on an X layout sqrt(2) l F_max
/// (two rotors at l cos 45 degrees on each side), 2 kd/kf F_max for yaw with identical rotors.
template <class Scalar>
struct OutputBounds {
  Scalar thrust_max;           ///< sum of F_max,i (N)
  Vector3<Scalar> torque_max;  ///< roll, pitch, yaw (N m)
  Scalar rotor_speed_max;      ///< w_max (rad/s)
  Scalar voltage_max;          ///< V_max (V)
  Scalar tilt_max;             ///< max_tilt (rad)

  static OutputBounds from(const VehicleParams<Scalar>& v, const SmcLimits<Scalar>& limits) {
    const RotorGeometry<Scalar> g = rotor_geometry(v);
    const Scalar speed_max = max_rotor_speed(v.rotor);
    const Scalar speed_squared = speed_max * speed_max;
    Scalar thrust = Scalar(0);
    Scalar positive[3] = {Scalar(0), Scalar(0), Scalar(0)}, negative[3] = {Scalar(0), Scalar(0), Scalar(0)};
    for (int i = 0; i < 4; ++i) {
      const Scalar force_max = g.thrust_coeff[i] * speed_squared;
      // the torque rows of the allocation (airframe_layout.hpp) at full force
      const Scalar row[3] = {g.y[i] * force_max, -g.x[i] * force_max, -g.spin[i] * g.drag_coeff[i] * speed_squared};
      thrust += force_max;
      for (int axis = 0; axis < 3; ++axis)
        (row[axis] > Scalar(0) ? positive[axis] : negative[axis]) += std::fabs(row[axis]);
    }
    OutputBounds b;
    b.thrust_max = thrust;
    for (int axis = 0; axis < 3; ++axis)
      b.torque_max[axis] = positive[axis] > negative[axis] ? positive[axis] : negative[axis];
    b.rotor_speed_max = speed_max;
    b.voltage_max = v.rotor.voltage_max;
    b.tilt_max = limits.max_tilt;
    return b;
  }

  /// The OutputInvariant bits `o` breaks, 0 when none. The bounds are met to the rounding of
  /// the sums that produce them: 64 units in the last place.
  std::uint32_t violations(const ControlOutput<Scalar>& o) const {
    using std::fabs;
    using std::isfinite;
    if (!(isfinite(o.thrust) && all_finite(o.torque) && all_finite(o.rotor_speed) && all_finite(o.voltage) &&
          isfinite(o.theta_ref) && isfinite(o.phi_ref))) {
      return invariant_finite;
    }
    const Scalar slack = Scalar(1) + Scalar(64) * std::numeric_limits<Scalar>::epsilon();
    std::uint32_t broken = 0;
    if (!(o.thrust >= Scalar(0) && o.thrust <= thrust_max * slack)) broken |= invariant_thrust;
    if (!(fabs(o.torque[0]) <= torque_max[0] * slack && fabs(o.torque[1]) <= torque_max[1] * slack &&
          fabs(o.torque[2]) <= torque_max[2] * slack)) {
      broken |= invariant_torque;
    }
    for (int i = 0; i < 4; ++i) {
      if (!(o.rotor_speed[i] >= Scalar(0) && o.rotor_speed[i] <= rotor_speed_max * slack))
        broken |= invariant_rotor_speed;
      if (!(o.voltage[i] >= Scalar(0) && o.voltage[i] <= voltage_max)) broken |= invariant_voltage;
    }
    if (!(fabs(o.theta_ref) <= tilt_max * slack && fabs(o.phi_ref) <= tilt_max * slack))
      broken |= invariant_desired_tilt;
    return broken;
  }
};

}  // namespace quadsmc
