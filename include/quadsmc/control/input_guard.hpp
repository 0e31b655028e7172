// quadsmc: what every controller checks before its laws run: the state, the setpoint and dt
// against the plausibility limits (SmcLimits), and the setpoint it holds when a new one is
// refused (docs/reliability.md, "The controller's inputs"). Shared by all of quadsmc's controllers,
// so that each reports a bad input with the same status bits.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/control/setpoint.hpp"
#include "quadsmc/control/smc_config.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/core/detail/float_bits.hpp"
#include "quadsmc/core/math.hpp"
#include "quadsmc/model/state.hpp"

namespace quadsmc {

/// The plausibility limits in the form the hot path tests them (RangeCheck's bounds).
template <class Scalar>
class InputGuard {
 public:
  static InputGuard from(const SmcLimits<Scalar>& l) {
    InputGuard g;
    g.position_ = Check::bound(l.max_position);
    g.speed_ = Check::bound(l.max_speed);
    g.angle_ = Check::bound(l.max_angle);
    g.rate_ = Check::bound(l.max_rate);
    g.max_dt_ = Check::bound(l.max_dt);
    g.max_dt_value_ = l.max_dt;
    return g;
  }

  /// Status bits of a bad setpoint and a bad dt (both are checked before a bad state is refused,
  /// so that the status names every fault).
  QUADSMC_ALWAYS_INLINE std::uint32_t setpoint_and_dt(const Setpoint<Scalar>& setpoint, Scalar dt) const {
    std::uint32_t status = status_ok;
    if (!setpoint_in_range(setpoint)) {
      status |= setpoint_finite(setpoint) ? status_setpoint_out_of_range : status_setpoint_nonfinite;
    }
    if (!dt_in_range(dt)) status |= status_dt_invalid;
    return status;
  }

  /// Finite and within the plausibility limits.
  bool state_in_range(const BodyState<Scalar>& s) const {
    Check check;
    for (int i = 0; i < 3; ++i) {
      check.check(s[2 * i], position_);
      check.check(s[2 * i + 1], speed_);
      check.check(s[StateIndex::psi + 2 * i], angle_);
      check.check(s[StateIndex::psi + 2 * i + 1], rate_);
    }
    return check.ok();
  }

  /// The status bit of a state state_in_range() refused.
  static std::uint32_t state_fault(const BodyState<Scalar>& state) {
    return all_finite(state) ? status_state_out_of_range : status_state_nonfinite;
  }

 private:
  using Check = RangeCheck<Scalar>;

  static bool setpoint_finite(const Setpoint<Scalar>& s) {
    using std::isfinite;
    return all_finite(s.position) && all_finite(s.velocity) && all_finite(s.acceleration) && isfinite(s.yaw) &&
           isfinite(s.yaw_rate) && isfinite(s.yaw_accel);
  }
  // dt in (0, max_dt]. For float and double one unsigned comparison of bit patterns: positive
  // floats order like their patterns, and +-0, negative numbers, infinity and NaN fall outside.
  bool dt_in_range(Scalar dt) const {
    if constexpr (detail::has_magnitude_bits<Scalar>) {
      return detail::bit_pattern(dt) - 1u < max_dt_.value;
    } else {
      return std::isgreater(dt, Scalar(0)) && std::islessequal(dt, max_dt_value_);
    }
  }
  bool setpoint_in_range(const Setpoint<Scalar>& s) const {
    Check check;
    check.check(s.yaw, angle_);
    check.check(s.yaw_rate, rate_);
    check.check(s.yaw_accel, rate_);
    for (int i = 0; i < 3; ++i) {
      check.check(s.position[i], position_);
      check.check(s.velocity[i], speed_);
      check.check(s.acceleration[i], speed_);
    }
    return check.ok();
  }

  typename Check::Bound position_{}, speed_{}, angle_{}, rate_{}, max_dt_{};
  Scalar max_dt_value_ = Scalar(0);
};

/// The setpoint the laws track: the new one if valid, else the last valid one, else (before any)
/// the current position and heading.
template <class Scalar>
class HeldSetpoint {
 public:
  const Setpoint<Scalar>& hold(const Setpoint<Scalar>& setpoint, const BodyState<Scalar>& state, std::uint32_t status) {
    if ((status & (status_setpoint_nonfinite | status_setpoint_out_of_range)) == 0) {
      if constexpr (detail::has_magnitude_bits<Scalar>) {
        detail::copy_packed<Scalar, 12>(setpoint_, setpoint);  // 8 instructions on a Cortex-M4F
      } else {
        setpoint_ = setpoint;
      }
      held_ = true;
    } else if (!held_) {
      setpoint_ = Setpoint<Scalar>{};
      setpoint_.position = position(state);
      setpoint_.yaw = state[StateIndex::psi];
      held_ = true;
    }
    return setpoint_;
  }
  /// Forgets it: the next hold() starts again.
  void reset() { held_ = false; }
  /// True once a setpoint is held (the first update has run).
  bool held() const { return held_; }

 private:
  Setpoint<Scalar> setpoint_;
  bool held_ = false;
};

}  // namespace quadsmc
