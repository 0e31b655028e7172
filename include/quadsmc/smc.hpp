// quadsmc: the sliding-mode controller of the paper, eqs. (15)-(34), as corrected in
// MODEL.md. Tracks x, y, z and yaw; deduces the desired roll and pitch.
// Firmware-facing: no allocation, no exceptions, no virtual calls, no I/O, no globals.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "quadsmc/kinematics.hpp"
#include "quadsmc/math.hpp"
#include "quadsmc/params.hpp"
#include "quadsmc/rotors.hpp"
#include "quadsmc/state.hpp"

namespace quadsmc {

/// Channel order of gains and surfaces: x, y, z, psi, theta, phi (eq. (25)).
struct Channel {
  enum : int { x = 0, y, z, psi, theta, phi, count };
};

/// Gains of the six laws. Surfaces S = edot + lambda e with e = reference - measured.
template <class Scalar>
struct SmcGains {
  Vector6<Scalar> lambda;          ///< lambda_1..6, surface slopes (1/s)
  Vector6<Scalar> k;               ///< k_1..6, switching gains: m/s^2 (x, y, z), rad/s^2 (psi, theta, phi)
  Vector6<Scalar> boundary_layer;  ///< Phi_1..6, half-width of sat/tanh: m/s (x, y, z), rad/s (angles)
  /// lambda_I,1..6 of an integral sliding surface S = edot + lambda e + lambda_I int(e) (1/s^2).
  /// 0 (the default) is the paper's law. With a boundary layer a constant disturbance d
  /// leaves e = Phi d / (k lambda); the integral removes it (see data/README.md).
  Vector6<Scalar> integral = Vector6<Scalar>::Zero();
  SwitchingFunction switching = SwitchingFunction::saturation;

  template <class Other>
  SmcGains<Other> cast() const {
    return {lambda.template cast<Other>(), k.template cast<Other>(), boundary_layer.template cast<Other>(),
            integral.template cast<Other>(), switching};
  }
};

/// How the desired roll and pitch are deduced from the position laws.
enum class AttitudeExtraction : std::uint8_t {
  paper_model,  ///< eqs. (33)-(34), corrected: for the paper model's eq. (1), yaw-free
  rigid_body,   ///< from u R e3 = m (u_x, u_y, U_z), with yaw: for the rigid-body model
};

/// How the derivatives of the desired roll and pitch are obtained (the paper is silent).
enum class DesiredAngleDerivatives : std::uint8_t {
  zero,            ///< thetadot_d = thetadd_d = 0: the attitude law treats them as disturbances
  command_filter,  ///< a critically damped 2nd-order filter whose output and derivatives are the reference
};

/// Safety limits and the parts of the controller the paper leaves open.
template <class Scalar>
struct SmcLimits {
  Scalar max_tilt = Scalar(0.6);                  ///< bound on desired roll/pitch tilt (rad)
  Scalar min_vertical_accel = Scalar(2.0);        ///< lower bound on U_z, against commanded free fall (m/s^2)
  Scalar min_thrust_cosine = Scalar(0.5);         ///< below this cos(theta)cos(phi), thrust ramps to 0 (-)
  Scalar command_filter_frequency = Scalar(50);   ///< natural frequency of the command filter (rad/s)
  Scalar rotor_speed_gain = Scalar(40);           ///< rotor speed loop bandwidth when speeds are measured (1/s)
  Scalar max_dt = Scalar(0.1);                    ///< a longer controller period is refused (s)
  Scalar max_integral_accel = Scalar(3);          ///< anti-windup: |lambda_I int(e)| bound, m/s^2 or rad/s^2
  // Plausibility bounds of the inputs: beyond them a state is refused as a sensor fault and a
  // setpoint is replaced by the last valid one. They also keep every law far from overflow.
  Scalar max_position = Scalar(1e5);    ///< |x|, |y|, |z| and setpoint positions (m)
  Scalar max_speed = Scalar(1e3);       ///< velocities and setpoint velocities (m/s), setpoint accelerations (m/s^2)
  Scalar max_angle = Scalar(1e4);       ///< |psi|, |theta|, |phi| and setpoint yaw (rad): many turns allowed
  Scalar max_rate = Scalar(1e3);        ///< Euler rates, setpoint yaw rate (rad/s) and yaw acceleration (rad/s^2)

