// quadsmc: the geometric tracking controller on SE(3) of Lee, Leok and McClamroch ("Geometric
// tracking control of a quadrotor UAV on SE(3)", IEEE CDC 2010), the baseline crazyflie-firmware
// (controller_lee.c) and RotorPy (SE3Control) ship, behind the same update() as
// SlidingModeController: the same inputs, guards, status bits and output stage (docs/baselines.md).
// No allocation, no exceptions, no virtual calls, no I/O, no globals.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/control/input_guard.hpp"
#include "quadsmc/control/rotor_drive.hpp"
#include "quadsmc/control/setpoint.hpp"
#include "quadsmc/control/smc_config.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/core/math.hpp"
#include "quadsmc/core/range.hpp"
#include "quadsmc/core/trig.hpp"
#include "quadsmc/model/kinematics.hpp"
#include "quadsmc/model/state.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// Lee's gains per unit mass and per unit inertia, so that F = m (-k_x e_x - k_v e_v + ...) and
/// M = J (-k_R e_R - k_W e_W) + ...: one set suits a scaled vehicle. The defaults are
/// crazyflie-firmware's controller_lee.c gains divided by its mass and inertia (docs/baselines.md).
template <class Scalar>
struct GeometricGains {
  Vector3<Scalar> position = Vector3<Scalar>(7, 7, 7);  ///< k_x / m (1/s^2)
  Vector3<Scalar> velocity = Vector3<Scalar>(4, 4, 4);  ///< k_v / m (1/s)
  /// k_R / J, body x, y, z (1/s^2)
  Vector3<Scalar> attitude =
      Vector3<Scalar>(Scalar(0.007 / 16.571710e-6), Scalar(0.007 / 16.655602e-6), Scalar(0.008 / 29.261652e-6));
  /// k_W / J, body x, y, z (1/s)
  Vector3<Scalar> rate =
      Vector3<Scalar>(Scalar(0.00115 / 16.571710e-6), Scalar(0.00115 / 16.655602e-6), Scalar(0.002 / 29.261652e-6));
  Scalar rotor_speed_gain = Scalar(40);  ///< k_w of the DC motors' speed loop (1/s), as SmcGains

  template <class Other>
  GeometricGains<Other> cast() const {
    return {position.template cast<Other>(), velocity.template cast<Other>(), attitude.template cast<Other>(),
            rate.template cast<Other>(), Other(rotor_speed_gain)};
  }
};

template <class Scalar>
struct GeometricConfig {
  GeometricGains<Scalar> gains;
  /// The same limits as the sliding-mode controller's: the desired tilt (max_tilt), the floor on
  /// the vertical force (min_vertical_accel), the tracking envelope, the plausibility bounds and
  /// max_dt. min_thrust_cosine and max_integral_accel have no role here.
  SmcLimits<Scalar> limits;
  /// Omega_d from the setpoint's jerk, taken as the change of its acceleration between updates
  /// (the setpoint carries no jerk): Lee's feed-forward. Off (Omega_d = yaw rate only, as RotorPy's
  /// SE3Control): a setpoint whose acceleration jumps would give one tick of large Omega_d.
  bool jerk_feedforward = false;

  template <class Other>
  GeometricConfig<Other> cast() const {
    return {gains.template cast<Other>(), limits.template cast<Other>(), jerk_feedforward};
  }
};

namespace ranges {
constexpr Range geometric_gain = positive(1e6);
}  // namespace ranges

/// Names the first invalid gain or limit, or nullptr.
template <class Scalar>
const char* validate(const GeometricConfig<Scalar>& c) {
  const GeometricGains<Scalar>& g = c.gains;
  for (int i = 0; i < 3; ++i) {
    if (!ranges::geometric_gain.contains(g.position[i])) return "gains.position (k_x / m) must be in (0, 1e6] 1/s^2";
    if (!ranges::geometric_gain.contains(g.velocity[i])) return "gains.velocity (k_v / m) must be in (0, 1e6] 1/s";
    if (!ranges::geometric_gain.contains(g.attitude[i])) return "gains.attitude (k_R / J) must be in (0, 1e6] 1/s^2";
    if (!ranges::geometric_gain.contains(g.rate[i])) return "gains.rate (k_W / J) must be in (0, 1e6] 1/s";
  }
  if (!ranges::rotor_speed_gain.contains(g.rotor_speed_gain)) return "gains.rotor_speed_gain must be in [0, 1e4]";
  return validate(c.limits);
}

/// The geometric controller. One update() per control tick.
template <class Scalar_>
class GeometricController {
 public:
  using Scalar = Scalar_;

  GeometricController(const VehicleParams<Scalar>& vehicle, const GeometricConfig<Scalar>& config)
      : vehicle_(vehicle), config_(config) {
    config_error_ = validate(vehicle_);
    if (config_error_ == nullptr) config_error_ = validate(config_);
    if (config_error_ == nullptr) precompute();
    reset();
  }

