// quadsmc: the sliding-mode controller of the paper, eqs. (15)-(34), as corrected in docs/model.md,
// with the paper's first-order laws or super-twisting on the same surfaces (SlidingAlgorithm).
// Tracks x, y, z and yaw; deduces the desired roll and pitch.
// No allocation, no exceptions, no virtual calls, no I/O, no globals.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/control/attitude_extraction.hpp"
#include "quadsmc/control/command_filter.hpp"
#include "quadsmc/control/input_guard.hpp"
#include "quadsmc/control/reference_model.hpp"
#include "quadsmc/control/rotor_drive.hpp"
#include "quadsmc/control/setpoint.hpp"
#include "quadsmc/control/sliding_law.hpp"
#include "quadsmc/control/smc_config.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/core/math.hpp"
#include "quadsmc/model/kinematics.hpp"
#include "quadsmc/model/state.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// The sliding-mode controller. One update() per control tick.
template <class Scalar_>
class SlidingModeController {
 public:
  using Scalar = Scalar_;

  SlidingModeController(const VehicleParams<Scalar>& vehicle, const SmcConfig<Scalar>& config)
      : vehicle_(vehicle), config_(config), command_filter_(config.gains.command_filter_frequency) {
    config_error_ = validate(vehicle_);
    if (config_error_ == nullptr) config_error_ = validate(config_);
    if (config_error_ == nullptr) precompute();
    reset();
  }

  /// nullptr when the vehicle and configuration are valid, else what is wrong.
  const char* config_error() const { return config_error_; }
  const VehicleParams<Scalar>& vehicle() const { return vehicle_; }
  const SmcConfig<Scalar>& config() const { return config_; }

  /// Forgets the command filter, the reference model, the integrals and the held setpoint.
  void reset() noexcept {
    command_filter_.reset();
    reference_model_.reset();
    held_setpoint_.reset();
    integral_.setZero();
    twisting_.setZero();
    drag_estimate_ = Scalar(0);
    surface_mean_[0] = surface_mean_[1] = Scalar(0);
    integrate_ = true;
  }

  /// A new configuration for the same vehicle, between two updates (gains changed in flight).
  /// What the controller has built up goes on where it keeps its meaning: each channel's integral
  /// term keeps the force or torque it gives at rest, times the model's mass or inertia (the z
  /// channel's with gravity: m (g + a)), so that a change of gains, of the vehicle's mass or of the
  /// law is bumpless. The integral term is k sw(lambda_I int(e)) with an integral surface, w with
  /// super-twisting; a channel that has neither after the change forgets it. The command filter
  /// keeps its angles and rates, the reference model its path, the learnt drag rate stays within
  /// the new bound. Before the first update (after construction or reset()) nothing is built up,
  /// so the new vehicle and configuration are taken as a new controller would take them. An
  /// invalid configuration is refused and nothing changes. Returns what is wrong (the vehicle's or
  /// the configuration's), or nullptr.
  const char* retune(const SmcConfig<Scalar>& config) noexcept { return retune(vehicle_, config); }

