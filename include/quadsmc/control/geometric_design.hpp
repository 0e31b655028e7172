// quadsmc: the geometric controller's gains designed from the vehicle by the sliding-mode design's
// bandwidth rules (gain_design.hpp), so that the two place the same poles: each PD loop closes
// the poles the sliding-mode law closes in its boundary layer (docs/baselines.md).
//   attitude   w_a = min(w_m / 2, pi f_c / 10): (s + w_a)(s + 2 w_a), k_R/J = 2 w_a^2, k_W/J = 3 w_a
//   yaw        w_y = min(w_a, sqrt(k_y)), k_y = 0.3 of the yaw authority: the same with w_y
//   position   w_p = min(w_a / 2.33, 5.7 / b_max): (s + w_p)^2, k_x/m = w_p^2, k_v/m = 2 w_p
// No integral: a mass error leaves the offset g dm / (m w_p^2) in z, the known behaviour.
#pragma once

#include <cmath>

#include "quadsmc/control/gain_design.hpp"
#include "quadsmc/control/geometric_controller.hpp"

namespace quadsmc {

/// Gains for this vehicle, control rate and budget (spec.algorithm is not used).
template <class Scalar>
GeometricConfig<Scalar> design_geometric(const VehicleParams<Scalar>& v, const DesignSpec<Scalar>& spec) {
  GeometricConfig<Scalar> c;
  GeometricGains<Scalar>& g = c.gains;
  const DesignBandwidths<Scalar> w = design_bandwidths(v, spec, g.rotor_speed_gain);
  const Scalar attitude = w.attitude, position = w.position, yaw = w.yaw;
  for (int i = 0; i < 3; ++i) {
    g.position[i] = position * position;
    g.velocity[i] = Scalar(2) * position;
    const Scalar loop = i == 2 ? yaw : attitude;
    g.attitude[i] = Scalar(2) * loop * loop;
    g.rate[i] = Scalar(3) * loop;
  }
  return c;
}

namespace presets {
/// crazyflie-firmware's controller_lee.c gains (Kpos_P 7, Kpos_D 4, KR 0.007/0.007/0.008 N m,
/// Komega 0.00115/0.00115/0.002 N m s, no integrals) with its 16.57e-6, 16.66e-6, 29.26e-6 kg m^2
/// inertia: GeometricGains' defaults, for the vehicle they were tuned on.
template <class Scalar>
GeometricConfig<Scalar> crazyflie_firmware_lee() {
  return GeometricConfig<Scalar>{};
}
}  // namespace presets

}  // namespace quadsmc
