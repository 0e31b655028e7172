// quadsmc: gains designed from the vehicle, and the check that names the design rule a
// configuration breaks. The rules and their derivation are in docs/gain-design.md ("Designed gains").
//
// In its boundary layer each law of eq. (25) closes (s + lambda)(s + k/Phi) on its channel: two
// real poles. The design places them per loop, slowest outside:
//   motor      w_m = 1/tau (first order), eq. (14) linearised at hover (DC), infinite (ideal)
//   attitude   w_a = min(w_m / 2, pi f_c / 10): lambda = w_a, k/Phi = 2 w_a
//   filter     min(2 w_a, w_m, 5 w_p), its lag 2/w_f led on the setpoint's acceleration
//   position   w_p = min(w_a / 2.33, 5.7 / b_max): lambda = k/Phi = w_p, lambda_I = w_p^2 / 4
//   yaw        w_y = min(w_a, sqrt(k_y)), k_y = 0.3 of the airframe's yaw authority
//   reference  w_r = 2 w_p, A = 0.45 g tan(max_tilt), V = 2 A / w_r, T_lead = 2 / w_f
//   drag       the rotors' drag at the reference velocity fed forward (rotor_drag_feedforward);
//              the rest learnt with gamma = 1/m^2, |theta| <= max(0.5, 2 x the modelled rate) 1/s
//   twisting   k1 = 1.5 sqrt(C), k2 = 1.1 C (Levant 1998) for a disturbance rate C: position
//              D w_p / 6 (D: the budget's disturbance), attitude 0.7 k^2 / Phi; each C at most
//              1e-3 / (0.5 tau^3), tau the lag acting on its channel; no integral surface
// b_max = 1 / (1 - mass budget) is the largest gain a mass error gives the position loop.
#pragma once

#include <cmath>
#include <limits>

#include "quadsmc/control/mixer.hpp"
#include "quadsmc/control/smc_config.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// What the gains must tolerate: relative errors of the controller's model, and wind.
template <class Scalar>
struct UncertaintyBudget {
  Scalar mass = Scalar(0.5);      ///< |true mass / model mass - 1| up to this (-), in [0, 0.8]
  Scalar inertia = Scalar(0.3);   ///< the same for each principal inertia (-), in [0, 0.8]
  Scalar wind_speed = Scalar(2);  ///< steady wind up to this (m/s)
};

template <class Scalar>
struct DesignSpec {
  Scalar control_rate = Scalar(500);  ///< controller rate f_c (Hz)
  UncertaintyBudget<Scalar> budget;
  SlidingAlgorithm algorithm = SlidingAlgorithm::first_order;  ///< the law the gains are for
};

namespace ranges {
// the design spec's
constexpr Range control_rate = positive(1e6);                                         ///< Hz
constexpr Range budget_mass = non_negative(0.8), budget_inertia = non_negative(0.8);  ///< relative (-)
constexpr Range budget_wind_speed = non_negative(100);                                ///< m/s
}  // namespace ranges

/// Names what is out of range in a design spec, or nullptr.
template <class Scalar>
const char* validate(const DesignSpec<Scalar>& spec) {
  if (!ranges::control_rate.contains(spec.control_rate)) return "design spec: control_rate must be in (0, 1e6] Hz";
  if (!ranges::budget_mass.contains(spec.budget.mass)) return "design spec: budget.mass must be in [0, 0.8]";
  if (!ranges::budget_inertia.contains(spec.budget.inertia)) return "design spec: budget.inertia must be in [0, 0.8]";
  if (!ranges::budget_wind_speed.contains(spec.budget.wind_speed)) {
    return "design spec: budget.wind_speed must be in [0, 100] m/s";
  }
  if (spec.algorithm != SlidingAlgorithm::first_order && spec.algorithm != SlidingAlgorithm::super_twisting) {
    return "design spec: algorithm must be first_order or super_twisting";
  }
  return nullptr;
}