  /// The same with a new vehicle description as well (a mass or inertia corrected in flight):
  /// both are checked before either is taken.
  const char* retune(const VehicleParams<Scalar>& vehicle, const SmcConfig<Scalar>& config) noexcept {
    if (const char* error = validate(vehicle)) return error;
    if (const char* error = validate(config)) return error;
    const bool was_valid = config_error_ == nullptr;
    const bool has_flown = held_setpoint_.held();  // set by the first update, cleared by reset()
    const bool was_twisting = config_.gains.algorithm == SlidingAlgorithm::super_twisting;
    const bool twisting = config.gains.algorithm == SlidingAlgorithm::super_twisting;
    // what each channel's integral term gives at rest (eq. (25) with e = edot = 0), as a force or
    // torque; a channel whose law, mass and gravity stay the same keeps its state bit for bit
    Scalar held_force[Channel::count], held_surface[Channel::count];
    bool unchanged[Channel::count];
    for (int c = 0; c < Channel::count; ++c) {
      const Scalar gain = config_.gains.integral_gain[c];
      held_surface[c] = gain * integral_[c];
      Scalar accel = Scalar(0);
      if (was_valid && was_twisting) {
        accel = twisting_[c];
      } else if (was_valid && gain > Scalar(0)) {
        accel = laws_[c].k * laws_[c].switch_term(config_.gains.switching, held_surface[c]);
      }
      held_force[c] = model_mass_of(vehicle_, c) * (c == Channel::z ? vehicle_.gravity + accel : accel);
      unchanged[c] =
          was_twisting == twisting && same_value(model_mass_of(vehicle_, c), model_mass_of(vehicle, c)) &&
          same_value(vehicle_.gravity, vehicle.gravity) &&
          (twisting || (same_value(gain, config.gains.integral_gain[c]) && same_value(laws_[c].k, config.gains.k[c]) &&
                        same_value(laws_[c].boundary_layer, config.gains.boundary_layer[c]) &&
                        config_.gains.switching == config.gains.switching));
    }
    drag_estimate_ = config.drag_adaptation_gain > Scalar(0)
                         ? clamp(drag_estimate_, -config.max_drag_adaptation, config.max_drag_adaptation)
                         : Scalar(0);
    vehicle_ = vehicle;
    config_ = config;
    config_error_ = nullptr;
    command_filter_.set_frequency(config.gains.command_filter_frequency);
    precompute();
    const Scalar max_accel = config.limits.max_integral_accel;
    for (int c = 0; c < Channel::count; ++c) {
      const Scalar per_mass = held_force[c] / model_mass_of(vehicle, c);
      const Scalar accel = c == Channel::z ? per_mass - vehicle.gravity : per_mass;  // at the new mass
      const Scalar gain = config.gains.integral_gain[c];
      if (twisting) {
        integral_[c] = Scalar(0);
        if (!was_valid || !has_flown) {
          twisting_[c] = Scalar(0);
        } else {
          twisting_[c] = clamp_abs(unchanged[c] ? twisting_[c] : accel, max_accel);
        }
        continue;
      }
      twisting_[c] = Scalar(0);
      if (!(was_valid && gain > Scalar(0))) {
        integral_[c] = Scalar(0);
        continue;
      }
      const Scalar bound = max_accel / gain;
      if (unchanged[c] || !has_flown) {
        integral_[c] = clamp(integral_[c], -bound, bound);
      } else {
        const Scalar surface = surface_for_switch_accel(laws_[c], config.gains.switching, accel, held_surface[c]);
        integral_[c] = clamp(surface / gain, -bound, bound);
      }
    }
    if (!was_valid) reset();
    return nullptr;
  }

  /// One control tick. `dt` is the time since the previous update (s), used by the command
  /// filter. `measured_rotor_speed` (rad/s), when given, closes a rotor speed loop on the
  /// voltages; otherwise the voltages are the steady-state feed-forward of eq. (14).
  ControlOutput<Scalar> update(const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
                               const Vector4<Scalar>* measured_rotor_speed = nullptr) noexcept {
    ControlOutput<Scalar> out;
    update(out, state, setpoint, dt, measured_rotor_speed);
    return out;
  }