  template <class Other>
  SmcLimits<Other> cast() const {
    return {Other(max_tilt),         Other(min_vertical_accel), Other(min_thrust_cosine),
            Other(command_filter_frequency), Other(rotor_speed_gain), Other(max_dt),
            Other(max_integral_accel), Other(max_position), Other(max_speed), Other(max_angle), Other(max_rate)};
  }
};

template <class Scalar>
struct SmcConfig {
  SmcGains<Scalar> gains;
  SmcLimits<Scalar> limits;
  AttitudeExtraction extraction = AttitudeExtraction::paper_model;
  DesiredAngleDerivatives angle_derivatives = DesiredAngleDerivatives::command_filter;

  template <class Other>
  SmcConfig<Other> cast() const {
    return {gains.template cast<Other>(), limits.template cast<Other>(), extraction, angle_derivatives};
  }
};

namespace presets {
/// Gains tuned on the paper's vehicle for the paper's circle with the DC rotors in the
/// loop (data/README.md: how they were chosen, what they achieve, where they stop working).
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
/// a slower start transient, so they are left at 0 here (data/README.md has the figures).
template <class Scalar>
SmcGains<Scalar> robust_gains() {
  SmcGains<Scalar> g = paper_gains<Scalar>();
  g.integral[Channel::z] = Scalar(2);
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

/// Names the first invalid entry of a controller configuration, or nullptr.
template <class Scalar>
const char* validate(const SmcConfig<Scalar>& c) {
  using std::isfinite;
  // Bounds keep every product of the laws far from overflow, even in float.
  const Scalar big = Scalar(1e4);
  for (int i = 0; i < Channel::count; ++i) {
    if (!(isfinite(c.gains.lambda[i]) && c.gains.lambda[i] > Scalar(0) && c.gains.lambda[i] <= big)) return "gains.lambda must be in (0, 1e4]";
    if (!(isfinite(c.gains.k[i]) && c.gains.k[i] >= Scalar(0) && c.gains.k[i] <= big)) return "gains.k must be in [0, 1e4]";
    if (!(isfinite(c.gains.boundary_layer[i]) && c.gains.boundary_layer[i] >= Scalar(1e-6) && c.gains.boundary_layer[i] <= big)) return "gains.boundary_layer must be in [1e-6, 1e4]";
    if (!(isfinite(c.gains.integral[i]) && c.gains.integral[i] >= Scalar(0) && c.gains.integral[i] <= big)) return "gains.integral must be in [0, 1e4]";
  }
  const SmcLimits<Scalar>& l = c.limits;
  if (!(isfinite(l.max_tilt) && l.max_tilt > Scalar(0) && l.max_tilt < Scalar(1.5))) return "limits.max_tilt must be in (0, 1.5) rad";
  if (!(isfinite(l.min_vertical_accel) && l.min_vertical_accel > Scalar(0))) return "limits.min_vertical_accel must be finite and > 0";
  if (!(isfinite(l.min_thrust_cosine) && l.min_thrust_cosine > Scalar(0) && l.min_thrust_cosine <= Scalar(1))) return "limits.min_thrust_cosine must be in (0, 1]";
  if (!(isfinite(l.command_filter_frequency) && l.command_filter_frequency > Scalar(0))) return "limits.command_filter_frequency must be finite and > 0";
  if (!(isfinite(l.rotor_speed_gain) && l.rotor_speed_gain >= Scalar(0))) return "limits.rotor_speed_gain must be finite and >= 0";
  if (!(isfinite(l.max_dt) && l.max_dt > Scalar(0))) return "limits.max_dt must be finite and > 0";
  if (!(isfinite(l.max_integral_accel) && l.max_integral_accel >= Scalar(0) && l.max_integral_accel <= big)) return "limits.max_integral_accel must be in [0, 1e4]";
  if (!(isfinite(l.command_filter_frequency) && l.command_filter_frequency <= big)) return "limits.command_filter_frequency must be <= 1e4";
  if (!(isfinite(l.rotor_speed_gain) && l.rotor_speed_gain <= big)) return "limits.rotor_speed_gain must be <= 1e4";
  if (!(isfinite(l.max_position) && l.max_position > Scalar(0) && l.max_position <= Scalar(1e7))) return "limits.max_position must be in (0, 1e7]";
  if (!(isfinite(l.max_speed) && l.max_speed > Scalar(0) && l.max_speed <= Scalar(1e5))) return "limits.max_speed must be in (0, 1e5]";
  if (!(isfinite(l.max_angle) && l.max_angle > Scalar(0) && l.max_angle <= Scalar(1e6))) return "limits.max_angle must be in (0, 1e6]";
  if (!(isfinite(l.max_rate) && l.max_rate > Scalar(0) && l.max_rate <= Scalar(1e5))) return "limits.max_rate must be in (0, 1e5]";
  return nullptr;
}

/// Reference for x, y, z and yaw, with the derivatives the laws use (inertial frame, z up).
template <class Scalar>
struct Setpoint {
  Vector3<Scalar> position = Vector3<Scalar>::Zero();      ///< (m)
  Vector3<Scalar> velocity = Vector3<Scalar>::Zero();      ///< (m/s)
  Vector3<Scalar> acceleration = Vector3<Scalar>::Zero();  ///< (m/s^2)
  Scalar yaw = Scalar(0);                                  ///< psi_d (rad), any number of turns
  Scalar yaw_rate = Scalar(0);                             ///< (rad/s)
  Scalar yaw_accel = Scalar(0);                            ///< (rad/s^2)
};

/// Status bits of one update. 0 means the laws ran as written.
enum ControlStatus : std::uint32_t {
  status_ok = 0,
  status_config_invalid = 1u << 0,         ///< the configuration or vehicle failed validate(): safe output
  status_state_nonfinite = 1u << 1,        ///< NaN or infinity in the state: safe output
  status_setpoint_nonfinite = 1u << 2,     ///< NaN or infinity in the setpoint: last valid setpoint held
  status_dt_invalid = 1u << 3,             ///< dt not in (0, max_dt]: command filter frozen
  status_tilt_limited = 1u << 4,           ///< desired tilt clamped to max_tilt
  status_vertical_accel_limited = 1u << 5, ///< U_z raised to min_vertical_accel (commanded free fall)
  status_thrust_tilt_limited = 1u << 6,    ///< cos(theta)cos(phi) < min_thrust_cosine: thrust ramped down
  status_attitude_singular = 1u << 7,      ///< |cos(theta)| tiny: the Euler-angle model's gimbal lock
  status_thrust_saturated = 1u << 8,       ///< mixer changed the collective thrust
  status_roll_pitch_saturated = 1u << 9,   ///< mixer reduced roll/pitch torque
  status_yaw_saturated = 1u << 10,         ///< mixer reduced yaw torque
  status_rotor_feedback_invalid = 1u << 11,  ///< measured rotor speeds not finite or beyond 2 w_max: feed-forward voltages used
  status_internal_nonfinite = 1u << 12,    ///< a law overflowed: safe output
  status_state_out_of_range = 1u << 13,    ///< finite state beyond the plausibility limits: safe output
  status_setpoint_out_of_range = 1u << 14, ///< finite setpoint beyond the limits: last valid one held
};

/// Status bits after which the output is the safe fallback rather than the laws' result.
constexpr std::uint32_t status_fallback_mask =
    status_config_invalid | status_state_nonfinite | status_internal_nonfinite | status_state_out_of_range;

template <class Scalar>
struct ControlOutput {
  Scalar thrust = Scalar(0);                             ///< u the rotor speeds below produce (N)
  Vector3<Scalar> torque = Vector3<Scalar>::Zero();      ///< tau_b they produce (N m)
  Scalar thrust_request = Scalar(0);                     ///< u asked by the laws, before the mixer (N)
  Vector3<Scalar> torque_request = Vector3<Scalar>::Zero();  ///< tau_b asked, before the mixer (N m)
  Vector4<Scalar> rotor_speed = Vector4<Scalar>::Zero(); ///< commanded w_i (rad/s)
  Vector4<Scalar> voltage = Vector4<Scalar>::Zero();     ///< commanded V_i in [0, V_max] (V)
  Vector6<Scalar> surface = Vector6<Scalar>::Zero();     ///< S_x, S_y, S_z, S_psi, S_theta, S_phi
  Vector3<Scalar> accel_command = Vector3<Scalar>::Zero();   ///< (u_x, u_y, U_z) of eq. (25) (m/s^2)
  Vector3<Scalar> angular_accel_command = Vector3<Scalar>::Zero();  ///< tau~ = (psidd, thetadd, phidd) (rad/s^2)
  Scalar theta_ref = Scalar(0);                          ///< desired pitch used by the attitude law (rad)
  Scalar phi_ref = Scalar(0);                            ///< desired roll used by the attitude law (rad)
  std::uint32_t status = status_ok;                      ///< ControlStatus bits

  bool is_fallback() const { return (status & status_fallback_mask) != 0; }

  /// Back to the default values, in place.
  void clear() {
    thrust = thrust_request = theta_ref = phi_ref = Scalar(0);
    torque.setZero();
    torque_request.setZero();
    rotor_speed.setZero();
    voltage.setZero();
    surface.setZero();
    accel_command.setZero();
    angular_accel_command.setZero();
    status = status_ok;
  }
};

/// The sliding-mode controller. One update() per control tick.
template <class Scalar>
class SlidingModeController {
 public:
  SlidingModeController(const VehicleParams<Scalar>& vehicle, const SmcConfig<Scalar>& config)
      : vehicle_(vehicle), config_(config) {
    config_error_ = validate(vehicle_);
    if (config_error_ == nullptr) config_error_ = validate(config_);
    if (config_error_ == nullptr) {
      using std::tan;
      // constants of the hot path, computed once
      const Scalar force_max = max_rotor_force(vehicle_.rotor);
      roll_pitch_max_ = vehicle_.arm_length * force_max;
      yaw_max_ = Scalar(2) * vehicle_.rotor.drag_coeff / vehicle_.rotor.thrust_coeff * force_max;
      tan_max_tilt_ = tan(config_.limits.max_tilt);
      const SmcLimits<Scalar>& l = config_.limits;
      position_bound_ = Check::bound(l.max_position);
      speed_bound_ = Check::bound(l.max_speed);
      angle_bound_ = Check::bound(l.max_angle);
      rate_bound_ = Check::bound(l.max_rate);
      rotor_speed_bound_ = Check::bound(Scalar(2) * max_rotor_speed(vehicle_.rotor));
      max_dt_bound_ = Check::bound(config_.limits.max_dt);
      mixer_ = MixerConstants<Scalar>::from(vehicle_, force_max);
      // eq. (14) solved for V, divided through by b once: V = g/b (w_cmd - w) + beta0/b + (beta1/b + beta2/b w) w
      const Scalar inv_motor_gain = Scalar(1) / vehicle_.rotor.motor_gain;
      voltage_coeff_[0] = config_.limits.rotor_speed_gain * inv_motor_gain;
      voltage_coeff_[1] = vehicle_.rotor.friction_const * inv_motor_gain;
      voltage_coeff_[2] = vehicle_.rotor.friction_lin * inv_motor_gain;
      voltage_coeff_[3] = vehicle_.rotor.friction_quad * inv_motor_gain;
      speed_feedback_enabled_ = config_.limits.rotor_speed_gain > Scalar(0);
      inv_boundary_layer_ = config_.gains.boundary_layer.cwiseInverse();
      has_integral_ = (config_.gains.integral.array() > Scalar(0)).any();
    }
    reset();
  }

  /// nullptr when the vehicle and configuration are valid, else what is wrong.
  const char* config_error() const { return config_error_; }
  const VehicleParams<Scalar>& vehicle() const { return vehicle_; }
  const SmcConfig<Scalar>& config() const { return config_; }

  /// Forgets the command filter, the integrals and the held setpoint.
  void reset() {
    filter_started_ = false;
    have_setpoint_ = false;
    integral_.setZero();
    integrate_ = true;
    for (int i = 0; i < 2; ++i) filter_angle_[i] = filter_rate_[i] = Scalar(0);
  }

  /// One control tick. `dt` is the time since the previous update (s), used by the command
  /// filter. `measured_rotor_speed` (rad/s), when given, closes a rotor speed loop on the
  /// voltages; otherwise the voltages are the steady-state feed-forward of eq. (14).
  ControlOutput<Scalar> update(const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint_in, Scalar dt,
                               const Vector4<Scalar>* measured_rotor_speed = nullptr) {
    ControlOutput<Scalar> out;
    update(out, state, setpoint_in, dt, measured_rotor_speed);
    return out;
  }

  /// The same, writing into `out` in place: no output-sized temporary on the stack, which is
  /// what a firmware task with the output in static storage wants.
  void update(ControlOutput<Scalar>& out, const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint_in,
              Scalar dt, const Vector4<Scalar>* measured_rotor_speed = nullptr) {
    using std::abs;
    using std::exp;
    using std::isfinite;
    // On the laws' path every field of `out` is written below; fallback() clears it first.
    if (config_error_ != nullptr) return fallback(out, status_config_invalid);
    // Every input is checked before anything is refused, so the status names each fault.
    // One range test per value covers finiteness too; which fault it was is sorted out only
    // when one is found.
    std::uint32_t status = status_ok;
    const bool setpoint_valid = setpoint_in_range(setpoint_in);
    if (!setpoint_valid) status |= setpoint_finite(setpoint_in) ? status_setpoint_out_of_range : status_setpoint_nonfinite;
    const bool dt_valid = dt_in_range(dt);
    if (!dt_valid) status |= status_dt_invalid;
    if (!state_in_range(state)) {
      return fallback(out, status | (all_finite(state) ? status_state_out_of_range : status_state_nonfinite));
    }

    if (setpoint_valid) {
      // a block copy of each vector (the held setpoint: a later invalid one falls back on it)
      std::memcpy(setpoint_.position.data(), setpoint_in.position.data(), sizeof(Scalar) * 3);
      std::memcpy(setpoint_.velocity.data(), setpoint_in.velocity.data(), sizeof(Scalar) * 3);
      std::memcpy(setpoint_.acceleration.data(), setpoint_in.acceleration.data(), sizeof(Scalar) * 3);
      setpoint_.yaw = setpoint_in.yaw;
      setpoint_.yaw_rate = setpoint_in.yaw_rate;
      setpoint_.yaw_accel = setpoint_in.yaw_accel;
      have_setpoint_ = true;
    } else if (!have_setpoint_) {  // nothing valid yet: hold the current position and heading
      setpoint_ = Setpoint<Scalar>{};
      setpoint_.position = position(state);
      setpoint_.yaw = state[StateIndex::psi];
      have_setpoint_ = true;
    }
    const Setpoint<Scalar>& sp = setpoint_;

    const SmcGains<Scalar>& g = config_.gains;
    const SmcLimits<Scalar>& lim = config_.limits;
    // local copies, kept in registers across the stores to `out` below
    const bool with_integral = has_integral_;
    const SwitchingFunction switching_kind = g.switching;
    const auto law = [&](int channel, Scalar error, Scalar error_rate, Scalar ref_accel,
                         Scalar& surface) QUADSMC_ALWAYS_INLINE {
      // S = edot + lambda e (+ lambda_I int e);  v = xdd_d + lambda edot (+ lambda_I e) + k sw(S)
      // (eq. (25), sign corrected in MODEL.md; the integral term is off by default)
      const Scalar lambda = g.lambda[channel];
      Scalar s = error_rate + lambda * error;
      Scalar v = ref_accel + lambda * error_rate;
      const Scalar ki = with_integral ? g.integral[channel] : Scalar(0);
      if (ki > Scalar(0)) {
        // conditional integration: only near the surface (|S| < Phi, not while reaching it),
        // and frozen while the last output was saturated or dt is bad
        const Scalar reaching = error_rate + g.lambda[channel] * error + ki * integral_[channel];
        const bool near = reaching < g.boundary_layer[channel] && reaching > -g.boundary_layer[channel];
        if (integrate_ && dt_valid && near) integral_[channel] += error * dt;
        const Scalar bound = lim.max_integral_accel / ki;
        integral_[channel] = clamp(integral_[channel], -bound, bound);
        s += ki * integral_[channel];
        v += ki * error;
      }
      surface = s;
      return v + g.k[channel] * switching(switching_kind, s, g.boundary_layer[channel], inv_boundary_layer_[channel]);
    };

    // Position laws, eq. (25): u_x, u_y, U_z = ... + g.
    const Vector3<Scalar> pos_error = sp.position - position(state);
    const Vector3<Scalar> vel_error = sp.velocity - velocity(state);
    Vector3<Scalar> accel;
    QUADSMC_UNROLL
    for (int i = 0; i < 3; ++i) accel[i] = law(Channel::x + i, pos_error[i], vel_error[i], sp.acceleration[i], out.surface[i]);
    accel[2] += vehicle_.gravity;
    if (!(accel[2] >= lim.min_vertical_accel)) {
      accel[2] = lim.min_vertical_accel;
      status |= status_vertical_accel_limited;
    }
    // Tilt limit: |(u_x, u_y)| <= U_z tan(max_tilt), direction kept.
    const Scalar horizontal = sqrt_nonnegative(accel[0] * accel[0] + accel[1] * accel[1]);
    const Scalar horizontal_max = accel[2] * tan_max_tilt_;
    if (horizontal > horizontal_max) {
      const Scalar scale = horizontal_max / horizontal;
      accel[0] *= scale;
      accel[1] *= scale;
      status |= status_tilt_limited;
    }
    out.accel_command = accel;

    const Scalar psi = state[StateIndex::psi];
    const Scalar theta = state[StateIndex::theta];
    const Scalar phi = state[StateIndex::phi];
    const AttitudeTrig<Scalar> trig = AttitudeTrig<Scalar>::from(theta, phi);

    // Desired roll and pitch.
    Scalar theta_desired, phi_desired;
    if (config_.extraction == AttitudeExtraction::paper_model) {
      // eq. (33): phi_d = atan(u_y / U_z); eq. (34) corrected: theta_d = atan(-u_x cos(phi) / U_z)
      // (the quotients are finite: |u_x|, |u_y| are bounded and U_z >= min_vertical_accel > 0)
      phi_desired = detail::arctan_not_nan(accel[1] / accel[2]);
      theta_desired = detail::arctan_not_nan(-accel[0] * trig.c_phi / accel[2]);
    } else {
      // u R e3 = m a: in the yaw frame R e3 = (s_theta c_phi, -s_phi, c_theta c_phi) (MODEL.md)
      const SinCos<Scalar> yaw = sin_cos(psi);
      const Scalar forward = yaw.cos * accel[0] + yaw.sin * accel[1];
      const Scalar left = -yaw.sin * accel[0] + yaw.cos * accel[1];
      theta_desired = arctan(forward / accel[2]);
      // atan2(-left, r) with r > 0 (U_z >= min_vertical_accel > 0)
      phi_desired = arctan(-left / sqrt_nonnegative(forward * forward + accel[2] * accel[2]));
    }
    theta_desired = clamp_abs(theta_desired, lim.max_tilt);
    phi_desired = clamp_abs(phi_desired, lim.max_tilt);

    // Desired-angle derivatives (MODEL.md: the paper does not say how).
    Scalar ref_angle[2] = {theta_desired, phi_desired};
    Scalar ref_rate[2] = {Scalar(0), Scalar(0)};
    Scalar ref_accel[2] = {Scalar(0), Scalar(0)};
    if (config_.angle_derivatives == DesiredAngleDerivatives::command_filter) {
      if (!filter_started_) {
        filter_angle_[0] = theta_desired;
        filter_angle_[1] = phi_desired;
        filter_rate_[0] = filter_rate_[1] = Scalar(0);
        filter_started_ = true;
      }
      const Scalar wn = lim.command_filter_frequency;
      const Scalar target[2] = {theta_desired, phi_desired};
      // Exact step of xdd_f = wn^2 (r - x_f) - 2 wn xd_f with r held: stable for any dt.
      if (dt_valid && std::islessgreater(dt, filter_dt_)) {  // exp only when the period changes
        filter_dt_ = dt;
        filter_decay_ = exp(-wn * dt);
      }
      const Scalar decay = dt_valid ? filter_decay_ : Scalar(1);
      const Scalar elapsed = dt_valid ? dt : Scalar(0);
      const Scalar wn_squared = wn * wn, two_wn = Scalar(2) * wn;
      QUADSMC_UNROLL
      for (int i = 0; i < 2; ++i) {
        ref_angle[i] = filter_angle_[i];
        ref_rate[i] = filter_rate_[i];
        ref_accel[i] = wn_squared * (target[i] - filter_angle_[i]) - two_wn * filter_rate_[i];
        const Scalar offset = filter_angle_[i] - target[i];
        const Scalar mode = filter_rate_[i] + wn * offset;
        filter_angle_[i] = target[i] + (offset + mode * elapsed) * decay;
        filter_rate_[i] = (filter_rate_[i] - wn * mode * elapsed) * decay;
      }
    }
    out.theta_ref = ref_angle[0];
    out.phi_ref = ref_angle[1];

    // Attitude laws, eq. (25) with their own gains k5, k6 (MODEL.md); yaw error wrapped.
    const Vector3<Scalar> eta_dot = euler_rates(state);
    Vector3<Scalar> angular;  // tau~ = (psidd, thetadd, phidd)
    angular[0] = law(Channel::psi, wrap_pi(sp.yaw - psi), sp.yaw_rate - eta_dot[0], sp.yaw_accel, out.surface[Channel::psi]);
    angular[1] = law(Channel::theta, ref_angle[0] - theta, ref_rate[0] - eta_dot[1], ref_accel[0], out.surface[Channel::theta]);
    angular[2] = law(Channel::phi, ref_angle[1] - phi, ref_rate[1] - eta_dot[2], ref_accel[1], out.surface[Channel::phi]);
    out.angular_accel_command = angular;

    // Thrust, eq. (25): u = m U_z / (cos theta cos phi), ramped to 0 past min_thrust_cosine.
    const Scalar tilt_cosine = trig.c_theta * trig.c_phi;
    Scalar thrust;
    if (tilt_cosine >= lim.min_thrust_cosine) {
      thrust = vehicle_.mass * accel[2] / tilt_cosine;
    } else {
      const Scalar ramp = tilt_cosine > Scalar(0) ? tilt_cosine / lim.min_thrust_cosine : Scalar(0);
      thrust = vehicle_.mass * accel[2] * ramp / lim.min_thrust_cosine;
      status |= status_thrust_tilt_limited;
    }
    if (abs(trig.c_theta) < Scalar(1e-3)) status |= status_attitude_singular;

    // Inverse dynamics (MODEL.md): wdot = T tau~ + Tdot etadot, tau_b = I wdot + w x I w.
    // Equal to T^-T (J tau~ + C etadot) but needs no inverse of T, so it stays finite at gimbal lock.
    const Vector3<Scalar> w = body_rates(trig, eta_dot);
    const Vector3<Scalar> w_dot = body_rates(trig, angular) + euler_rate_matrix_dot_times(trig, eta_dot);  // T tau~ + ...
    const Vector3<Scalar> gyro = gyroscopic_term(w, vehicle_.inertia);
    const Vector3<Scalar>& inertia = vehicle_.inertia;
    Vector3<Scalar> torque(inertia[0] * w_dot[0] + gyro[0], inertia[1] * w_dot[1] + gyro[1],
                           inertia[2] * w_dot[2] + gyro[2]);

    out.thrust_request = thrust;
    out.torque_request = torque;
    if (!(isfinite(thrust) && all_finite(torque) && (!has_integral_ || all_finite(integral_)))) {
      integral_.setZero();
      return fallback(out, status | status_internal_nonfinite);
    }
    finish(out, thrust, torque, status, measured_rotor_speed);
    if (with_integral) {
      integrate_ = (out.status & (status_tilt_limited | status_vertical_accel_limited | status_thrust_saturated |
                                  status_roll_pitch_saturated)) == 0u;
    }
  }

 private:
  static bool setpoint_finite(const Setpoint<Scalar>& s) {
    using std::isfinite;
    return all_finite(s.position) && all_finite(s.velocity) && all_finite(s.acceleration) && isfinite(s.yaw) &&
           isfinite(s.yaw_rate) && isfinite(s.yaw_accel);
  }
  // dt in (0, max_dt]. For float and double one unsigned comparison of bit patterns: positive
  // floats order like their patterns, and +-0, negative numbers, infinity and NaN fall outside.
  bool dt_in_range(Scalar dt) const {
    if constexpr (detail::has_magnitude_bits<Scalar>) {
      return detail::bit_pattern(dt) - 1u < max_dt_bound_.value;
    } else {
      return std::isgreater(dt, Scalar(0)) && std::islessequal(dt, config_.limits.max_dt);
    }
  }
  // Finite and within the plausibility limits.
  bool state_in_range(const BodyState<Scalar>& s) const {
    Check check;
    for (int i = 0; i < 3; ++i) {
      check.check(s[2 * i], position_bound_);
      check.check(s[2 * i + 1], speed_bound_);
      check.check(s[StateIndex::psi + 2 * i], angle_bound_);
      check.check(s[StateIndex::psi + 2 * i + 1], rate_bound_);
    }
    return check.ok();
  }
  bool setpoint_in_range(const Setpoint<Scalar>& s) const {
    Check check;
    check.check(s.yaw, angle_bound_);
    check.check(s.yaw_rate, rate_bound_);
    check.check(s.yaw_accel, rate_bound_);
    for (int i = 0; i < 3; ++i) {
      check.check(s.position[i], position_bound_);
      check.check(s.velocity[i], speed_bound_);
      check.check(s.acceleration[i], speed_bound_);
    }
    return check.ok();
  }

  // Mixer, rotor speeds and voltages.
  void finish(ControlOutput<Scalar>& out, Scalar thrust, const Vector3<Scalar>& torque, std::uint32_t status,
              const Vector4<Scalar>* measured_rotor_speed) const {
    const RotorParams<Scalar>& r = vehicle_.rotor;
    // Requests bounded to what the rotors can produce, so the mixer sees finite numbers.
    const Scalar bound[3] = {roll_pitch_max_, roll_pitch_max_, yaw_max_};
    Vector3<Scalar> bounded = torque;
    QUADSMC_UNROLL
    for (int i = 0; i < 3; ++i) {
      if (std::fabs(torque[i]) > bound[i]) {
        bounded[i] = std::copysign(bound[i], torque[i]);
        status |= i < 2 ? status_roll_pitch_saturated : status_yaw_saturated;
      }
    }
    // the mixer fits any finite collective thrust to the rotor range (and says when it had to)
    const MixerOutput<Scalar> mixed = mix(mixer_, thrust, bounded);
    if (mixed.saturation & mixer_thrust_clipped) status |= status_thrust_saturated;
    if (mixed.saturation & mixer_roll_pitch_scaled) status |= status_roll_pitch_saturated;
    if (mixed.saturation & mixer_yaw_scaled) status |= status_yaw_saturated;
    out.thrust = mixed.wrench.thrust;
    out.torque = mixed.wrench.torque;
    out.rotor_speed = mixed.rotor_speed;
    const bool feedback = measured_rotor_speed != nullptr && speed_feedback_enabled_;
    // a speed reading must be finite and plausible (|w| <= 2 w_max), else it would overflow eq. (14)
    bool feedback_valid = feedback;
    if (feedback) {
      Check check;
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) check.check((*measured_rotor_speed)[i], rotor_speed_bound_);
      feedback_valid = check.ok();
    }
    if (feedback && !feedback_valid) status |= status_rotor_feedback_invalid;
    // read once: the stores to `out` below could alias them as far as the compiler knows
    const Scalar speed_gain = feedback_valid ? voltage_coeff_[0] : Scalar(0);
    const Scalar friction_const = voltage_coeff_[1], friction_lin = voltage_coeff_[2], friction_quad = voltage_coeff_[3];
    const Scalar voltage_max = r.voltage_max;
    // eq. (14) inverted for wdot = k_w (w_cmd - w): V = (k_w (w_cmd - w) + beta0 + beta1 w + beta2 w^2) / b
    const auto voltage = [&](Scalar command, Scalar speed) QUADSMC_ALWAYS_INLINE {
      const Scalar v = speed_gain * (command - speed) + friction_const + (friction_lin + friction_quad * speed) * speed;
      return clamp(v, Scalar(0), voltage_max);
    };
    if (feedback_valid) {  // w measured, negative readings counted as 0
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) {
        const Scalar measured = (*measured_rotor_speed)[i];
        out.voltage[i] = voltage(out.rotor_speed[i], measured > Scalar(0) ? measured : Scalar(0));
      }
    } else {  // steady-state feed-forward, w = w_cmd; a stopped rotor gets 0 V
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) {
        const Scalar command = out.rotor_speed[i];
        out.voltage[i] = command > Scalar(0) ? voltage(command, command) : Scalar(0);
      }
    }
    out.status = status;
  }

