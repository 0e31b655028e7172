// quadsmc: what drives the motors: the voltages that bring the rotors to their commanded speeds
// (eq. (14) inverted, with a rotor speed loop when the speeds are measured), and the normalised
// command of a throttle-driven ESC through the rotor's thrust curve.
#pragma once

#include "quadsmc/control/mixer.hpp"
#include "quadsmc/core/math.hpp"
#include "quadsmc/model/rotor.hpp"

namespace quadsmc {

/// eq. (14) inverted for wdot = k_w (w_cmd - w) and divided through by b once:
/// V = speed_gain (w_cmd - w) + friction_const + (friction_lin + friction_quad w) w, in [0, V_max].
template <class Scalar>
struct MotorVoltageMap {
  Scalar speed_gain;                                 ///< k_w / b (V s/rad); 0 without a speed loop
  Scalar friction_const;                             ///< beta0 / b (V)
  Scalar friction_lin;                               ///< beta1 / b (V s/rad)
  Scalar friction_quad;                              ///< beta2 / b (V s^2/rad^2)
  Scalar voltage_max;                                ///< V_max (V)
  typename RangeCheck<Scalar>::Bound reading_bound;  ///< a speed reading beyond 2 w_max is refused

  /// `speed_loop_gain` k_w (1/s) is the bandwidth of the rotor speed loop.
  static MotorVoltageMap from(const RotorParams<Scalar>& r, Scalar speed_loop_gain) {
    const Scalar inv_motor_gain = Scalar(1) / r.motor_gain;
    return {speed_loop_gain * inv_motor_gain,
            r.friction_const * inv_motor_gain,
            r.friction_lin * inv_motor_gain,
            r.friction_quad * inv_motor_gain,
            r.voltage_max,
            RangeCheck<Scalar>::bound(Scalar(2) * max_rotor_speed(r))};
  }

  /// Voltages for the commanded speeds. With `measured` speeds (finite, within 2 w_max; negative
  /// readings count as 0) and a speed loop, the loop closes on them; otherwise the steady-state
  /// feed-forward w = w_cmd, 0 V for a stopped rotor. Returns false when `measured` was given
  /// but refused.
  QUADSMC_ALWAYS_INLINE bool voltages(const Vector4<Scalar>& command, const Vector4<Scalar>* measured,
                                      Vector4<Scalar>& voltage) const {
    const bool feedback = measured != nullptr && speed_gain > Scalar(0);
    bool feedback_valid = feedback;
    if (feedback) {
      RangeCheck<Scalar> check;
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) check.check((*measured)[i], reading_bound);
      feedback_valid = check.ok();
    }
    // locals: the stores to `voltage` cannot alias them
    const Scalar gain = feedback_valid ? speed_gain : Scalar(0);
    const Scalar beta0 = friction_const, beta1 = friction_lin, beta2 = friction_quad, v_max = voltage_max;
    const auto drive = [&](Scalar speed_command, Scalar speed) QUADSMC_ALWAYS_INLINE {
      return clamp(gain * (speed_command - speed) + beta0 + (beta1 + beta2 * speed) * speed, Scalar(0), v_max);
    };
    if (feedback_valid) {
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) {
        const Scalar reading = (*measured)[i];
        voltage[i] = drive(command[i], reading > Scalar(0) ? reading : Scalar(0));
      }
    } else {
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) voltage[i] = command[i] > Scalar(0) ? drive(command[i], command[i]) : Scalar(0);
    }
    return !feedback || feedback_valid;
  }
};

/// The normalised command u in [0, 1] of each rotor: the thrust curve F / F_max = (1 - a) u + a u^2
/// (rotor.thrust_curve = a) solved for u, written u = 2 f / (sqrt((1 - a)^2 + 4 a f) + (1 - a)) with
/// f = F / F_max: the root (sqrt((1 - a)^2 + 4 a f) - (1 - a)) / (2 a) without its cancellation,
/// which in float gave 0 for every f once a < 1e-7 and NaN for a denormal a. u = f at a = 0.
template <class Scalar>
struct MotorCommandMap {
  Vector4<Scalar> inv_force_max;  ///< 1 / F_max,i (1/N)
  Scalar inv_speed_max;           ///< 1 / w_max (s/rad): u = w / w_max at a = 1
  Scalar linear;                  ///< 1 - a
  Scalar four_a;                  ///< 4 a
  bool speed_proportional;        ///< a = 1

  static MotorCommandMap from(const RotorParams<Scalar>& r, const MixerConstants<Scalar>& mixer) {
    const Scalar a = r.thrust_curve;
    return {mixer.rotor_force_max.cwiseInverse(), Scalar(1) / max_rotor_speed(r), Scalar(1) - a, Scalar(4) * a,
            exactly(a, Scalar(1))};
  }

  QUADSMC_ALWAYS_INLINE void commands(const Vector4<Scalar>& rotor_force, const Vector4<Scalar>& rotor_speed,
                                      Vector4<Scalar>& command) const {
    if (speed_proportional) {  // F / F_max = u^2: u = sqrt(F / F_max) = w / w_max
      QUADSMC_UNROLL
      for (int i = 0; i < 4; ++i) command[i] = clamp(rotor_speed[i] * inv_speed_max, Scalar(0), Scalar(1));
      return;
    }
    QUADSMC_UNROLL
    for (int i = 0; i < 4; ++i) {
      const Scalar f = clamp(rotor_force[i] * inv_force_max[i], Scalar(0), Scalar(1));
      const Scalar denominator = sqrt_nonnegative(linear * linear + four_a * f) + linear;  // > 0: a < 1 here
      command[i] = clamp(Scalar(2) * f / denominator, Scalar(0), Scalar(1));
    }
  }
};

}  // namespace quadsmc