  /// The same, writing into `out` in place (a firmware task keeps it in static storage).
  void update(ControlOutput<Scalar>& out, const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
              const Vector4<Scalar>* measured_rotor_speed = nullptr) noexcept {
    if (config_error_ != nullptr) return safe_output(out, status_config_invalid);
    std::uint32_t status = guard_.setpoint_and_dt(setpoint, dt);
    if (!guard_.state_in_range(state)) return safe_output(out, status | InputGuard<Scalar>::state_fault(state));
    const LawContext context{dt, (status & status_dt_invalid) == 0, has_integral_, super_twisting_,
                             config_.gains.switching};
    const Setpoint<Scalar>& held = held_setpoint_.hold(setpoint, state, status);
    // the tracking envelope is the setpoint's, with or without the reference model
    if ((held.position - position(state)).squaredNorm() > tracking_error_squared_) status |= status_tracking_lost;
    const Setpoint<Scalar>& sp = shaped_setpoint(held, state, context);
    const AttitudeTrig<Scalar> trig = AttitudeTrig<Scalar>::from(state[StateIndex::theta], state[StateIndex::phi]);

    const Vector3<Scalar>& accel = position_laws(out, sp, state, context, status);
    const Vector3<Scalar> angular = attitude_laws(out, sp, state, trig, accel, context);
    const Scalar thrust = collective_thrust(accel[2], trig, status);
    const Vector3<Scalar> torque = inverse_dynamics(trig, euler_rates(state), angular);

    out.thrust_request = thrust;
    out.torque_request = torque;
    if (!(all_finite_scalars(thrust, torque[0], torque[1], torque[2], out.theta_ref, out.phi_ref) &&
          (!has_integral_ || all_finite(integral_)))) {
      integral_.setZero();
      twisting_.setZero();
      command_filter_.reset();
      reference_model_.reset();
      drag_estimate_ = Scalar(0);
      surface_mean_[0] = surface_mean_[1] = Scalar(0);
      return safe_output(out, status | status_internal_nonfinite);
    }
    drive_rotors(out, thrust, torque, status, measured_rotor_speed);
    // anti-windup: no integration (of int(e) or of super-twisting's w) while the command was limited
    // or saturated
    if (integrates_) {
      integrate_ = (out.status & (status_tilt_limited | status_vertical_accel_limited | status_thrust_saturated |
                                  status_roll_pitch_saturated)) == 0u;
    }
  }

 private:
  // What every law of one update needs, read once.
  struct LawContext {
    Scalar dt;
    bool dt_valid;
    bool with_integral;
    bool super_twisting;
    SwitchingFunction switching;
  };

  // Constants of the hot path, worked out once from a valid vehicle and configuration.
  // What multiplies a channel's acceleration into the force or torque it commands: the mass for
  // x, y, z, the inertia about the axis for psi (z), theta (y), phi (x).
  static bool same_value(Scalar a, Scalar b) { return !(a < b) && !(a > b); }

  static Scalar model_mass_of(const VehicleParams<Scalar>& v, int channel) {
    return channel <= Channel::z ? v.mass : v.inertia[Channel::phi - channel];
  }

  void precompute() {
    using std::tan;
    const SmcGains<Scalar>& g = config_.gains;
    for (int c = 0; c < Channel::count; ++c) {
      laws_[c] = {g.lambda[c],
                  g.k[c],
                  g.boundary_layer[c],
                  Scalar(1) / g.boundary_layer[c],
                  g.integral_gain[c],
                  g.twisting_root_gain[c],
                  g.twisting_sign_gain[c]};
    }
    has_integral_ = (g.integral_gain.array() > Scalar(0)).any();
    super_twisting_ = g.algorithm == SlidingAlgorithm::super_twisting;
    integrates_ = has_integral_ || super_twisting_;
    has_reference_model_ = config_.reference_model.bandwidth > Scalar(0);
    thrust_scale_from_integral_ =
        config_.integral_thrust_scaling &&
        (super_twisting_ || (g.integral_gain[Channel::z] > Scalar(0) && g.switching == SwitchingFunction::saturation));
    const SmcLimits<Scalar>& l = config_.limits;
    tan_max_tilt_ = tan(l.max_tilt);
    guard_ = InputGuard<Scalar>::from(l);
    tracking_error_squared_ = l.max_tracking_error * l.max_tracking_error;
    // the rotors' H-forces at hover, -4 c_h w_h v: the drag rate they give the vehicle (1/s)
    drag_feedforward_ = Scalar(0);
    if (config_.rotor_drag_feedforward) {
      drag_feedforward_ = Scalar(4) * vehicle_.rotor.rotor_drag_coeff * hover_rotor_speed(vehicle_) / vehicle_.mass;
    }
    cos_tracking_tilt_ = std::cos(l.max_tracking_tilt);
    rotor_drive_ = RotorDrive<Scalar>::from(vehicle_, g.rotor_speed_gain);
  }

