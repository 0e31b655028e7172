// quadsmc: the controller's configuration: the gains of the six laws and the choices the paper
// leaves open (tuning), the safety limits and plausibility bounds (limits), their valid ranges,
// and the paper's presets.
#pragma once

#include <cstdint>

#include "quadsmc/control/attitude_extraction.hpp"
#include "quadsmc/control/command_filter.hpp"
#include "quadsmc/control/reference_model.hpp"
#include "quadsmc/control/sliding_law.hpp"
#include "quadsmc/core/range.hpp"
#include "quadsmc/core/types.hpp"

namespace quadsmc {

/// Channel order of gains and surfaces: x, y, z, psi, theta, phi (eq. (25)).
struct Channel {
  enum : int { x = 0, y, z, psi, theta, phi, count };
};

/// Tuning: the gains of the six laws, surfaces S = edot + lambda e with e = reference - measured,
/// and of the two loops the paper leaves open (command filter, rotor speed loop).
template <class Scalar>
struct SmcGains {
  Vector6<Scalar> lambda;          ///< lambda_1..6, surface slopes (1/s)
  Vector6<Scalar> k;               ///< k_1..6, switching gains: m/s^2 (x, y, z), rad/s^2 (psi, theta, phi)
  Vector6<Scalar> boundary_layer;  ///< Phi_1..6, half-width of sat/tanh: m/s (x, y, z), rad/s (angles)
  /// lambda_I,1..6 of an integral sliding surface S = edot + lambda e + lambda_I int(e) (1/s^2).
  /// 0 (the default) is the paper's law. With a boundary layer a constant disturbance d
  /// leaves e = Phi d / (k lambda); the integral removes it (see docs/gain-design.md).
  Vector6<Scalar> integral_gain = Vector6<Scalar>::Zero();
  SwitchingFunction switching = SwitchingFunction::saturation;
  /// The law on every surface: eq. (25) (k, Phi, switching, lambda_I) or super-twisting (k1, k2).
  SlidingAlgorithm algorithm = SlidingAlgorithm::first_order;
  /// k1 of super-twisting, the gain of |S|^(1/2) sign(S): (m/s)^(1/2)/s (x, y, z), rad^(1/2)/s^(3/2) (angles).
  Vector6<Scalar> twisting_root_gain = Vector6<Scalar>::Zero();
  /// k2 of super-twisting, the rate of w: m/s^3 (x, y, z), rad/s^3 (angles). |w| <= limits.max_integral_accel.
  Vector6<Scalar> twisting_sign_gain = Vector6<Scalar>::Zero();
  Scalar command_filter_frequency = Scalar(50);  ///< natural frequency of the command filter (rad/s)
  Scalar rotor_speed_gain = Scalar(40);          ///< rotor speed loop bandwidth when speeds are measured (1/s)

  template <class Other>
  SmcGains<Other> cast() const {
    return {lambda.template cast<Other>(),
            k.template cast<Other>(),
            boundary_layer.template cast<Other>(),
            integral_gain.template cast<Other>(),
            switching,
            algorithm,
            twisting_root_gain.template cast<Other>(),
            twisting_sign_gain.template cast<Other>(),
            Other(command_filter_frequency),
            Other(rotor_speed_gain)};
  }
};

/// Safety limits and the plausibility bounds of the inputs.
template <class Scalar>
struct SmcLimits {
  Scalar max_tilt = Scalar(0.6);            ///< bound on desired roll/pitch tilt (rad)
  Scalar min_vertical_accel = Scalar(2.0);  ///< lower bound on U_z, against commanded free fall (m/s^2)
  Scalar min_thrust_cosine = Scalar(0.5);   ///< below this cos(theta)cos(phi), thrust ramps to 0 (-)
  Scalar max_dt = Scalar(0.1);              ///< a longer controller period is refused (s)
  Scalar max_integral_accel = Scalar(3);    ///< anti-windup: |lambda_I int(e)| bound, m/s^2 or rad/s^2
  // The tracking envelope: beyond it status_tracking_lost is set (the output is unchanged).
  Scalar max_tracking_error = Scalar(2);   ///< |setpoint position - position| (m)
  Scalar max_tracking_tilt = Scalar(1.2);  ///< tilt of the body from the vertical, acos(cos(theta) cos(phi)) (rad)
  // Beyond these a state is refused as a sensor fault and a setpoint is replaced by the last
  // valid one. They also keep every law far from overflow.
  Scalar max_position = Scalar(1e5);  ///< |x|, |y|, |z| and setpoint positions (m)
  Scalar max_speed = Scalar(1e3);     ///< velocities and setpoint velocities (m/s), setpoint accelerations (m/s^2)
  Scalar max_angle = Scalar(1e4);     ///< |psi|, |theta|, |phi| and setpoint yaw (rad): many turns allowed
  Scalar max_rate = Scalar(1e3);      ///< Euler rates, setpoint yaw rate (rad/s) and yaw acceleration (rad/s^2)

