// quadsmc: a cascaded PID controller in the structure of crazyflie-firmware's controller_pid
// (position_controller_pid.c, attitude_pid_controller.c), in SI units: position P -> velocity PI
// -> desired acceleration, tilt and thrust -> attitude PI on roll, pitch, yaw -> body-rate PID ->
// torque. Behind SlidingModeController's update(), guards, status bits and output stage
// (docs/baselines.md). No allocation, no exceptions, no virtual calls, no I/O, no globals.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/control/attitude_extraction.hpp"
#include "quadsmc/control/input_guard.hpp"
#include "quadsmc/control/rotor_drive.hpp"
#include "quadsmc/control/setpoint.hpp"
#include "quadsmc/control/smc_config.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/core/math.hpp"
#include "quadsmc/core/range.hpp"
#include "quadsmc/model/kinematics.hpp"
#include "quadsmc/model/state.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// The four loops' gains, per axis, per unit mass and inertia (SI). Position and velocity axes
/// are world x, y, z; attitude axes roll, pitch, yaw; rate axes body x, y, z.
template <class Scalar>
struct PidGains {
  Vector3<Scalar> position_p = Vector3<Scalar>(1.5, 1.5, 1.5);  ///< v_cmd = k (p_d - p) + v_d (1/s)
  Vector3<Scalar> velocity_p = Vector3<Scalar>(6, 6, 6);        ///< a_cmd = k (v_cmd - v) + ... (1/s)
  Vector3<Scalar> velocity_i = Vector3<Scalar>(1, 1, 1);        ///< ... + k int(v_cmd - v) (1/s^2)
  Vector3<Scalar> attitude_p = Vector3<Scalar>(7, 7, 5);        ///< W_cmd = k (angle_d - angle) + ... (1/s)
  Vector3<Scalar> attitude_i = Vector3<Scalar>(0, 0, 0);        ///< ... + k int(angle_d - angle) (1/s^2)
  Vector3<Scalar> rate_p = Vector3<Scalar>(28, 28, 20);         ///< W' = k (W_cmd - W) + ... (1/s)
  Vector3<Scalar> rate_i = Vector3<Scalar>(0, 0, 0);            ///< ... + k int(W_cmd - W) (1/s^2)
  Vector3<Scalar> rate_d = Vector3<Scalar>(0, 0, 0);            ///< ... + k d(W_cmd - W)/dt (-)
  Scalar max_speed_offset = Scalar(1);       ///< |v_cmd - v_d| bound, as controller_pid's velMax (m/s)
  Scalar max_velocity_integral = Scalar(3);  ///< |k_vi int| bound, anti-windup (m/s^2)
  Scalar max_attitude_integral = Scalar(2);  ///< |k_ai int| bound (rad/s)
  Scalar max_rate_integral = Scalar(50);     ///< |k_ri int| bound (rad/s^2)
  Scalar rotor_speed_gain = Scalar(40);      ///< k_w of the DC motors' speed loop (1/s), as SmcGains

  template <class Other>
  PidGains<Other> cast() const {
    return {position_p.template cast<Other>(),
            velocity_p.template cast<Other>(),
            velocity_i.template cast<Other>(),
            attitude_p.template cast<Other>(),
            attitude_i.template cast<Other>(),
            rate_p.template cast<Other>(),
            rate_i.template cast<Other>(),
            rate_d.template cast<Other>(),
            Other(max_speed_offset),
            Other(max_velocity_integral),
            Other(max_attitude_integral),
            Other(max_rate_integral),
            Other(rotor_speed_gain)};
  }
};

template <class Scalar>
struct PidConfig {
  PidGains<Scalar> gains;
  /// The sliding-mode controller's limits: the desired tilt, the vertical floor, the tracking
  /// envelope, the plausibility bounds and max_dt (min_thrust_cosine, max_integral_accel unused).
  SmcLimits<Scalar> limits;

  template <class Other>
  PidConfig<Other> cast() const {
    return {gains.template cast<Other>(), limits.template cast<Other>()};
  }
};

namespace ranges {
constexpr Range pid_gain = positive(1e6), pid_integral_gain = non_negative(1e6), pid_bound = positive(1e6);
}  // namespace ranges