  // The setpoint the position laws track: through the reference model when it is on
  // (reference_model.hpp), else the held setpoint itself. shape() is not inlined, so that its
  // frame is not held through the rest of the update (the firmware's stack budget, docs/firmware.md).
  const Setpoint<Scalar>& shaped_setpoint(const Setpoint<Scalar>& held, const BodyState<Scalar>& state,
                                          const LawContext& context) {
    if (!has_reference_model_) return held;
    return shape(held, state, context);
  }
  QUADSMC_NOINLINE const Setpoint<Scalar>& shape(const Setpoint<Scalar>& held, const BodyState<Scalar>& state,
                                                 const LawContext& context) {
    reference_model_.update(config_.reference_model, held.position, held.velocity, held.acceleration, position(state),
                            velocity(state), context.dt, context.dt_valid);
    for (int i = 0; i < 3; ++i) reference_joining_[i] = reference_model_.joining(i);
    shaped_ = held;
    shaped_.position = reference_model_.position();
    shaped_.velocity = reference_model_.velocity();
    shaped_.acceleration = reference_model_.acceleration();
    return shaped_;
  }

  // One law of eq. (25), with its integral surface where that channel has one, or super-twisting.
  // The integrals and w wait while the reference model joins its setpoint: that error is the
  // vehicle's lag behind a planned approach, not a disturbance (docs/gain-design.md).
  QUADSMC_ALWAYS_INLINE Scalar law(int channel, ChannelError<Scalar> e, const LawContext& context, Scalar& surface) {
    const SlidingLaw<Scalar>& l = laws_[channel];
    if (context.super_twisting) return twisting_law(channel, e, context, surface);
    if (!(context.with_integral && l.integral_gain > Scalar(0))) return sliding_law(l, context.switching, e, surface);
    integral_[channel] = integrate_error(l, e, integral_[channel], context.dt,
                                         integrate_ && context.dt_valid && !reference_joining_[channel],
                                         config_.limits.max_integral_accel);
    return integral_sliding_law(l, context.switching, e, integral_[channel], surface);
  }

  // Super-twisting on one channel, and the step of its w.
  QUADSMC_ALWAYS_INLINE Scalar twisting_law(int channel, ChannelError<Scalar> e, const LawContext& context,
                                            Scalar& surface) {
    const SlidingLaw<Scalar>& l = laws_[channel];
    const Scalar v = super_twisting_law(l, e, twisting_[channel], surface);
    twisting_[channel] = twisting_step(l, surface, twisting_[channel], context.dt,
                                       integrate_ && context.dt_valid && !reference_joining_[channel],
                                       config_.limits.max_integral_accel);
    return v;
  }