/// The loop bandwidths of a configuration, the poles its gains place (rad/s).
template <class Scalar>
struct LoopBandwidths {
  Scalar motor;     ///< w_m: the rotors' speed response (infinite for ideal rotors)
  Scalar attitude;  ///< slower pole min(lambda, k/Phi) of the roll and pitch laws
  Scalar position;  ///< slower pole of the x, y, z laws
  Scalar yaw;       ///< slower pole of the yaw law
  Scalar nyquist;   ///< pi f_c
};

/// The rotors' speed bandwidth w_m (rad/s): 1/tau for first-order motors; for eq. (14) its
/// linearisation at hover, beta1 + 2 beta2 w_h, plus the rotor speed loop's gain; infinite for
/// ideal rotors.
template <class Scalar>
Scalar motor_bandwidth(const VehicleParams<Scalar>& v, Scalar rotor_speed_gain) {
  const RotorParams<Scalar>& r = v.rotor;
  if (r.model == RotorModel::first_order) return Scalar(1) / r.time_constant;
  if (r.model == RotorModel::ideal) return std::numeric_limits<Scalar>::infinity();
  return r.friction_lin + Scalar(2) * r.friction_quad * hover_rotor_speed(v) + rotor_speed_gain;
}

/// The bandwidths a configuration places on this vehicle at this control rate.
template <class Scalar>
LoopBandwidths<Scalar> loop_bandwidths(const VehicleParams<Scalar>& v, const SmcConfig<Scalar>& c,
                                       Scalar control_rate) {
  const SmcGains<Scalar>& g = c.gains;
  // a loop's bandwidth: its slower pole, min(lambda, k/Phi); the largest over its channels
  const auto slower = [&](int channel) {
    const Scalar slope = g.lambda[channel], reaching = g.k[channel] / g.boundary_layer[channel];
    return slope < reaching ? slope : reaching;
  };
  const auto largest = [&](int first, int last) {
    Scalar w = slower(first);
    for (int i = first + 1; i <= last; ++i) w = slower(i) > w ? slower(i) : w;
    return w;
  };
  return {motor_bandwidth(v, g.rotor_speed_gain), largest(Channel::theta, Channel::phi),
          largest(Channel::x, Channel::z), slower(Channel::psi), Scalar(3.14159265358979323846) * control_rate};
}

namespace design {
constexpr double motor_fraction = 0.5;            ///< w_a <= w_m / 2
constexpr double nyquist_fraction = 0.1;          ///< w_a <= pi f_c / 10
constexpr double cascade_ratio = 2.33;            ///< w_p <= w_a / 2.33
constexpr double position_gain_limit = 5.7;       ///< b_max w_p <= 5.7 rad/s
constexpr double yaw_authority_fraction = 0.3;    ///< k_psi <= 0.3 of the yaw authority
constexpr double filter_ratio = 2.0;              ///< command filter at most 2 w_a ...
constexpr double filter_position_ratio = 5.0;     ///< ... and at most 5 w_p, at least 2 w_p
constexpr double switching_margin = 1.5;          ///< k >= 1.5 x the matched uncertainty
constexpr double hover_authority_fraction = 0.5;  ///< k_theta, k_phi <= half the hover authority
constexpr double reference_position_ratio = 2.0;  ///< reference model w_r = 2 w_p
constexpr double reference_tilt_share = 0.45;     ///< A = 0.45 g tan(max_tilt)
constexpr double drag_adaptation_gain = 1.0;      ///< gamma (1/m^2)
constexpr double min_attitude_bandwidth = 3.0;    ///< w_a >= 3 rad/s: the slowest the design flies
constexpr double wind_tilt_share = 0.5;           ///< the wind's drag <= g tan(max_tilt) / 2
}  // namespace design

