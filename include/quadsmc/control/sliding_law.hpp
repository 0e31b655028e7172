// quadsmc: one channel's sliding-mode law, eq. (25) with the switching-term sign corrected in
// docs/model.md, the conditional integration of its optional integral surface, and the
// super-twisting law on the same surface.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/core/math.hpp"

namespace quadsmc {

/// Switching function of the sliding-mode laws: sign(S) in the paper (eq. 25), or a
/// boundary layer of half-width Phi to remove chattering (docs/model.md, "The sliding-mode laws").
enum class SwitchingFunction : std::uint8_t {
  sign,        ///< sign(S): ideal sliding mode, chatters under sampling
  saturation,  ///< sat(S / Phi): linear inside |S| < Phi
  tanh,        ///< tanh(S / Phi): smooth
};

template <class Scalar>
Scalar switching(SwitchingFunction kind, Scalar surface, Scalar boundary_layer) {
  using std::tanh;
  switch (kind) {
    case SwitchingFunction::sign:
      return surface > Scalar(0) ? Scalar(1) : (surface < Scalar(0) ? Scalar(-1) : Scalar(0));
    case SwitchingFunction::saturation: return clamp_abs(surface / boundary_layer, Scalar(1));
    case SwitchingFunction::tanh: return tanh(surface / boundary_layer);
  }
  return Scalar(0);
}

/// The law on each channel's surface S = edot + lambda e.
enum class SlidingAlgorithm : std::uint8_t {
  first_order,     ///< eq. (25): k sw(S), with the switching function of SwitchingFunction
  super_twisting,  ///< Levant's second-order law: (k/Phi) S + k1 |S|^(1/2) sign(S) + w, w' = k2 sign(S)
};

/// The gains of one channel, with 1/Phi worked out once.
template <class Scalar>
struct SlidingLaw {
  Scalar lambda;              ///< surface slope (1/s)
  Scalar k;                   ///< switching gain: m/s^2 (x, y, z), rad/s^2 (angles)
  Scalar boundary_layer;      ///< Phi: m/s (x, y, z), rad/s (angles)
  Scalar inv_boundary_layer;  ///< 1/Phi
  Scalar integral_gain;       ///< lambda_I of the integral surface (1/s^2); 0: the paper's law
  Scalar twisting_root_gain;  ///< k1 of super-twisting: (m/s)^(1/2)/s (x, y, z), rad^(1/2)/s^(3/2) (angles)
  Scalar twisting_sign_gain;  ///< k2 of super-twisting: m/s^3 (x, y, z), rad/s^3 (angles)

  /// sw(S); sat multiplies by the stored 1/Phi.
  QUADSMC_ALWAYS_INLINE Scalar switch_term(SwitchingFunction kind, Scalar surface) const {
    if (kind == SwitchingFunction::saturation) return clamp_abs(surface * inv_boundary_layer, Scalar(1));
    return switching(kind, surface, boundary_layer);
  }
};

/// What one law is told: the error e = reference - measured, its rate, and the reference's
/// second derivative.
template <class Scalar>
struct ChannelError {
  Scalar error;
  Scalar error_rate;
  Scalar reference_accel;
};

/// S = edot + lambda e;  v = xdd_d + lambda edot + k sw(S). Writes S, returns v.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar sliding_law(const SlidingLaw<Scalar>& law, SwitchingFunction kind,
                                                ChannelError<Scalar> e, Scalar& surface) {
  const Scalar s = e.error_rate + law.lambda * e.error;
  const Scalar v = e.reference_accel + law.lambda * e.error_rate + law.k * law.switch_term(kind, s);
  surface = s;  // written last: `surface` may alias the gains, which would then be read again
  return v;
}