  // Position laws, eq. (25): out.accel_command = (u_x, u_y, U_z), with U_z floored (no commanded
  // free fall) and the horizontal part limited to U_z tan(max_tilt), its direction kept.
  QUADSMC_ALWAYS_INLINE const Vector3<Scalar>& position_laws(ControlOutput<Scalar>& out, const Setpoint<Scalar>& sp,
                                                             const BodyState<Scalar>& state, const LawContext& context,
                                                             std::uint32_t& status) {
    const Vector3<Scalar> pos_error = sp.position - position(state);
    const Vector3<Scalar> vel_error = sp.velocity - velocity(state);
    Vector3<Scalar>& accel = out.accel_command;
    QUADSMC_UNROLL
    for (int i = 0; i < 3; ++i) {
      accel[i] = law(Channel::x + i, {pos_error[i], vel_error[i], sp.acceleration[i]}, context, out.surface[i]);
    }
    if (drag_feedforward_ > Scalar(0)) {  // rotor drag at the reference velocity (rotor_aerodynamics.hpp)
      accel[0] += drag_feedforward_ * sp.velocity[0];
      accel[1] += drag_feedforward_ * sp.velocity[1];
    }
    if (config_.drag_adaptation_gain > Scalar(0)) adapt_drag(accel, sp, out.surface, context);
    accel[2] += vehicle_.gravity;
    if (!(accel[2] >= config_.limits.min_vertical_accel)) {
      accel[2] = config_.limits.min_vertical_accel;
      status |= status_vertical_accel_limited;
    }
    if (thrust_scale_from_integral_) scale_horizontal_by_thrust_error(accel);
    const Scalar horizontal = sqrt_nonnegative(accel[0] * accel[0] + accel[1] * accel[1]);
    const Scalar horizontal_max = accel[2] * tan_max_tilt_;
    if (horizontal > horizontal_max) {
      const Scalar scale = horizontal_max / horizontal;
      accel[0] *= scale;
      accel[1] *= scale;
      status |= status_tilt_limited;
    }
    return accel;
  }

  // The drag rate the model lacks, theta, learnt along the reference velocity: with
  // S' = -K(S) - (theta - d) v_d the law theta' = gamma S . v_d makes S^2/2 + (theta - d)^2/(2 gamma)
  // decrease (Slotine and Li, Applied Nonlinear Control, ch. 8); here S less its mean, whose steady
  // part the integrals remove (docs/gain-design.md). Held while the integrals are.
  void adapt_drag(Vector3<Scalar>& accel, const Setpoint<Scalar>& sp, const Vector6<Scalar>& surface,
                  const LawContext& context) {
    accel[0] += drag_estimate_ * sp.velocity[0];
    accel[1] += drag_estimate_ * sp.velocity[1];
    if (!(integrate_ && context.dt_valid) || reference_joining_[0] || reference_joining_[1]) return;
    // a steady offset (wind, a held position error) is the integrals' to remove: theta learns
    // from S less its mean over about 2 s
    const Scalar follow = context.dt / (Scalar(2) + context.dt);
    for (int i = 0; i < 2; ++i) surface_mean_[i] += (surface[i] - surface_mean_[i]) * follow;
    const Scalar rate = config_.drag_adaptation_gain * ((surface[0] - surface_mean_[0]) * sp.velocity[0] +
                                                        (surface[1] - surface_mean_[1]) * sp.velocity[1]);
    drag_estimate_ = clamp_abs(drag_estimate_ + rate * context.dt, config_.max_drag_adaptation);
  }

  // The z integral's share of U_z, k sat(lambda_I I_z / Phi) (its steady contribution), is read as
  // a thrust error (mass, thrust coefficient, battery: all multiplicative), rho = U_z / (U_z - share);
  // u_x and u_y are scaled by it so that the tilt gives the horizontal acceleration the laws asked
  // for (docs/gain-design.md, "Mismatch and disturbances"). rho is kept in [1/2, 2].
  QUADSMC_ALWAYS_INLINE void scale_horizontal_by_thrust_error(Vector3<Scalar>& accel) const {
    const SlidingLaw<Scalar>& l = laws_[Channel::z];
    // one of the two terms is 0: w_z without super-twisting, int(e_z) with it
    const Scalar share = twisting_[Channel::z] +
                         l.k * l.switch_term(SwitchingFunction::saturation, l.integral_gain * integral_[Channel::z]);
    const Scalar nominal = accel[2] - share;
    const Scalar floor = config_.limits.min_vertical_accel;
    const Scalar ratio = clamp(accel[2] / (nominal > floor ? nominal : floor), Scalar(0.5), Scalar(2));
    accel[0] *= ratio;
    accel[1] *= ratio;
  }