/// The budget's wind drag on the lightest vehicle (m/s^2): the rotors' H-forces at hover and
/// the body's drag, per m/s of wind, times the wind speed, over m (1 - delta).
template <class Scalar>
Scalar wind_drag_acceleration(const VehicleParams<Scalar>& v, const UncertaintyBudget<Scalar>& b) {
  const Scalar hover = hover_rotor_speed(v);
  const Scalar body_drag =
      v.translational_drag[0] > v.translational_drag[1] ? v.translational_drag[0] : v.translational_drag[1];
  const Scalar drag = Scalar(4) * v.rotor.rotor_drag_coeff * hover + body_drag;  // N per m/s of wind
  return drag * b.wind_speed / (v.mass * (Scalar(1) - b.mass));
}

/// Largest matched acceleration the position laws must reject (m/s^2): the thrust error of a
/// mass error at hover, delta/(1 - delta) g, and the wind's drag on the lightest vehicle.
template <class Scalar>
Scalar matched_position_uncertainty(const VehicleParams<Scalar>& v, const UncertaintyBudget<Scalar>& b) {
  return b.mass / (Scalar(1) - b.mass) * v.gravity + wind_drag_acceleration(v, b);
}

/// Roll/pitch angular acceleration around the hover of the lightest, most inert vehicle of the
/// budget (rad/s^2): each rotor swings by its hover force F_h,i = a_i m (1 - delta_m) g either
/// way, tau = sum |B_axis,i| F_h,i, over I (1 + delta_I). The smaller of roll and pitch.
template <class Scalar>
Scalar hover_attitude_authority(const VehicleParams<Scalar>& v, const UncertaintyBudget<Scalar>& b,
                                const MixerConstants<Scalar>& mixer) {
  const Scalar weight = v.mass * (Scalar(1) - b.mass) * v.gravity;
  Scalar authority[2];
  for (int axis = 0; axis < 2; ++axis) {
    Scalar torque = Scalar(0);
    for (int i = 0; i < 4; ++i) torque += std::fabs(mixer.allocation(axis + 1, i)) * mixer.thrust_share[i] * weight;
    authority[axis] = torque / (v.inertia[axis] * (Scalar(1) + b.inertia));
  }
  return authority[0] < authority[1] ? authority[0] : authority[1];
}