  // Safe output: hover thrust m g, no torque, rotors at the matching speed, when the laws
  // cannot run on this input. With an invalid vehicle or configuration nothing is trusted:
  // all-zero output (motors off); the caller checks config_error() before flying.
  void fallback(ControlOutput<Scalar>& out, std::uint32_t status) const {
    out.clear();
    if (config_error_ != nullptr) {
      out.status = status | status_config_invalid;
      return;
    }
    const Scalar hover = vehicle_.mass * vehicle_.gravity;
    out.thrust_request = hover;
    finish(out, hover, Vector3<Scalar>::Zero(), status, nullptr);
  }

  using Check = RangeCheck<Scalar>;
  VehicleParams<Scalar> vehicle_;
  SmcConfig<Scalar> config_;
  // limits as range-check bounds (for float and double, bit patterns of magnitudes)
  typename Check::Bound position_bound_{}, speed_bound_{}, angle_bound_{}, rate_bound_{}, rotor_speed_bound_{};
  typename Check::Bound max_dt_bound_{};
  const char* config_error_ = nullptr;
  Setpoint<Scalar> setpoint_;
  bool have_setpoint_ = false;
  bool filter_started_ = false;
  bool integrate_ = true;
  Scalar roll_pitch_max_ = Scalar(0), yaw_max_ = Scalar(0), tan_max_tilt_ = Scalar(0);
  MixerConstants<Scalar> mixer_{};
  Scalar voltage_coeff_[4] = {};  // g/b (V s/rad), beta0/b (V), beta1/b (V s/rad), beta2/b (V s^2/rad^2)
  Vector6<Scalar> inv_boundary_layer_ = Vector6<Scalar>::Zero();  // 1 / Phi of each channel
  bool has_integral_ = false;                                      // any lambda_I > 0
  bool speed_feedback_enabled_ = false;                            // limits.rotor_speed_gain > 0
  Scalar filter_dt_ = Scalar(-1), filter_decay_ = Scalar(1);  // exp(-wn dt) for the last dt
  Vector6<Scalar> integral_ = Vector6<Scalar>::Zero();  // int(e) dt of each channel (m s, rad s)
  Scalar filter_angle_[2];  // command filter: theta_ref, phi_ref (rad)
  Scalar filter_rate_[2];   // their rates (rad/s)
};

}  // namespace quadsmc