  // Attitude laws, eq. (25) with their own gains (docs/model.md): yaw on the setpoint (error
  // wrapped), pitch and roll on the desired tilt through the command filter.
  Vector3<Scalar> attitude_laws(ControlOutput<Scalar>& out, const Setpoint<Scalar>& sp, const BodyState<Scalar>& state,
                                const AttitudeTrig<Scalar>& trig, const Vector3<Scalar>& accel,
                                const LawContext& context) {
    const DesiredTilt<Scalar> tilt =
        desired_tilt(config_.extraction, accel, state[StateIndex::psi], trig.c_phi, config_.limits.max_tilt);
    AngleReference<Scalar> ref[2] = {{tilt.pitch, Scalar(0), Scalar(0)}, {tilt.roll, Scalar(0), Scalar(0)}};
    if (config_.angle_derivatives == DesiredAngleDerivatives::command_filter) {
      const Scalar target[2] = {tilt.pitch, tilt.roll};
      command_filter_.update(target, context.dt, context.dt_valid, ref);
      if (config_.command_filter_lead) {
        // the filter lags its input by 2/wn at low frequency: x_f + (2/wn) xd_f cancels that first
        // order, (w^2 + 2 w s)/(s^2 + 2 w s + w^2) instead of w^2/(...)
        const Scalar lead = Scalar(2) / config_.gains.command_filter_frequency;
        for (AngleReference<Scalar>& r : ref) {
          r.angle += lead * r.rate;
          r.rate += lead * r.accel;
        }
      }
    }
    out.theta_ref = ref[0].angle;
    out.phi_ref = ref[1].angle;
    const Vector3<Scalar> eta_dot = euler_rates(state);
    const Scalar psi = state[StateIndex::psi], theta = state[StateIndex::theta], phi = state[StateIndex::phi];
    Vector3<Scalar> angular;  // tau~ = (psidd, thetadd, phidd)
    angular[0] = law(Channel::psi, {wrap_pi(sp.yaw - psi), sp.yaw_rate - eta_dot[0], sp.yaw_accel}, context,
                     out.surface[Channel::psi]);
    angular[1] = law(Channel::theta, {ref[0].angle - theta, ref[0].rate - eta_dot[1], ref[0].accel}, context,
                     out.surface[Channel::theta]);
    angular[2] = law(Channel::phi, {ref[1].angle - phi, ref[1].rate - eta_dot[2], ref[1].accel}, context,
                     out.surface[Channel::phi]);
    out.angular_accel_command = angular;
    return angular;
  }

  // Thrust, eq. (25): u = m U_z / (cos theta cos phi), ramped to 0 past min_thrust_cosine.
  Scalar collective_thrust(Scalar vertical_accel, const AttitudeTrig<Scalar>& trig, std::uint32_t& status) const {
    const Scalar min_cosine = config_.limits.min_thrust_cosine;
    const Scalar tilt_cosine = trig.c_theta * trig.c_phi;
    Scalar thrust;
    if (tilt_cosine >= min_cosine) {
      thrust = vehicle_.mass * vertical_accel / tilt_cosine;
    } else {
      const Scalar ramp = tilt_cosine > Scalar(0) ? tilt_cosine / min_cosine : Scalar(0);
      thrust = vehicle_.mass * vertical_accel * ramp / min_cosine;
      status |= status_thrust_tilt_limited;
    }
    if (std::fabs(trig.c_theta) < Scalar(1e-3)) status |= status_attitude_singular;
    if (tilt_cosine < cos_tracking_tilt_) status |= status_tracking_lost;
    return thrust;
  }