/// Names the first design rule (docs/gain-design.md) the configuration breaks on this vehicle at this
/// control rate and budget, or nullptr. Static strings.
template <class Scalar>
const char* check_design(const VehicleParams<Scalar>& v, const SmcConfig<Scalar>& c, const DesignSpec<Scalar>& spec) {
  if (validate(v) || validate(c)) return "the vehicle or configuration is invalid (validate())";
  if (const char* e = validate(spec)) return e;
  const LoopBandwidths<Scalar> w = loop_bandwidths(v, c, spec.control_rate);
  const Scalar slack = Scalar(1.001);  // the designer's own numbers pass
  if (w.attitude > Scalar(design::motor_fraction) * w.motor * slack) {
    return "attitude bandwidth above half the motor bandwidth (w_a <= w_m / 2): slower attitude gains or faster motors";
  }
  if (w.attitude > Scalar(design::nyquist_fraction) * w.nyquist * slack) {
    return "attitude bandwidth above a tenth of the control rate's Nyquist limit (w_a <= pi f_c / 10): raise the control rate";
  }
  if (w.position * Scalar(design::cascade_ratio) > w.attitude * slack) {
    return "position bandwidth not separated from the attitude's (w_p <= w_a / 2.33)";
  }
  const Scalar b_max = Scalar(1) / (Scalar(1) - spec.budget.mass);
  if (b_max * w.position > Scalar(design::position_gain_limit) * slack) {
    return "position bandwidth too high for the mass budget (w_p / (1 - mass budget) <= 5.7 rad/s)";
  }
  const Scalar f = c.gains.command_filter_frequency;
  if (c.angle_derivatives == DesiredAngleDerivatives::command_filter &&
      (f < Scalar(2) * w.position / slack || f > Scalar(design::filter_ratio) * w.attitude * slack ||
       f > w.motor * slack)) {
    return "command filter frequency outside [2 w_p, min(2 w_a, w_m)]";
  }
  const MixerConstants<Scalar> mixer = MixerConstants<Scalar>::from(v);
  const Scalar yaw_authority = mixer.torque_max[2] / v.inertia[2];
  if (c.gains.k[Channel::psi] > Scalar(design::yaw_authority_fraction) * yaw_authority * slack) {
    return "yaw switching gain above 0.3 of the airframe's yaw authority (k_psi <= 0.3 tau_z,max / Izz)";
  }
  const Scalar authority = hover_attitude_authority(v, spec.budget, mixer);
  for (int i : {Channel::theta, Channel::phi}) {
    if (c.gains.k[i] > Scalar(design::hover_authority_fraction) * authority * slack) {
      return "roll/pitch switching gain above half the authority around the lightest hover of the budget";
    }
  }
  const Scalar matched = matched_position_uncertainty(v, spec.budget);
  for (int i = Channel::x; i <= Channel::z; ++i) {
    const bool integral = c.gains.integral_gain[i] > Scalar(0);
    if (!integral && c.gains.k[i] * slack < matched) {
      return "position switching gain below the matched uncertainty of the budget, and no integral surface";
    }
  }
  if ((c.gains.integral_gain[Channel::z] > Scalar(0) || c.gains.algorithm == SlidingAlgorithm::super_twisting) &&
      c.limits.max_integral_accel * slack < spec.budget.mass / (Scalar(1) - spec.budget.mass) * v.gravity) {
    return "limits.max_integral_accel below the thrust error of the mass budget (delta / (1 - delta) g)";
  }
  return nullptr;
}

/// Names why no flyable configuration can be designed for this vehicle, control rate and budget,
/// or nullptr (docs/gain-design.md, "What the design refuses"): the vehicle's validate(), the
/// spec's ranges, an attitude bandwidth min(w_m / 2, pi f_c / 10) below 3 rad/s (slower, the
/// Crazyflie loses a 1 m circle), a wind budget whose drag needs more than half the tilt
/// limit's acceleration, a budget that leaves the position laws no switching gain, and any
/// rule the designed configuration itself would break (validate(), check_design()).
template <class Scalar>
const char* design_problem(const VehicleParams<Scalar>& v, const DesignSpec<Scalar>& spec);

namespace design {
constexpr double twisting_root_factor = 1.5;      ///< k1 = 1.5 sqrt(C) (Levant 1998) ...
constexpr double twisting_sign_factor = 1.1;      ///< ... and k2 = 1.1 C
constexpr double twisting_position_settle = 6.0;  ///< w_x,y,z reach their disturbance in 6 / w_p
constexpr double twisting_attitude_share = 0.7;   ///< attitude: C at most 0.7 k^2 / Phi
constexpr double twisting_min_horizontal = 0.05;  ///< x, y sized for at least 0.05 g
/// Behind a first-order lag tau, super-twisting with k1 = 1.5 sqrt(C), k2 = 1.1 C keeps a limit
/// cycle of |S| = 0.70 C tau^2 at 0.22 / tau Hz (the normalised loop integrated: docs/gain-design.md),
/// so an error of about 0.5 C tau^3 (m, rad) ...
constexpr double twisting_cycle_error = 0.5;
constexpr double twisting_max_cycle = 1e-3;  ///< ... which C keeps below 1 mm or 1 mrad
}  // namespace design

/// The bandwidths the design places (rad/s), from the vehicle, the control rate and the budget:
/// the rules in this file's header, shared by every controller's design.
template <class Scalar>
struct DesignBandwidths {
  Scalar motor;     ///< w_m
  Scalar attitude;  ///< w_a = min(w_m / 2, pi f_c / 10)
  Scalar position;  ///< w_p = min(w_a / 2.33, 5.7 / b_max)
  Scalar yaw;       ///< w_y = min(w_a, sqrt(k_y))
  Scalar yaw_gain;  ///< k_y: 0.3 of the airframe's yaw acceleration authority (rad/s^2)
};

