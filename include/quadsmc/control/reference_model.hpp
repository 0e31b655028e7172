// quadsmc: the position reference model: what the position laws track, a copy of the setpoint
// that starts where the vehicle is and joins the setpoint along a path the vehicle can fly
// (docs/gain-design.md, "Reference model"). A step, a jump or a start away from the setpoint
// becomes a smooth approach, so the laws see a small error; on a setpoint the model has joined,
// it is the setpoint itself.
#pragma once

#include <cmath>

#include "quadsmc/core/math.hpp"
#include "quadsmc/core/types.hpp"

namespace quadsmc {

/// The reference model's parameters. bandwidth = 0 switches it off (the laws track the setpoint).
template <class Scalar>
struct ReferenceModelParams {
  /// w_r: the model's approach is the critically damped (s + w_r)^2 (rad/s). 0: off.
  Scalar bandwidth = Scalar(0);
  /// A: bound on |acceleration the model adds to the setpoint's| (m/s^2).
  Scalar max_accel = Scalar(3);
  /// V: bound on |velocity the model adds to the setpoint's| (m/s).
  Scalar max_speed = Scalar(1.2);
  /// T_lead: the setpoint's acceleration is given T_lead ahead, a_d + T_lead j_d with j_d its
  /// rate between ticks, to offset the lag from the acceleration command to the vehicle's (s).
  Scalar lead_time = Scalar(0);

  template <class Other>
  ReferenceModelParams<Other> cast() const {
    return {Other(bandwidth), Other(max_accel), Other(max_speed), Other(lead_time)};
  }
};

/// r'' = a_d + sat_A(2 w_r (v_d + sat_V(w_r/2 (p_d - r)) - r')): a cascade of a position and a
/// velocity loop on the model's own state r, around the setpoint's feed-forward. Unsaturated, its
/// offset from the setpoint obeys e'' + 2 w_r e' + w_r^2 e = 0 for any setpoint path, so it joins
/// a moving setpoint with no lasting error. The bounds hold the added velocity below V and the
/// added acceleration below A; approaching a still target the velocity loop brakes along
/// v = (w_r/2) e, which does not overshoot while A >= (w_r/2) V. The acceleration it gives the
/// laws also carries the lead T_lead j_d (bounded by A), which its own state does not integrate.
template <class Scalar>
class PositionReferenceModel {
 public:
  /// Below this share of A the model is taken to have joined its setpoint (joining()).
  static constexpr double joined_fraction = 0.05;

  /// The next update starts the model on the vehicle.
  void reset() { started_ = false; }

  /// The reference at this tick (position(), velocity(), acceleration()). `dt` is the time since
  /// the previous update, over which the model's state advances with the acceleration it gave
  /// then; with dt_valid false it is held. The first update after reset() starts at `position`
  /// and `velocity` (the vehicle's).
  QUADSMC_ALWAYS_INLINE void update(const ReferenceModelParams<Scalar>& p, const Vector3<Scalar>& target_position,
                                    const Vector3<Scalar>& target_velocity, const Vector3<Scalar>& target_accel,
                                    const Vector3<Scalar>& position, const Vector3<Scalar>& velocity, Scalar dt,
                                    bool dt_valid) {
    if (!started_) {
      position_ = position;
      velocity_ = velocity;
      added_accel_.setZero();
      target_accel_ = target_accel;
      lead_.setZero();
      started_ = true;
    } else if (dt_valid) {
      // over the step: the added acceleration held, the setpoint's taken linear between its two
      // ticks, so that on a joined setpoint the model integrates a_d to second order in dt
      const Scalar half_dt_squared = Scalar(0.5) * dt * dt;
      position_ +=
          velocity_ * dt +
          (added_accel_ + (target_accel_ * Scalar(2) + target_accel) * (Scalar(1) / Scalar(3))) * half_dt_squared;
      velocity_ += (added_accel_ + (target_accel_ + target_accel) * Scalar(0.5)) * dt;
      lead_ = limit_norm((target_accel - target_accel_) * (p.lead_time / dt), p.max_accel);
      target_accel_ = target_accel;
    }
    const Scalar w = p.bandwidth;
    const Vector3<Scalar> added_velocity = limit_norm((target_position - position_) * (Scalar(0.5) * w), p.max_speed);
    const Vector3<Scalar> added_accel =
        limit_norm((target_velocity + added_velocity - velocity_) * (Scalar(2) * w), p.max_accel);
    const Scalar joined = Scalar(joined_fraction) * p.max_accel;
    for (int i = 0; i < 3; ++i) joining_[i] = std::fabs(added_accel[i]) > joined;
    added_accel_ = added_accel;
    accel_ = target_accel + added_accel + lead_;
  }

  /// The reference (inertial frame): m, m/s, m/s^2.
  const Vector3<Scalar>& position() const { return position_; }
  const Vector3<Scalar>& velocity() const { return velocity_; }
  const Vector3<Scalar>& acceleration() const { return accel_; }

  /// True while the model still adds more than joined_fraction of A to the setpoint's
  /// acceleration along `axis` (0, 1, 2: x, y, z): on its way to the setpoint, not on it.
  bool joining(int axis) const { return joining_[axis]; }

 private:
  static QUADSMC_ALWAYS_INLINE Vector3<Scalar> limit_norm(const Vector3<Scalar>& v, Scalar bound) {
    const Scalar squared = v.squaredNorm();
    if (squared <= bound * bound) return v;
    return v * (bound / sqrt_nonnegative(squared));
  }

  Vector3<Scalar> position_ = Vector3<Scalar>::Zero(), velocity_ = Vector3<Scalar>::Zero(),
                  accel_ = Vector3<Scalar>::Zero();
  Vector3<Scalar> added_accel_ = Vector3<Scalar>::Zero(), target_accel_ = Vector3<Scalar>::Zero();  // of the last tick
  Vector3<Scalar> lead_ = Vector3<Scalar>::Zero();  // T_lead j_d, at most A
  bool started_ = false;
  bool joining_[3] = {false, false, false};
};

}  // namespace quadsmc
