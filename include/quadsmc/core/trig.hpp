// quadsmc: sine, cosine and arctangent for the models, the controller and the references.
// One Cody-Waite reduction by pi/2 shared by sin and cos, then minimax polynomials on
// [-pi/4, pi/4] (core/detail/trig_kernels.hpp). Beyond the range where the reduction is exact
// (|x| > 1e5 in double, 1e4 in float) it calls std::sin and std::cos; a non-finite input gives
// NaN without raising an FP exception. Accuracy (tests/core/test_trig.cpp, against a reference
// of higher precision): sin and cos within 1.5 ulp for |x| <= pi and 2.5 ulp up to 1e5 in
// double, 2 ulp for |x| <= pi in float, absolute error at most 2^-52 (double) and 1.5 * 2^-24
// (float) over the fast range; arctan within 1 ulp (double) and 3 ulp (float).
#pragma once

#include <cmath>

#include "quadsmc/core/build.hpp"
#include "quadsmc/core/detail/trig_kernels.hpp"

namespace quadsmc {

/// sin(x) and cos(x) with one shared range reduction.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE SinCos<Scalar> sin_cos(Scalar x) {
  using std::cos;
  using std::sin;
  if constexpr (detail::fast_trig<Scalar>) {
    using R = detail::TrigReduction<Scalar>;
    // on |x|, the sign put back at the end: sin odd and cos even bit for bit, sin(-0) = -0
    const Scalar a = std::fabs(x);
    // fabs and the quiet comparisons raise no FP exception for NaN, which fails both and takes
    // the slow path
    if (std::islessequal(a, Scalar(0.7853981633974483))) {  // |x| <= pi/4 (attitude angles): n = 0, the same bits
      const SinCos<Scalar> k = detail::sin_cos_kernel(a);
      return {std::signbit(x) ? -k.sin : k.sin, k.cos};
    }
    if (!std::islessequal(a, R::fast_range)) return detail::sin_cos_outside_fast_range(x);
    const Scalar n = (a * R::two_over_pi + R::round_shift) - R::round_shift;  // nearest integer to |x| 2/pi
    const Scalar r = ((a - n * R::pio2_1) - n * R::pio2_2) - n * R::pio2_3;   // |x| - n pi/2, |r| <= pi/4
    const SinCos<Scalar> k = detail::sin_cos_kernel(r);
    // quadrant q = n mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s); selects, not branches
    const int q = static_cast<int>(n);
    const bool swap = (q & 1) != 0;
    const Scalar s = swap ? k.cos : k.sin, c = swap ? k.sin : k.cos;
    const bool negate_sin = ((q & 2) != 0) != std::signbit(x), negate_cos = (((q + 1) & 2) != 0);
    return {negate_sin ? -s : s, negate_cos ? -c : c};
  } else {
    return {sin(x), cos(x)};
  }
}

/// atan(x), in (-pi/2, pi/2); NaN for NaN.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar arctan(Scalar x) {
  if (std::isnan(x)) return x;
  return detail::arctan_not_nan(x);
}

/// atan2(y, x) in [-pi, pi] from arctan: the smaller of |y/x| and |x/y| goes to the kernel, the
/// quadrant is added after. atan2(0, 0) = 0; NaN for NaN.
template <class Scalar>
inline Scalar arctan2(Scalar y, Scalar x) {
  if (std::isnan(x) || std::isnan(y)) return x + y;
  const Scalar half_pi = Scalar(1.57079632679489661923), pi_ = Scalar(3.14159265358979323846);
  const Scalar ax = std::fabs(x), ay = std::fabs(y);
  if (!(ax > Scalar(0) || ay > Scalar(0))) return std::signbit(x) ? std::copysign(pi_, y) : y;
  if (ax >= ay) {
    const Scalar a = detail::arctan_not_nan(y / x);
    return x > Scalar(0) ? a : (std::signbit(y) ? a - pi_ : a + pi_);
  }
  return std::copysign(half_pi, y) - detail::arctan_not_nan(x / y);
}

namespace detail {
// sin_cos of two angles: when both are within pi/4 (pitch and roll in flight) the two kernels
// run side by side, sharing their constants; the same bits as two sin_cos calls.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE void sin_cos_pair(Scalar x, Scalar y, SinCos<Scalar>& of_x, SinCos<Scalar>& of_y) {
  if constexpr (fast_trig<Scalar>) {
    const Scalar ax = std::fabs(x), ay = std::fabs(y);
    const Scalar quarter_pi = Scalar(0.7853981633974483);
    if (std::islessequal(ax, quarter_pi) && std::islessequal(ay, quarter_pi)) {
      const SinCos<Scalar> kx = sin_cos_kernel(ax), ky = sin_cos_kernel(ay);
      of_x = {std::signbit(x) ? -kx.sin : kx.sin, kx.cos};
      of_y = {std::signbit(y) ? -ky.sin : ky.sin, ky.cos};
      return;
    }
  }
  of_x = sin_cos(x);
  of_y = sin_cos(y);
}

}  // namespace detail

}  // namespace quadsmc