template <class Scalar>
DesignBandwidths<Scalar> design_bandwidths(const VehicleParams<Scalar>& v, const DesignSpec<Scalar>& spec,
                                           Scalar rotor_speed_gain) {
  DesignBandwidths<Scalar> w;
  w.motor = motor_bandwidth(v, rotor_speed_gain);
  const Scalar nyquist = Scalar(3.14159265358979323846) * spec.control_rate;
  w.attitude = Scalar(design::motor_fraction) * w.motor;
  const Scalar sampled = Scalar(design::nyquist_fraction) * nyquist;
  w.attitude = sampled < w.attitude ? sampled : w.attitude;
  const Scalar b_max = Scalar(1) / (Scalar(1) - spec.budget.mass);
  w.position = w.attitude / Scalar(design::cascade_ratio);
  const Scalar gain_limited = Scalar(design::position_gain_limit) / b_max;
  w.position = gain_limited < w.position ? gain_limited : w.position;
  const MixerConstants<Scalar> mixer = MixerConstants<Scalar>::from(v);
  w.yaw_gain = Scalar(design::yaw_authority_fraction) * mixer.torque_max[2] / v.inertia[2];
  w.yaw = std::sqrt(w.yaw_gain);
  w.yaw = w.attitude < w.yaw ? w.attitude : w.yaw;
  return w;
}

/// Super-twisting gains on the first-order design (docs/gain-design.md, "Super-twisting"): each
/// channel's law is sized for a disturbance rate C with Levant's k1 = 1.5 sqrt(C), k2 = 1.1 C
/// (Automatica 34(3), 1998). Position: w reaches the budget's disturbance D (z: the mass error's
/// thrust error and the wind; x, y: the wind's drag, at least 0.05 g) in 6 / w_p, C = D w_p / 6.
/// Attitude: C = 0.7 k^2 / Phi, the rate at which the first-order law's k crosses its boundary
/// layer, scaled down. Every C is then capped by the limit cycle the law keeps behind the lag of
/// what acts on its channel (Boiko and Fridman, IEEE TAC 50(9), 2005): the rotors and half a
/// control period for z and the angles, the attitude loop as well for x and y. k and Phi are kept:
/// the law keeps the first-order law's linear term k S / Phi; the integral surfaces are removed,
/// w integrates instead.
template <class Scalar>
void design_super_twisting(const VehicleParams<Scalar>& v, const UncertaintyBudget<Scalar>& b, Scalar control_rate,
                           SmcGains<Scalar>& g) {
  g.algorithm = SlidingAlgorithm::super_twisting;
  const Scalar horizontal_floor = Scalar(design::twisting_min_horizontal) * v.gravity;
  const Scalar wind = wind_drag_acceleration(v, b);
  const Scalar horizontal = std::fmax(wind, horizontal_floor);
  const Scalar disturbance[3] = {horizontal, horizontal, matched_position_uncertainty(v, b)};
  const Scalar rotor_lag = Scalar(1) / motor_bandwidth(v, g.rotor_speed_gain) + Scalar(0.5) / control_rate;
  // the attitude loop's time constant: 1 / its slower pole, min(lambda, k / Phi), on roll and pitch
  const auto slower_pole = [&](int c) { return std::fmin(g.lambda[c], g.k[c] / g.boundary_layer[c]); };
  const Scalar attitude_lag = Scalar(1) / std::fmin(slower_pole(Channel::theta), slower_pole(Channel::phi));
  for (int i = 0; i < Channel::count; ++i) {
    Scalar rate = i <= Channel::z ? disturbance[i] * g.lambda[i] / Scalar(design::twisting_position_settle)
                                  : Scalar(design::twisting_attitude_share) * g.k[i] * g.k[i] / g.boundary_layer[i];
    const Scalar lag = i < Channel::z ? rotor_lag + attitude_lag : rotor_lag;
    const Scalar cap = Scalar(design::twisting_max_cycle) / (Scalar(design::twisting_cycle_error) * lag * lag * lag);
    rate = rate < cap ? rate : cap;
    g.twisting_root_gain[i] = Scalar(design::twisting_root_factor) * std::sqrt(rate);
    g.twisting_sign_gain[i] = Scalar(design::twisting_sign_factor) * rate;
    g.integral_gain[i] = Scalar(0);
  }
}

