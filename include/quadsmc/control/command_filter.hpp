// quadsmc: the command filter that gives the desired roll and pitch their first and second
// derivatives (docs/model.md: the paper does not say how they are obtained).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "quadsmc/core/build.hpp"

namespace quadsmc {

/// How the derivatives of the desired roll and pitch are obtained.
enum class DesiredAngleDerivatives : std::uint8_t {
  zero,            ///< thetadot_d = thetadd_d = 0: the attitude law treats them as disturbances
  command_filter,  ///< a critically damped 2nd-order filter whose output and derivatives are the reference
};

/// A reference angle with its rate and acceleration (rad, rad/s, rad/s^2).
template <class Scalar>
struct AngleReference {
  Scalar angle, rate, accel;
};

/// N critically damped second-order filters xdd_f = wn^2 (r - x_f) - 2 wn xd_f. Each step is
/// the exact solution over dt with r held, so it is stable for any dt.
template <class Scalar, std::size_t N>
class CommandFilter {
 public:
  explicit CommandFilter(Scalar natural_frequency = Scalar(1)) : frequency_(natural_frequency) {}

  /// The next update starts the filters at rest on their targets.
  void reset() { started_ = false; }

  /// A new natural frequency from the next step on; the filtered angles and rates are kept.
  void set_frequency(Scalar natural_frequency) {
    frequency_ = natural_frequency;
    step_ = Scalar(-1);  // exp(-wn dt) worked out again at the next step
  }

  /// The filters' outputs at this tick, then one step of dt towards `target`. With dt_valid
  /// false the filters are frozen: the same outputs, no step.
  QUADSMC_ALWAYS_INLINE void update(const Scalar (&target)[N], Scalar dt, bool dt_valid,
                                    AngleReference<Scalar> (&out)[N]) {
    using std::exp;
    if (!started_) {
      for (std::size_t i = 0; i < N; ++i) {
        value_[i] = target[i];
        rate_[i] = Scalar(0);
      }
      started_ = true;
    }
    if (dt_valid && std::islessgreater(dt, step_)) {  // exp only when the period changes
      step_ = dt;
      decay_ = exp(-frequency_ * dt);
    }
    const Scalar wn = frequency_, wn_squared = wn * wn, two_wn = Scalar(2) * wn, decay = decay_;
    QUADSMC_UNROLL
    for (std::size_t i = 0; i < N; ++i) {
      out[i] = {value_[i], rate_[i], wn_squared * (target[i] - value_[i]) - two_wn * rate_[i]};
    }
    if (!dt_valid) return;
    QUADSMC_UNROLL
    for (std::size_t i = 0; i < N; ++i) {
      // x_f - r and its mode decay as (offset + mode t) e^(-wn t)
      const Scalar offset = value_[i] - target[i];
      const Scalar mode = rate_[i] + wn * offset;
      value_[i] = target[i] + (offset + mode * dt) * decay;
      rate_[i] = (rate_[i] - wn * mode * dt) * decay;
    }
  }

 private:
  Scalar frequency_;                              // wn (rad/s)
  Scalar value_[N] = {}, rate_[N] = {};           // x_f (rad), xd_f (rad/s)
  Scalar step_ = Scalar(-1), decay_ = Scalar(1);  // the last dt (s) and exp(-wn dt)
  bool started_ = false;
};

}  // namespace quadsmc