  template <class Other>
  SmcLimits<Other> cast() const {
    return {Other(max_tilt),           Other(min_vertical_accel), Other(min_thrust_cosine), Other(max_dt),
            Other(max_integral_accel), Other(max_tracking_error), Other(max_tracking_tilt), Other(max_position),
            Other(max_speed),          Other(max_angle),          Other(max_rate)};
  }
};

template <class Scalar>
struct SmcConfig {
  SmcGains<Scalar> gains;
  SmcLimits<Scalar> limits;
  /// rigid_body for every physical vehicle; paper_model only for the paper's plant of eq. (1),
  /// whose tilt signs differ from a ZYX rigid body's (docs/gain-design.md).
  AttitudeExtraction extraction = AttitudeExtraction::rigid_body;
  DesiredAngleDerivatives angle_derivatives = DesiredAngleDerivatives::command_filter;
  /// Adds the rotors' drag at the reference velocity, 4 c_h w_h v_ref / m, to the horizontal
  /// acceleration command (the drag-aware feed-forward of Faessler et al.). Acts only when the
  /// vehicle's rotor.rotor_drag_coeff > 0. Off by default (docs/gain-design.md, "Designed gains").
  bool rotor_drag_feedforward = false;
  /// Removes the command filter's low-frequency lag of 2/wn from the desired roll and pitch:
  /// angle + (2/wn) rate, rate + (2/wn) accel. Off by default and in the designed configurations
  /// (docs/gain-design.md). With it, theta_ref and phi_ref may pass limits.max_tilt by (2/wn) times the
  /// filter's rate: OutputBounds' desired-tilt invariant holds with it off.
  bool command_filter_lead = false;
  /// Reads the z integral as a thrust error (mass, kf, battery) and scales u_x, u_y by it, so that
  /// a mass error leaves no horizontal gain error (needs gains.integral_gain[z] > 0 and sat).
  /// On in the designed configurations; off in the paper's presets.
  bool integral_thrust_scaling = false;
  /// The position laws track this model's approach to the setpoint instead of the setpoint
  /// (reference_model.hpp). Off (bandwidth 0) by default and in the paper's presets; designed
  /// from the vehicle in design_config().
  ReferenceModelParams<Scalar> reference_model;
  /// gamma of the horizontal drag adaptation (1/m^2): a drag rate theta (1/s) learnt as
  /// theta' = gamma (S_x v_d,x + S_y v_d,y), theta v_d added to u_x, u_y (docs/gain-design.md,
  /// "Drag adaptation"). 0: off.
  Scalar drag_adaptation_gain = Scalar(0);
  /// |theta| at most this (1/s).
  Scalar max_drag_adaptation = Scalar(1);