/// A configuration for this vehicle, control rate and budget by the rules above: the rigid-body
/// extraction, the command filter, integral surfaces on x, y and z, the position reference model.
template <class Scalar>
SmcConfig<Scalar> design_config(const VehicleParams<Scalar>& v, const DesignSpec<Scalar>& spec) {
  SmcConfig<Scalar> c;
  c.extraction = AttitudeExtraction::rigid_body;
  c.angle_derivatives = DesiredAngleDerivatives::command_filter;
  c.integral_thrust_scaling = true;
  SmcGains<Scalar>& g = c.gains;
  const DesignBandwidths<Scalar> w = design_bandwidths(v, spec, g.rotor_speed_gain);
  const Scalar motor = w.motor, attitude = w.attitude, position = w.position, yaw = w.yaw, yaw_gain = w.yaw_gain;
  const MixerConstants<Scalar> mixer = MixerConstants<Scalar>::from(v);

  const Scalar matched = matched_position_uncertainty(v, spec.budget);
  const Scalar position_k = Scalar(design::switching_margin) * matched;
  // rad/s^2: w_a^2, but at most half the roll/pitch acceleration the rotors give around the
  // lightest vehicle's hover (each rotor swinging between 0 and twice its hover force)
  const Scalar attitude_k_max =
      Scalar(design::hover_authority_fraction) * hover_attitude_authority(v, spec.budget, mixer);
  const Scalar attitude_k = attitude * attitude < attitude_k_max ? attitude * attitude : attitude_k_max;
  const Scalar yaw_k = yaw_gain < yaw * yaw ? yaw_gain : yaw * yaw;
  for (int i = Channel::x; i <= Channel::z; ++i) {
    g.lambda[i] = position;
    g.k[i] = position_k;
    g.boundary_layer[i] = position_k / position;
    g.integral_gain[i] = position * position / Scalar(4);  // (s + w_p/2)^2 with the surface's slope
  }
  g.lambda[Channel::psi] = yaw;
  g.k[Channel::psi] = yaw_k;
  g.boundary_layer[Channel::psi] = yaw_k / (Scalar(2) * yaw);
  for (int i : {Channel::theta, Channel::phi}) {
    g.lambda[i] = attitude;
    g.k[i] = attitude_k;
    g.boundary_layer[i] = attitude_k / (Scalar(2) * attitude);
  }
  g.switching = SwitchingFunction::saturation;
  // 2 w_a, below the motor bandwidth, at most 5 w_p (faster, the 0.68 kg preset at mass -50 %
  // and 100 Hz diverges): the filter smooths the desired tilt for its derivatives; its lag is led
  // on the setpoint's acceleration (reference model) and the rotors' drag is fed forward, each for
  // what it is (docs/gain-design.md)
  Scalar filter = Scalar(design::filter_ratio) * attitude;
  filter = motor < filter ? motor : filter;
  const Scalar position_limited = Scalar(design::filter_position_ratio) * position;
  g.command_filter_frequency = position_limited < filter ? position_limited : filter;
  c.rotor_drag_feedforward = true;
  c.limits.max_integral_accel =
      Scalar(1.3) * (spec.budget.mass / (Scalar(1) - spec.budget.mass) * v.gravity) + Scalar(0.5);
  // the approach to a new setpoint: twice the position loop's speed, with under half the
  // horizontal acceleration of the tilt limit, the rest left to the laws and the setpoint's own
  ReferenceModelParams<Scalar>& r = c.reference_model;
  r.bandwidth = Scalar(design::reference_position_ratio) * position;
  r.max_accel = Scalar(design::reference_tilt_share) * v.gravity * std::tan(c.limits.max_tilt);
  r.max_speed = Scalar(2) * r.max_accel / r.bandwidth;   // (w_r/2) V = A: its braking stays within A
  r.lead_time = Scalar(2) / g.command_filter_frequency;  // the filter's low-frequency lag
  // the drag the model lacks, learnt along the path (controller.hpp, adapt_drag)
  const Scalar modelled_drag_rate = Scalar(4) * v.rotor.rotor_drag_coeff * hover_rotor_speed(v) / v.mass;
  c.drag_adaptation_gain = Scalar(design::drag_adaptation_gain);
  c.max_drag_adaptation = Scalar(2) * modelled_drag_rate > Scalar(0.5) ? Scalar(2) * modelled_drag_rate : Scalar(0.5);
  if (spec.algorithm == SlidingAlgorithm::super_twisting) design_super_twisting(v, spec.budget, spec.control_rate, g);
  return c;
}