/// With the integral surface I = int(e): S = edot + lambda e + lambda_I I;
/// v = xdd_d + lambda edot + lambda_I e + k sw(S).
template <class Scalar>
Scalar integral_sliding_law(const SlidingLaw<Scalar>& law, SwitchingFunction kind, ChannelError<Scalar> e,
                            Scalar integral, Scalar& surface) {
  const Scalar s = e.error_rate + law.lambda * e.error + law.integral_gain * integral;
  const Scalar v =
      e.reference_accel + law.lambda * e.error_rate + law.integral_gain * e.error + law.k * law.switch_term(kind, s);
  surface = s;
  return v;
}

/// Super-twisting (Levant, Int. J. Control 58(6), 1993; docs/gain-design.md, "Super-twisting")
/// with the first-order law's linear term (Moreno and Osorio, IEEE TAC 57(4), 2012):
/// v = xdd_d + lambda edot + (k/Phi) S + k1 |S|^(1/2) sign(S) + w. The control is continuous in S: the
/// discontinuous sign(S) acts only through w' = k2 sign(S), so that S and S' reach 0 in finite time
/// under a disturbance whose rate is bounded, without a boundary layer. Writes S, returns v.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar super_twisting_law(const SlidingLaw<Scalar>& law, ChannelError<Scalar> e,
                                                       Scalar twisting, Scalar& surface) {
  const Scalar s = e.error_rate + law.lambda * e.error;
  const Scalar root = sqrt_nonnegative(std::fabs(s));
  const Scalar v = e.reference_accel + law.lambda * e.error_rate + law.k * law.inv_boundary_layer * s +
                   law.twisting_root_gain * (s < Scalar(0) ? -root : root) + twisting;
  surface = s;
  return v;
}

/// One explicit Euler step of w' = k2 sign(S) for the next update, held while not `enabled`
/// (saturation, a bad dt, the reference model joining) and bounded by |w| <= max_accel.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar twisting_step(const SlidingLaw<Scalar>& law, Scalar surface, Scalar twisting,
                                                  Scalar dt, bool enabled, Scalar max_accel) {
  const Scalar rate = law.twisting_sign_gain * dt;
  if (enabled) twisting += surface > Scalar(0) ? rate : (surface < Scalar(0) ? -rate : Scalar(0));
  return clamp_abs(twisting, max_accel);
}

/// The surface S at which k sw(S) is `accel`: the inverse of the switching term, for an integral
/// carried through a change of gains. Saturation and tanh are inverted within their range
/// (clamped to it); sign has no inverse, and `surface_now` is kept.
template <class Scalar>
Scalar surface_for_switch_accel(const SlidingLaw<Scalar>& law, SwitchingFunction kind, Scalar accel,
                                Scalar surface_now) {
  using std::log;
  if (!(law.k > Scalar(0))) return surface_now;
  const Scalar ratio = accel / law.k;
  switch (kind) {
    case SwitchingFunction::saturation: return law.boundary_layer * clamp_abs(ratio, Scalar(1));
    case SwitchingFunction::tanh: {
      const Scalar r = clamp_abs(ratio, Scalar(0.999));
      return law.boundary_layer * Scalar(0.5) * log((Scalar(1) + r) / (Scalar(1) - r));  // atanh(r)
    }
    case SwitchingFunction::sign: break;
  }
  return surface_now;
}

/// One step of I = int(e) dt with conditional integration (docs/gain-design.md): only near the
/// surface (|S| < Phi, not while reaching it) and while `enabled`; then |lambda_I I| is bounded
/// by max_integral_accel.
template <class Scalar>
Scalar integrate_error(const SlidingLaw<Scalar>& law, ChannelError<Scalar> e, Scalar integral, Scalar dt, bool enabled,
                       Scalar max_integral_accel) {
  const Scalar reaching = e.error_rate + law.lambda * e.error + law.integral_gain * integral;
  const bool near = reaching < law.boundary_layer && reaching > -law.boundary_layer;
  if (enabled && near) integral += e.error * dt;
  const Scalar bound = max_integral_accel / law.integral_gain;
  return clamp(integral, -bound, bound);
}

}  // namespace quadsmc
