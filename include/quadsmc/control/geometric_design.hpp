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
  const Scalar motor = motor_bandwidth(v, g.rotor_speed_gain);
  const Scalar sampled = Scalar(design::nyquist_fraction) * Scalar(3.14159265358979323846) * spec.control_rate;
  Scalar attitude = Scalar(design::motor_fraction) * motor;
  attitude = sampled < attitude ? sampled : attitude;
  const Scalar b_max = Scalar(1) / (Scalar(1) - spec.budget.mass);
  Scalar position = attitude / Scalar(design::cascade_ratio);
  const Scalar gain_limited = Scalar(design::position_gain_limit) / b_max;
  position = gain_limited < position ? gain_limited : position;
  const MixerConstants<Scalar> mixer = MixerConstants<Scalar>::from(v);
  Scalar yaw = std::sqrt(Scalar(design::yaw_authority_fraction) * mixer.torque_max[2] / v.inertia[2]);
  yaw = attitude < yaw ? attitude : yaw;
  for (int i = 0; i < 3; ++i) {
    g.position[i] = position * position;
    g.velocity[i] = Scalar(2) * position;
    const Scalar w = i == 2 ? yaw : attitude;
    g.attitude[i] = Scalar(2) * w * w;
    g.rate[i] = Scalar(3) * w;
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