template <class Scalar>
const char* design_problem(const VehicleParams<Scalar>& v, const DesignSpec<Scalar>& spec) {
  if (const char* e = validate(v)) return e;
  if (const char* e = validate(spec)) return e;
  const Scalar floor = Scalar(design::min_attitude_bandwidth);
  if (Scalar(design::nyquist_fraction) * Scalar(3.14159265358979323846) * spec.control_rate < floor) {
    return "design: the control rate allows an attitude bandwidth pi f_c / 10 below 3 rad/s, the slowest the design "
           "flies: a control rate of at least 9.55 Hz";
  }
  if (Scalar(design::motor_fraction) * motor_bandwidth(v, SmcGains<Scalar>{}.rotor_speed_gain) < floor) {
    return "design: the motors allow an attitude bandwidth w_m / 2 below 3 rad/s, the slowest the design flies: "
           "faster motors (first order: time_constant at most 0.167 s)";
  }
  const Scalar tilt_accel = v.gravity * std::tan(SmcLimits<Scalar>{}.max_tilt);
  if (wind_drag_acceleration(v, spec.budget) > Scalar(design::wind_tilt_share) * tilt_accel) {
    return "design: the wind budget's drag on the lightest vehicle needs more than half the acceleration the tilt "
           "limit gives (g tan(max_tilt) / 2): a smaller budget.wind_speed";
  }
  if (!(matched_position_uncertainty(v, spec.budget) > Scalar(0))) {
    return "design: budget.mass and budget.wind_speed of 0 leave the position laws no switching gain: give the "
           "uncertainty the gains must cover";
  }
  const SmcConfig<Scalar> c = design_config(v, spec);
  if (const char* e = validate(c)) return e;
  return check_design(v, c, spec);
}

namespace presets {
/// The Crazyflie 2.x preset's configuration: designed at `control_rate` (the firmware's 500 Hz by
/// default) for mass +-50 %, inertia +-30 % and 2 m/s of wind.
template <class Scalar>
SmcConfig<Scalar> crazyflie_config(Scalar control_rate = Scalar(500)) {
  DesignSpec<Scalar> spec;
  spec.control_rate = control_rate;
  return design_config(crazyflie<Scalar>(), spec);
}
/// The same for the 0.68 kg preset.
template <class Scalar>
SmcConfig<Scalar> hummingbird_config(Scalar control_rate = Scalar(500)) {
  DesignSpec<Scalar> spec;
  spec.control_rate = control_rate;
  return design_config(hummingbird<Scalar>(), spec);
}
}  // namespace presets

}  // namespace quadsmc