  template <class Other>
  SmcConfig<Other> cast() const {
    return {gains.template cast<Other>(),
            limits.template cast<Other>(),
            extraction,
            angle_derivatives,
            rotor_drag_feedforward,
            command_filter_lead,
            integral_thrust_scaling,
            reference_model.template cast<Other>(),
            Other(drag_adaptation_gain),
            Other(max_drag_adaptation)};
  }
};

/// The valid range of every field; validate() and quad_sim both read them. The bounds keep
/// every product of the laws far from overflow, even in float.
namespace ranges {
// gains
constexpr Range lambda = positive(1e4), command_filter_frequency = positive(1e4);
constexpr Range switching_gain = non_negative(1e4), integral_gain = non_negative(1e4),
                rotor_speed_gain = non_negative(1e4);
constexpr Range twisting_root_gain = non_negative(1e4), twisting_sign_gain = non_negative(1e6);
constexpr Range boundary_layer = {1e-6, 1e4, false, false};
// limits
// max_tilt from 1 mrad: below, the command filter's rounding (subnormal numbers) could pass it
constexpr Range max_tilt = {1e-3, 1.5, false, true}, min_thrust_cosine = positive(1), max_dt = positive(1e9);
// U_z >= min_vertical_accel: its square must not underflow, even in float (the desired tilt divides by it)
constexpr Range min_vertical_accel = {1e-3, 1e9, false, false}, max_integral_accel = non_negative(1e4);
constexpr Range max_tracking_error = positive(1e6), max_tracking_tilt = {0, 3.1416, true, false};
constexpr Range max_position = positive(1e7), max_speed = positive(1e5), max_angle = positive(1e6),
                max_rate = positive(1e5);
// reference model
constexpr Range reference_bandwidth = non_negative(1e4), reference_max_accel = positive(1e4),
                reference_max_speed = positive(1e4), reference_lead_time = non_negative(10);
// drag adaptation
constexpr Range drag_adaptation_gain = non_negative(1e3), max_drag_adaptation = non_negative(1e3);
}  // namespace ranges

/// Names the first invalid gain, or nullptr.
template <class Scalar>
const char* validate(const SmcGains<Scalar>& g) {
  for (int i = 0; i < Channel::count; ++i) {
    if (!ranges::lambda.contains(g.lambda[i])) return "gains.lambda must be in (0, 1e4]";
    if (!ranges::switching_gain.contains(g.k[i])) return "gains.k must be in [0, 1e4]";
    if (!ranges::boundary_layer.contains(g.boundary_layer[i])) return "gains.boundary_layer must be in [1e-6, 1e4]";
    if (!ranges::integral_gain.contains(g.integral_gain[i])) return "gains.integral_gain must be in [0, 1e4]";
    if (!ranges::twisting_root_gain.contains(g.twisting_root_gain[i])) {
      return "gains.twisting_root_gain must be in [0, 1e4]";
    }
    if (!ranges::twisting_sign_gain.contains(g.twisting_sign_gain[i])) {
      return "gains.twisting_sign_gain must be in [0, 1e6]";
    }
  }
  if (g.algorithm != SlidingAlgorithm::first_order && g.algorithm != SlidingAlgorithm::super_twisting) {
    return "gains.algorithm must be first_order or super_twisting";
  }
  if (g.algorithm == SlidingAlgorithm::super_twisting && (g.integral_gain.array() > Scalar(0)).any()) {
    return "gains.integral_gain must be 0 with the super-twisting law (its w term integrates)";
  }
  if (!ranges::command_filter_frequency.contains(g.command_filter_frequency)) {
    return "gains.command_filter_frequency must be in (0, 1e4] rad/s";
  }
  if (!ranges::rotor_speed_gain.contains(g.rotor_speed_gain)) return "gains.rotor_speed_gain must be in [0, 1e4] 1/s";
  return nullptr;
}

/// Names the first invalid plausibility bound of the inputs, or nullptr.
template <class Scalar>
const char* validate_input_bounds(const SmcLimits<Scalar>& l) {
  if (!ranges::max_position.contains(l.max_position)) return "limits.max_position must be in (0, 1e7] m";
  if (!ranges::max_speed.contains(l.max_speed)) return "limits.max_speed must be in (0, 1e5] m/s";
  if (!ranges::max_angle.contains(l.max_angle)) return "limits.max_angle must be in (0, 1e6] rad";
  if (!ranges::max_rate.contains(l.max_rate)) return "limits.max_rate must be in (0, 1e5] rad/s";
  return nullptr;
}

/// Names the first invalid limit, or nullptr.
template <class Scalar>
const char* validate(const SmcLimits<Scalar>& l) {
  if (!ranges::max_tilt.contains(l.max_tilt)) return "limits.max_tilt must be in [0.001, 1.5) rad";
  if (!ranges::min_vertical_accel.contains(l.min_vertical_accel)) {
    return "limits.min_vertical_accel must be in [1e-3, 1e9] m/s^2";
  }
  if (!ranges::min_thrust_cosine.contains(l.min_thrust_cosine)) return "limits.min_thrust_cosine must be in (0, 1]";
  if (!ranges::max_dt.contains(l.max_dt)) return "limits.max_dt must be in (0, 1e9] s";
  if (!ranges::max_integral_accel.contains(l.max_integral_accel)) {
    return "limits.max_integral_accel must be in [0, 1e4]";
  }
  if (!ranges::max_tracking_error.contains(l.max_tracking_error))
    return "limits.max_tracking_error must be in (0, 1e6] m";
  if (!ranges::max_tracking_tilt.contains(l.max_tracking_tilt))
    return "limits.max_tracking_tilt must be in (0, 3.1416] rad";
  return validate_input_bounds(l);
}

/// Names the first invalid parameter of the reference model, or nullptr.
template <class Scalar>
const char* validate(const ReferenceModelParams<Scalar>& r) {
  if (!ranges::reference_bandwidth.contains(r.bandwidth)) return "reference_model.bandwidth must be in [0, 1e4] rad/s";
  if (!ranges::reference_max_accel.contains(r.max_accel)) return "reference_model.max_accel must be in (0, 1e4] m/s^2";
  if (!ranges::reference_max_speed.contains(r.max_speed)) return "reference_model.max_speed must be in (0, 1e4] m/s";
  if (!ranges::reference_lead_time.contains(r.lead_time)) return "reference_model.lead_time must be in [0, 10] s";
  return nullptr;
}

/// Names the first invalid entry of a controller configuration, or nullptr.
template <class Scalar>
const char* validate(const SmcConfig<Scalar>& c) {
  if (const char* error = validate(c.gains)) return error;
  if (const char* error = validate(c.reference_model)) return error;
  if (!ranges::drag_adaptation_gain.contains(c.drag_adaptation_gain))
    return "drag_adaptation_gain must be in [0, 1e3] 1/m^2";
  if (!ranges::max_drag_adaptation.contains(c.max_drag_adaptation))
    return "max_drag_adaptation must be in [0, 1e3] 1/s";
  return validate(c.limits);
}

namespace presets {
/// Gains tuned on the paper's vehicle for the paper's circle with the DC rotors in the
/// loop (docs/gain-design.md: how they were chosen, what they achieve, where they stop working).
/// Cascade: position (k/Phi = 4/s, lambda 3/s) slower than attitude (k/Phi = 16/s,
/// lambda 8/s), slower than the rotor speed loop (40/s). Yaw is gentle: the yaw torque
/// authority of this airframe is small (about 1.5 rad/s^2).
template <class Scalar>
SmcGains<Scalar> paper_gains() {
  SmcGains<Scalar> g;
  //          x          y          z          psi        theta      phi
  g.lambda << Scalar(3), Scalar(3), Scalar(3), Scalar(5), Scalar(8), Scalar(8);
  g.k << Scalar(2), Scalar(2), Scalar(2), Scalar(4), Scalar(16), Scalar(16);
  g.boundary_layer << Scalar(0.5), Scalar(0.5), Scalar(0.5), Scalar(0.5), Scalar(1), Scalar(1);
  g.switching = SwitchingFunction::saturation;
  return g;
}
/// paper_gains() with an integral surface on z and k_3 = 4: holds altitude against a mass
/// error (the boundary layer alone leaves e_z = Phi_3 (m_true/m - 1) g / (k_3 lambda_3), 8 cm
/// for +10 % at paper_gains). Horizontal integrals remove a wind offset too, at the cost of
/// a slower start transient, so they are left at 0 here (docs/gain-design.md has the figures).
template <class Scalar>
SmcGains<Scalar> robust_gains() {
  SmcGains<Scalar> g = paper_gains<Scalar>();
  g.integral_gain[Channel::z] = Scalar(2);
  g.k[Channel::z] = Scalar(4);
  return g;
}
template <class Scalar>
SmcConfig<Scalar> paper_config(AttitudeExtraction extraction = AttitudeExtraction::paper_model) {
  SmcConfig<Scalar> c;
  c.gains = paper_gains<Scalar>();
  c.extraction = extraction;
  return c;
}
}  // namespace presets

}  // namespace quadsmc