  // Inverse dynamics (docs/model.md): wdot = T tau~ + Tdot etadot, tau_b = I wdot + w x I w. Equal to
  // T^-T (J tau~ + C etadot), but needs no inverse of T, so it stays finite at gimbal lock.
  QUADSMC_ALWAYS_INLINE Vector3<Scalar> inverse_dynamics(const AttitudeTrig<Scalar>& trig,
                                                         const Vector3<Scalar>& eta_dot,
                                                         const Vector3<Scalar>& angular) const {
    const Vector3<Scalar> w = body_rates(trig, eta_dot);
    const Vector3<Scalar> w_dot = body_rates(trig, angular) + euler_rate_matrix_dot_times(trig, eta_dot);
    const Vector3<Scalar> gyro = gyroscopic_term(w, vehicle_.inertia);
    const Vector3<Scalar>& inertia = vehicle_.inertia;
    return {inertia[0] * w_dot[0] + gyro[0], inertia[1] * w_dot[1] + gyro[1], inertia[2] * w_dot[2] + gyro[2]};
  }

  // Allocation to the rotors (mixer), their voltages (eq. (14) inverted), and the final status.
  void drive_rotors(ControlOutput<Scalar>& out, Scalar thrust, const Vector3<Scalar>& torque, std::uint32_t status,
                    const Vector4<Scalar>* measured_rotor_speed) const {
    rotor_drive_.drive(out, thrust, torque, status, measured_rotor_speed);
  }

  // Safe output when the laws cannot run on this input: hover thrust m g, no torque, rotors at
  // the matching speed. With an invalid vehicle or configuration nothing is trusted: all-zero
  // output (motors off); the caller checks config_error() before flying.
  void safe_output(ControlOutput<Scalar>& out, std::uint32_t status) const {
    rotor_drive_.drive_safe(out, config_error_ == nullptr, vehicle_.mass * vehicle_.gravity, status);
  }

  VehicleParams<Scalar> vehicle_;
  SmcConfig<Scalar> config_;
  const char* config_error_ = nullptr;
  // worked out once (precompute)
  SlidingLaw<Scalar> laws_[Channel::count] = {};
  bool has_integral_ = false;                // any lambda_I > 0
  bool has_reference_model_ = false;         // reference_model.bandwidth > 0
  bool super_twisting_ = false;              // gains.algorithm is super_twisting
  bool integrates_ = false;                  // an integral surface or super-twisting's w (anti-windup)
  bool thrust_scale_from_integral_ = false;  // integral_thrust_scaling: lambda_I,z > 0 with sat, or super-twisting
  Scalar tan_max_tilt_ = Scalar(0);
  InputGuard<Scalar> guard_{};
  RotorDrive<Scalar> rotor_drive_{};
  Scalar tracking_error_squared_ = Scalar(0), cos_tracking_tilt_ = Scalar(0);
  Scalar drag_feedforward_ = Scalar(0);  // 4 c_h w_h / m (1/s)
  // state between updates
  CommandFilter<Scalar, 2> command_filter_;  // desired pitch, roll
  PositionReferenceModel<Scalar> reference_model_;
  HeldSetpoint<Scalar> held_setpoint_;
  Setpoint<Scalar> shaped_;  // the held setpoint with the reference model's position, velocity, acceleration
  // per channel: the reference model's joining(axis) at this update (x, y, z; never the angles)
  bool reference_joining_[Channel::count] = {false, false, false, false, false, false};
  Vector6<Scalar> integral_ = Vector6<Scalar>::Zero();  // int(e) dt of each channel (m s, rad s)
  Vector6<Scalar> twisting_ = Vector6<Scalar>::Zero();  // super-twisting's w of each channel (m/s^2, rad/s^2)
  Scalar drag_estimate_ = Scalar(0);                    // theta, the learnt drag rate (1/s)
  Scalar surface_mean_[2] = {Scalar(0), Scalar(0)};     // S_x, S_y averaged over about 2 s (m/s)
  bool integrate_ = true;
};

}  // namespace quadsmc
