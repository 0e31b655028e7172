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
#include "quadsmc/model/rotor.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// One bit per invariant an output can break.
enum OutputInvariant : std::uint32_t {
  invariant_finite = 1u << 0,        ///< every command finite
  invariant_thrust = 1u << 1,        ///< thrust in [0, 4 F_max]
  invariant_torque = 1u << 2,        ///< |tau_x|, |tau_y| <= l F_max, |tau_z| <= 2 kd/kf F_max
  invariant_rotor_speed = 1u << 3,   ///< rotor speeds in [0, w_max]
  invariant_voltage = 1u << 4,       ///< voltages in [0, V_max]
  invariant_desired_tilt = 1u << 5,  ///< |theta_ref|, |phi_ref| <= max_tilt (without SmcConfig::command_filter_lead)
};

template <class Scalar>
struct OutputBounds {
  Scalar thrust_max;       ///< 4 F_max (N)
  Scalar torque_max_xy;    ///< l F_max (N m)
  Scalar torque_max_z;     ///< 2 kd / kf F_max (N m)
  Scalar rotor_speed_max;  ///< w_max (rad/s)
  Scalar voltage_max;      ///< V_max (V)
  Scalar tilt_max;         ///< max_tilt (rad)

  static OutputBounds from(const VehicleParams<Scalar>& v, const SmcLimits<Scalar>& limits) {
    const Scalar force_max = max_rotor_force(v.rotor);
    return {Scalar(4) * force_max, v.arm_length * force_max,
            Scalar(2) * v.rotor.drag_coeff / v.rotor.thrust_coeff * force_max, max_rotor_speed(v.rotor),
            v.rotor.voltage_max, limits.max_tilt};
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
    if (!(fabs(o.torque[0]) <= torque_max_xy * slack && fabs(o.torque[1]) <= torque_max_xy * slack &&
          fabs(o.torque[2]) <= torque_max_z * slack)) {
      broken |= invariant_torque;
    }
    for (int i = 0; i < 4; ++i) {
      if (!(o.rotor_speed[i] >= Scalar(0) && o.rotor_speed[i] <= rotor_speed_max * slack)) broken |= invariant_rotor_speed;
      if (!(o.voltage[i] >= Scalar(0) && o.voltage[i] <= voltage_max)) broken |= invariant_voltage;
    }
    if (!(fabs(o.theta_ref) <= tilt_max * slack && fabs(o.phi_ref) <= tilt_max * slack)) broken |= invariant_desired_tilt;
    return broken;
  }
};

}  // namespace quadsmc
