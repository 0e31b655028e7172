// quadsmc: the cascaded PID's gains designed from the vehicle by the sliding-mode design's
// bandwidth rules (gain_design.hpp), each P-P cascade closing the poles the sliding-mode law
// closes in its boundary layer (docs/baselines.md):
//   roll, pitch  w_a = min(w_m / 2, pi f_c / 10): (s + w_a)(s + 2 w_a), rate_p = 3 w_a, attitude_p = 2 w_a / 3
//   yaw          w_y = min(w_a, sqrt(k_y)): the same with w_y
//   position     w_p = min(w_a / 2.33, 5.7 / b_max): (s + w_p)^2, velocity_p = 2 w_p, position_p = w_p / 2,
//                velocity_i = w_p^2 / 4 (the sliding-mode design's lambda_I)
// No attitude or rate integrals, as crazyflie-firmware's defaults for roll and pitch rates.
#pragma once

#include <cmath>

#include "quadsmc/control/gain_design.hpp"
#include "quadsmc/control/pid_controller.hpp"

namespace quadsmc {

/// Gains for this vehicle, control rate and budget (spec.algorithm is not used).
template <class Scalar>
PidConfig<Scalar> design_pid(const VehicleParams<Scalar>& v, const DesignSpec<Scalar>& spec) {
  PidConfig<Scalar> c;
  PidGains<Scalar>& g = c.gains;
  const DesignBandwidths<Scalar> w = design_bandwidths(v, spec, g.rotor_speed_gain);
  const Scalar attitude = w.attitude, position = w.position, yaw = w.yaw;
  for (int i = 0; i < 3; ++i) {
    g.position_p[i] = position / Scalar(2);
    g.velocity_p[i] = Scalar(2) * position;
    g.velocity_i[i] = position * position / Scalar(4);
    const Scalar loop = i == 2 ? yaw : attitude;
    g.attitude_p[i] = Scalar(2) * loop / Scalar(3);
    g.rate_p[i] = Scalar(3) * loop;
    g.attitude_i[i] = g.rate_i[i] = g.rate_d[i] = Scalar(0);
  }
  return c;
}

}  // namespace quadsmc