  const char* config_error() const { return config_error_; }
  const VehicleParams<Scalar>& vehicle() const { return vehicle_; }
  const GeometricConfig<Scalar>& config() const { return config_; }

  /// Forgets the held setpoint and the last setpoint acceleration (the jerk's).
  void reset() {
    held_setpoint_.reset();
    have_last_accel_ = false;
  }

  ControlOutput<Scalar> update(const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
                               const Vector4<Scalar>* measured_rotor_speed = nullptr) noexcept {
    ControlOutput<Scalar> out;
    update(out, state, setpoint, dt, measured_rotor_speed);
    return out;
  }

  /// The same inputs and outputs as SlidingModeController::update. In `out`, accel_command is
  /// F / m (inertial frame), angular_accel_command is -(k_R e_R + k_W e_W) / J in the body frame
  /// (x, y, z), theta_ref and phi_ref are R_d's pitch and roll; surface is zero.
  void update(ControlOutput<Scalar>& out, const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
              const Vector4<Scalar>* measured_rotor_speed = nullptr) noexcept {
    if (config_error_ != nullptr) return safe_output(out, status_config_invalid);
    std::uint32_t status = guard_.setpoint_and_dt(setpoint, dt);
    if (!guard_.state_in_range(state)) return safe_output(out, status | InputGuard<Scalar>::state_fault(state));
    const Setpoint<Scalar>& sp = held_setpoint_.hold(setpoint, state, status);
    const AttitudeTrig<Scalar> trig = AttitudeTrig<Scalar>::from(state[StateIndex::theta], state[StateIndex::phi]);
    const Matrix3<Scalar> r = rotation_matrix(state[StateIndex::psi], trig);
    const Vector3<Scalar> eta_dot(state[StateIndex::psi_dot], state[StateIndex::theta_dot], state[StateIndex::phi_dot]);
    const Vector3<Scalar> omega = body_rates(trig, eta_dot);  // W, body frame

    const Vector3<Scalar> force = desired_force(sp, state, status);  // F (N), inertial
    const Scalar thrust = dot3(force, r.col(2));                     // f = F . R e3
    const Matrix3<Scalar> r_d = desired_rotation(force, sp.yaw);
    const Vector3<Scalar> jerk = setpoint_jerk(sp, dt, status);
    // e_R = (R_d^T R - R^T R_d)^v / 2, e_W = W - R^T R_d W_d
    const Matrix3<Scalar> rdt_r = transpose_times(r_d, r);
    const Vector3<Scalar> e_r =
        Scalar(0.5) * Vector3<Scalar>(rdt_r(2, 1) - rdt_r(1, 2), rdt_r(0, 2) - rdt_r(2, 0), rdt_r(1, 0) - rdt_r(0, 1));
    const Vector3<Scalar> omega_r = transpose_times(rdt_r, desired_rates(r_d, force, jerk, sp.yaw_rate));
    const Vector3<Scalar> e_w = omega - omega_r;
    // M = J (-k_R e_R - k_W e_W) + W x J W - J (W x R^T R_d W_d), with dW_d/dt taken as 0
    const GeometricGains<Scalar>& g = config_.gains;
    const Vector3<Scalar> angular = -(g.attitude.cwiseProduct(e_r) + g.rate.cwiseProduct(e_w));
    const Vector3<Scalar>& inertia = vehicle_.inertia;
    const Vector3<Scalar> torque =
        inertia.cwiseProduct(angular - cross3(omega, omega_r)) + gyroscopic_term(omega, inertia);

    const Vector3<Scalar> position_error = sp.position - position(state);
    if (dot3(position_error, position_error) > tracking_error_squared_ ||
        trig.c_theta * trig.c_phi < cos_tracking_tilt_) {
      status |= status_tracking_lost;
    }
    out.surface.setZero();
    out.accel_command = force / vehicle_.mass;
    out.angular_accel_command = angular;
    // R_d's ZYX pitch and roll, -asin(r20) and atan2(r21, r22), as arctangents: the tilt limit
    // keeps r22 = cos(theta) cos(phi) > 0
    out.theta_ref = arctan(-r_d(2, 0) / sqrt_nonnegative(r_d(2, 1) * r_d(2, 1) + r_d(2, 2) * r_d(2, 2)));
    out.phi_ref = arctan(r_d(2, 1) / r_d(2, 2));
    out.thrust_request = thrust;
    out.torque_request = torque;
    if (!all_finite_scalars(thrust, torque[0], torque[1], torque[2], out.theta_ref, out.phi_ref)) {
      have_last_accel_ = false;
      return safe_output(out, status | status_internal_nonfinite);
    }
    rotor_drive_.drive(out, thrust, torque, status, measured_rotor_speed);
  }

 private:
  void precompute() {
    guard_ = InputGuard<Scalar>::from(config_.limits);
    rotor_drive_ = RotorDrive<Scalar>::from(vehicle_, config_.gains.rotor_speed_gain);
    tan_max_tilt_ = std::tan(config_.limits.max_tilt);
    tracking_error_squared_ = config_.limits.max_tracking_error * config_.limits.max_tracking_error;
    cos_tracking_tilt_ = std::cos(config_.limits.max_tracking_tilt);
  }