/// Names the first invalid gain or limit, or nullptr.
template <class Scalar>
const char* validate(const PidConfig<Scalar>& c) {
  const PidGains<Scalar>& g = c.gains;
  for (int i = 0; i < 3; ++i) {
    if (!ranges::pid_gain.contains(g.position_p[i])) return "gains.position_p must be in (0, 1e6] 1/s";
    if (!ranges::pid_gain.contains(g.velocity_p[i])) return "gains.velocity_p must be in (0, 1e6] 1/s";
    if (!ranges::pid_integral_gain.contains(g.velocity_i[i])) return "gains.velocity_i must be in [0, 1e6] 1/s^2";
    if (!ranges::pid_gain.contains(g.attitude_p[i])) return "gains.attitude_p must be in (0, 1e6] 1/s";
    if (!ranges::pid_integral_gain.contains(g.attitude_i[i])) return "gains.attitude_i must be in [0, 1e6] 1/s^2";
    if (!ranges::pid_gain.contains(g.rate_p[i])) return "gains.rate_p must be in (0, 1e6] 1/s";
    if (!ranges::pid_integral_gain.contains(g.rate_i[i])) return "gains.rate_i must be in [0, 1e6] 1/s^2";
    if (!ranges::pid_integral_gain.contains(g.rate_d[i])) return "gains.rate_d must be in [0, 1e6]";
  }
  if (!ranges::pid_bound.contains(g.max_speed_offset)) return "gains.max_speed_offset must be in (0, 1e6] m/s";
  if (!ranges::pid_bound.contains(g.max_velocity_integral)) {
    return "gains.max_velocity_integral must be in (0, 1e6] m/s^2";
  }
  if (!ranges::pid_bound.contains(g.max_attitude_integral)) {
    return "gains.max_attitude_integral must be in (0, 1e6] rad/s";
  }
  if (!ranges::pid_bound.contains(g.max_rate_integral)) return "gains.max_rate_integral must be in (0, 1e6] rad/s^2";
  if (!ranges::rotor_speed_gain.contains(g.rotor_speed_gain)) return "gains.rotor_speed_gain must be in [0, 1e4]";
  return validate(c.limits);
}

/// The cascaded PID controller. One update() per control tick.
template <class Scalar_>
class PidController {
 public:
  using Scalar = Scalar_;

  PidController(const VehicleParams<Scalar>& vehicle, const PidConfig<Scalar>& config)
      : vehicle_(vehicle), config_(config) {
    config_error_ = validate(vehicle_);
    if (config_error_ == nullptr) config_error_ = validate(config_);
    if (config_error_ == nullptr) precompute();
    reset();
  }

  const char* config_error() const { return config_error_; }
  const VehicleParams<Scalar>& vehicle() const { return vehicle_; }
  const PidConfig<Scalar>& config() const { return config_; }

  /// Forgets the held setpoint, the integrals and the rate loop's last error.
  void reset() {
    held_setpoint_.reset();
    velocity_integral_.setZero();
    attitude_integral_.setZero();
    rate_integral_.setZero();
    last_rate_error_.setZero();
    have_rate_error_ = false;
  }

  ControlOutput<Scalar> update(const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
                               const Vector4<Scalar>* measured_rotor_speed = nullptr) noexcept {
    ControlOutput<Scalar> out;
    update(out, state, setpoint, dt, measured_rotor_speed);
    return out;
  }

