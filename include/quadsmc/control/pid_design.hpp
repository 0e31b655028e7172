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
    g.position_p[i] = position / Scalar(2);
    g.velocity_p[i] = Scalar(2) * position;
    g.velocity_i[i] = position * position / Scalar(4);
    const Scalar w = i == 2 ? yaw : attitude;
    g.attitude_p[i] = Scalar(2) * w / Scalar(3);
    g.rate_p[i] = Scalar(3) * w;
    g.attitude_i[i] = g.rate_i[i] = g.rate_d[i] = Scalar(0);
  }
  return c;
}

}  // namespace quadsmc