  // F = m (-k_x e_x - k_v e_v + a_d + g e3), its vertical part at least m min_vertical_accel and
  // its tilt at most max_tilt (the horizontal part scaled, its direction kept).
  Vector3<Scalar> desired_force(const Setpoint<Scalar>& sp, const BodyState<Scalar>& state, std::uint32_t& status) {
    const GeometricGains<Scalar>& g = config_.gains;
    const Vector3<Scalar> e_x = position(state) - sp.position, e_v = velocity(state) - sp.velocity;
    Vector3<Scalar> a = -(g.position.cwiseProduct(e_x) + g.velocity.cwiseProduct(e_v)) + sp.acceleration;
    a[2] += vehicle_.gravity;
    if (!(a[2] >= config_.limits.min_vertical_accel)) {
      a[2] = config_.limits.min_vertical_accel;
      status |= status_vertical_accel_limited;
    }
    const Scalar horizontal = std::sqrt(a[0] * a[0] + a[1] * a[1]), most = a[2] * tan_max_tilt_;
    if (horizontal > most) {
      const Scalar scale = most / horizontal;
      a[0] *= scale;
      a[1] *= scale;
      status |= status_tilt_limited;
    }
    return vehicle_.mass * a;
  }

  // R_d = [b1d b2d b3d]: b3d along F, b2d = b3d x b1c / |b3d x b1c| with b1c the desired heading,
  // b1d = b2d x b3d. The tilt limit keeps |b3d x b1c| >= cos(max_tilt) > 0.
  static Matrix3<Scalar> desired_rotation(const Vector3<Scalar>& force, Scalar yaw) {
    const Vector3<Scalar> b3 = force / norm3(force);
    const SinCos<Scalar> heading = sin_cos(yaw);
    const Vector3<Scalar> b1c(heading.cos, heading.sin, Scalar(0));
    const Vector3<Scalar> b3_cross_b1c = cross3(b3, b1c);
    const Vector3<Scalar> b2 = b3_cross_b1c / norm3(b3_cross_b1c);
    Matrix3<Scalar> r_d;
    r_d.col(0) = cross3(b2, b3);
    r_d.col(1) = b2;
    r_d.col(2) = b3;
    return r_d;
  }

  // The setpoint's jerk: the change of its acceleration since the last update over dt; zero with
  // jerk_feedforward off, on the first update and while dt is invalid.
  Vector3<Scalar> setpoint_jerk(const Setpoint<Scalar>& sp, Scalar dt, std::uint32_t status) {
    Vector3<Scalar> jerk = Vector3<Scalar>::Zero();
    if (!config_.jerk_feedforward) return jerk;
    const bool dt_valid = (status & status_dt_invalid) == 0;
    if (have_last_accel_ && dt_valid) jerk = (sp.acceleration - last_accel_) / dt;
    if (dt_valid) {
      last_accel_ = sp.acceleration;
      have_last_accel_ = true;
    }
    return jerk;
  }

  // W_d in the desired body frame: the rate at which b3d turns under the jerk, h = (m / |F|)
  // (j - (b3d . j) b3d), W_d = (-h . b2d, h . b1d, yaw rate (b3d . e3)), as controller_lee.c.
  Vector3<Scalar> desired_rates(const Matrix3<Scalar>& r_d, const Vector3<Scalar>& force, const Vector3<Scalar>& jerk,
                                Scalar yaw_rate) const {
    const Vector3<Scalar> b3 = r_d.col(2);
    const Vector3<Scalar> h = (vehicle_.mass / norm3(force)) * (jerk - dot3(b3, jerk) * b3);
    return {-dot3(h, r_d.col(1)), dot3(h, r_d.col(0)), yaw_rate * b3[2]};
  }

  // Hover thrust m g, no torque, as SlidingModeController's; all-zero with an invalid configuration.
  void safe_output(ControlOutput<Scalar>& out, std::uint32_t status) const {
    rotor_drive_.drive_safe(out, config_error_ == nullptr, vehicle_.mass * vehicle_.gravity, status);
  }

  VehicleParams<Scalar> vehicle_;
  GeometricConfig<Scalar> config_;
  const char* config_error_ = nullptr;
  // worked out once (precompute)
  InputGuard<Scalar> guard_{};
  RotorDrive<Scalar> rotor_drive_{};
  Scalar tan_max_tilt_ = Scalar(0), tracking_error_squared_ = Scalar(0), cos_tracking_tilt_ = Scalar(0);
  // state between updates
  HeldSetpoint<Scalar> held_setpoint_;
  Vector3<Scalar> last_accel_ = Vector3<Scalar>::Zero();  // the setpoint's acceleration at the last valid dt
  bool have_last_accel_ = false;
};

}  // namespace quadsmc