  /// The same inputs and outputs as SlidingModeController::update. In `out`, accel_command is
  /// the velocity loop's acceleration with gravity (world frame), angular_accel_command the rate
  /// loop's W' (body x, y, z), theta_ref and phi_ref the desired pitch and roll; surface is zero.
  void update(ControlOutput<Scalar>& out, const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
              const Vector4<Scalar>* measured_rotor_speed = nullptr) noexcept {
    if (config_error_ != nullptr) return safe_output(out, status_config_invalid);
    std::uint32_t status = guard_.setpoint_and_dt(setpoint, dt);
    if (!guard_.state_in_range(state)) return safe_output(out, status | InputGuard<Scalar>::state_fault(state));
    const Setpoint<Scalar>& sp = held_setpoint_.hold(setpoint, state, status);
    // the integrals and the derivative advance only over a valid dt, and not while the command
    // was limited (anti-windup, as the sliding-mode controller's integrals)
    const bool dt_valid = (status & status_dt_invalid) == 0;
    const Scalar step = dt_valid ? dt : Scalar(0);
    const Scalar integrate = integrate_ ? step : Scalar(0);
    const AttitudeTrig<Scalar> trig = AttitudeTrig<Scalar>::from(state[StateIndex::theta], state[StateIndex::phi]);

    const Vector3<Scalar> accel = velocity_loop(sp, state, integrate, status);  // with gravity
    const DesiredTilt<Scalar> tilt =
        desired_tilt(AttitudeExtraction::rigid_body, accel, sp.yaw, Scalar(1), config_.limits.max_tilt);
    const Matrix3<Scalar> r = rotation_matrix(state[StateIndex::psi], trig);
    const Scalar thrust = vehicle_.mass * dot3(accel, r.col(2));  // f = m a . R e3
    const Vector3<Scalar> eta_dot(state[StateIndex::psi_dot], state[StateIndex::theta_dot], state[StateIndex::phi_dot]);
    const Vector3<Scalar> omega = body_rates(trig, eta_dot);
    const Vector3<Scalar> rate_command = attitude_loop(sp, state, tilt, integrate);
    const Vector3<Scalar> angular = rate_loop(rate_command, omega, step, integrate);
    const Vector3<Scalar> torque = vehicle_.inertia.cwiseProduct(angular);

    const Vector3<Scalar> position_error = sp.position - position(state);
    if (dot3(position_error, position_error) > tracking_error_squared_ ||
        trig.c_theta * trig.c_phi < cos_tracking_tilt_) {
      status |= status_tracking_lost;
    }
    out.surface.setZero();
    out.accel_command = accel;
    out.angular_accel_command = angular;
    out.theta_ref = tilt.pitch;
    out.phi_ref = tilt.roll;
    out.thrust_request = thrust;
    out.torque_request = torque;
    if (!(all_finite_scalars(thrust, torque[0], torque[1], torque[2]) && all_finite(velocity_integral_) &&
          all_finite(attitude_integral_) && all_finite(rate_integral_))) {
      reset();
      return safe_output(out, status | status_internal_nonfinite);
    }
    rotor_drive_.drive(out, thrust, torque, status, measured_rotor_speed);
    integrate_ = (out.status & (status_tilt_limited | status_vertical_accel_limited | status_thrust_saturated |
                                status_roll_pitch_saturated)) == 0u;
  }

 private:
  void precompute() {
    guard_ = InputGuard<Scalar>::from(config_.limits);
    rotor_drive_ = RotorDrive<Scalar>::from(vehicle_, config_.gains.rotor_speed_gain);
    tracking_error_squared_ = config_.limits.max_tracking_error * config_.limits.max_tracking_error;
    cos_tracking_tilt_ = std::cos(config_.limits.max_tracking_tilt);
    tan_max_tilt_ = std::tan(config_.limits.max_tilt);
  }

  // Position P and velocity PI (position_controller_pid.c's two loops, world frame): v_cmd =
  // v_d + sat(k_p (p_d - p)), a = a_d + k_v (v_cmd - v) + k_vi int(v_cmd - v) + g e3; its vertical
  // part at least min_vertical_accel, its tilt at most max_tilt.
  Vector3<Scalar> velocity_loop(const Setpoint<Scalar>& sp, const BodyState<Scalar>& state, Scalar integrate,
                                std::uint32_t& status) {
    const PidGains<Scalar>& g = config_.gains;
    Vector3<Scalar> offset = g.position_p.cwiseProduct(sp.position - position(state));
    const Scalar offset_norm = norm3(offset);
    if (offset_norm > g.max_speed_offset) offset *= g.max_speed_offset / offset_norm;
    const Vector3<Scalar> velocity_error = sp.velocity + offset - velocity(state);
    for (int i = 0; i < 3; ++i) {
      const Scalar bound = g.velocity_i[i] > Scalar(0) ? g.max_velocity_integral / g.velocity_i[i] : Scalar(0);
      velocity_integral_[i] = clamp_abs(velocity_integral_[i] + velocity_error[i] * integrate, bound);
    }
    Vector3<Scalar> a =
        sp.acceleration + g.velocity_p.cwiseProduct(velocity_error) + g.velocity_i.cwiseProduct(velocity_integral_);
    a[2] += vehicle_.gravity;
    if (!(a[2] >= config_.limits.min_vertical_accel)) {
      a[2] = config_.limits.min_vertical_accel;
      status |= status_vertical_accel_limited;
    }
    const Scalar horizontal = std::sqrt(a[0] * a[0] + a[1] * a[1]), most = a[2] * tan_max_tilt_;
    if (horizontal > most) {
      a[0] *= most / horizontal;
      a[1] *= most / horizontal;
      status |= status_tilt_limited;
    }
    return a;
  }

  // Attitude PI on the Euler angles (attitude_pid_controller.c): the rate command about body x,
  // y, z from the roll, pitch and (wrapped) yaw errors, with the setpoint's yaw rate fed forward.
  Vector3<Scalar> attitude_loop(const Setpoint<Scalar>& sp, const BodyState<Scalar>& state,
                                const DesiredTilt<Scalar>& tilt, Scalar integrate) {
    const PidGains<Scalar>& g = config_.gains;
    const Vector3<Scalar> error(tilt.roll - state[StateIndex::phi], tilt.pitch - state[StateIndex::theta],
                                wrap_pi(sp.yaw - state[StateIndex::psi]));
    for (int i = 0; i < 3; ++i) {
      const Scalar bound = g.attitude_i[i] > Scalar(0) ? g.max_attitude_integral / g.attitude_i[i] : Scalar(0);
      attitude_integral_[i] = clamp_abs(attitude_integral_[i] + error[i] * integrate, bound);
    }
    Vector3<Scalar> rate = g.attitude_p.cwiseProduct(error) + g.attitude_i.cwiseProduct(attitude_integral_);
    rate[2] += sp.yaw_rate;
    return rate;
  }

  // Body-rate PID: W' = k_p e + k_i int(e) + k_d de/dt, e = W_cmd - W (the derivative 0 on the
  // first update and over an invalid dt).
  Vector3<Scalar> rate_loop(const Vector3<Scalar>& command, const Vector3<Scalar>& omega, Scalar step,
                            Scalar integrate) {
    const PidGains<Scalar>& g = config_.gains;
    const Vector3<Scalar> error = command - omega;
    Vector3<Scalar> derivative = Vector3<Scalar>::Zero();
    if (have_rate_error_ && step > Scalar(0)) derivative = (error - last_rate_error_) / step;
    if (step > Scalar(0)) {
      last_rate_error_ = error;
      have_rate_error_ = true;
    }
    for (int i = 0; i < 3; ++i) {
      const Scalar bound = g.rate_i[i] > Scalar(0) ? g.max_rate_integral / g.rate_i[i] : Scalar(0);
      rate_integral_[i] = clamp_abs(rate_integral_[i] + error[i] * integrate, bound);
    }
    return g.rate_p.cwiseProduct(error) + g.rate_i.cwiseProduct(rate_integral_) + g.rate_d.cwiseProduct(derivative);
  }

  // Hover thrust m g, no torque, as the other controllers; all-zero with an invalid configuration.
  void safe_output(ControlOutput<Scalar>& out, std::uint32_t status) const {
    rotor_drive_.drive_safe(out, config_error_ == nullptr, vehicle_.mass * vehicle_.gravity, status);
  }

  VehicleParams<Scalar> vehicle_;
  PidConfig<Scalar> config_;
  const char* config_error_ = nullptr;
  // worked out once (precompute)
  InputGuard<Scalar> guard_{};
  RotorDrive<Scalar> rotor_drive_{};
  Scalar tracking_error_squared_ = Scalar(0), cos_tracking_tilt_ = Scalar(0), tan_max_tilt_ = Scalar(0);
  // state between updates
  HeldSetpoint<Scalar> held_setpoint_;
  Vector3<Scalar> velocity_integral_ = Vector3<Scalar>::Zero();  // int(v_cmd - v) dt (m)
  Vector3<Scalar> attitude_integral_ = Vector3<Scalar>::Zero();  // int(angle error) dt (rad s)
  Vector3<Scalar> rate_integral_ = Vector3<Scalar>::Zero();      // int(rate error) dt (rad)
  Vector3<Scalar> last_rate_error_ = Vector3<Scalar>::Zero();
  bool have_rate_error_ = false;
  bool integrate_ = true;  // the last command was not limited
};

}  // namespace quadsmc
