// quadsmc: small scalar helpers used by the models and the controller.
// Firmware-facing: no allocation, no exceptions, no I/O.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "quadsmc/config.hpp"

namespace quadsmc {

template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Vector4 = Eigen::Matrix<Scalar, 4, 1>;
template <class Scalar>
using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

template <class Scalar>
constexpr Scalar pi() {
  return Scalar(3.14159265358979323846264338327950288);
}

template <class Scalar>
constexpr Scalar clamp(Scalar value, Scalar lo, Scalar hi) {
  return value < lo ? lo : (value > hi ? hi : value);
}

/// clamp(value, -bound, bound) for a finite value and bound >= 0, in one test of |value| (the
/// common case inside the bound costs one comparison).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar clamp_abs(Scalar value, Scalar bound) {
  using std::copysign;
  using std::fabs;
  return fabs(value) > bound ? copysign(bound, value) : value;
}

/// Square root of an argument that is >= 0 by construction. On an FPU with single precision
/// (Cortex-M4F and the like) it is the VSQRT instruction alone, without the errno branch a
/// compiler puts around std::sqrt; elsewhere std::sqrt. The same IEEE result either way.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar sqrt_nonnegative(Scalar x) {
#if defined(__GNUC__) && defined(__ARM_FP) && (__ARM_FP & 4)
  if constexpr (std::is_same<Scalar, float>::value) {
    float root;
    __asm__("vsqrt.f32 %0, %1" : "=t"(root) : "t"(x));
    return root;
  }
#endif
  using std::sqrt;
  return sqrt(x);
}

/// Wraps an angle to (-pi, pi]. A non-finite input is returned unchanged.
template <class Scalar>
Scalar wrap_pi(Scalar angle) {
  using std::floor;
  using std::isfinite;
  // already wrapped: returned as is (the quiet comparison is false for NaN and raises nothing)
  if (std::isless(std::fabs(angle), pi<Scalar>())) return angle;
  if (!isfinite(angle)) return angle;
  const Scalar two_pi = Scalar(2) * pi<Scalar>();
  // angle - 2 pi * floor((pi - angle) / 2 pi) lies in (-pi, pi] up to rounding
  Scalar wrapped = angle + two_pi * floor((pi<Scalar>() - angle) / two_pi);
  if (wrapped <= -pi<Scalar>()) wrapped += two_pi;
  if (wrapped > pi<Scalar>()) wrapped -= two_pi;
  return wrapped;
}

namespace detail {
// IEEE 754 magnitude as an unsigned integer: for |x| the bit patterns are ordered like the
// values, with infinity above every finite value and NaN above infinity. Integer tests on them
// raise no floating-point exception, whatever x is.
template <class Scalar>
struct MagnitudeBits {};
template <>
struct MagnitudeBits<float> {
  using Bits = std::uint32_t;
  static constexpr Bits abs_mask = 0x7fffffffu;
  static constexpr int mantissa_bits = 23;
};
template <>
struct MagnitudeBits<double> {
  using Bits = std::uint64_t;
  static constexpr Bits abs_mask = 0x7fffffffffffffffull;
  static constexpr int mantissa_bits = 52;
};
// The bit pattern of x, sign included.
template <class Scalar>
typename MagnitudeBits<Scalar>::Bits bit_pattern(Scalar x) {
  static_assert(std::numeric_limits<Scalar>::is_iec559, "IEEE 754 floating point expected");
  typename MagnitudeBits<Scalar>::Bits bits;
  std::memcpy(&bits, &x, sizeof bits);
  return bits;
}
template <class Scalar>
typename MagnitudeBits<Scalar>::Bits magnitude_bits(Scalar x) {
  return bit_pattern(x) & MagnitudeBits<Scalar>::abs_mask;
}
template <class Scalar>
constexpr bool has_magnitude_bits = std::is_same<Scalar, float>::value || std::is_same<Scalar, double>::value;
}  // namespace detail

/// True when every entry is finite. No floating-point exception is raised for NaN or
/// infinity (safe with traps on). For float and double: one integer add and or per entry,
/// since a magnitude reaches the sign bit when one unit of exponent is added iff its
/// exponent is all ones (infinity or NaN).
template <class Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  using Scalar = typename Derived::Scalar;
  if constexpr (detail::has_magnitude_bits<Scalar>) {
    using Bits = typename detail::MagnitudeBits<Scalar>::Bits;
    constexpr Bits exponent_unit = Bits(1) << detail::MagnitudeBits<Scalar>::mantissa_bits;
    Bits any = 0;
    for (Eigen::Index i = 0; i < m.size(); ++i) any |= detail::magnitude_bits(m.derived().coeff(i)) + exponent_unit;
    return (any >> (sizeof(Bits) * 8 - 1)) == 0;
  } else {
    using std::isfinite;
    bool finite = true;
    for (Eigen::Index i = 0; i < m.size(); ++i) finite = finite && isfinite(m.derived().coeff(i));
    return finite;
  }
}

/// Accumulates |x| <= bound tests over many values, for finite bounds >= 0; NaN and infinity
/// fail. No floating-point exception for any input. For float and double each test is an
/// integer subtraction of magnitudes (both below the sign bit: the difference wraps past it
/// iff |x| > bound) or-ed into one word, tested once at the end.
template <class Scalar>
class RangeCheck {
 public:
  struct Bound {
    typename std::conditional<detail::has_magnitude_bits<Scalar>, typename detail::MagnitudeBits<Scalar>::Bits,
                              Scalar>::type value;
  };
  static Bound bound(Scalar limit) {
    if constexpr (detail::has_magnitude_bits<Scalar>) {
      return {detail::magnitude_bits(limit)};
    } else {
      return {limit};
    }
  }
  void check(Scalar x, Bound b) {
    if constexpr (detail::has_magnitude_bits<Scalar>) {
      failed_ |= b.value - detail::magnitude_bits(x);
    } else {
      using std::abs;
      using std::isfinite;
      ok_ = ok_ && isfinite(x) && abs(x) <= b.value;
    }
  }
  bool ok() const {
    if constexpr (detail::has_magnitude_bits<Scalar>) {
      return (failed_ >> (sizeof(failed_) * 8 - 1)) == 0;
    } else {
      return ok_;
    }
  }

 private:
  typename std::conditional<detail::has_magnitude_bits<Scalar>, typename detail::MagnitudeBits<Scalar>::Bits,
                            bool>::type failed_{};
  bool ok_ = true;
};

/// Switching function of the sliding-mode laws: sign(S) in the paper (eq. 25), or a
/// boundary layer of half-width Phi to remove chattering (MODEL.md, "Laws").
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
    case SwitchingFunction::saturation:
      return clamp_abs(surface / boundary_layer, Scalar(1));
    case SwitchingFunction::tanh:
      return tanh(surface / boundary_layer);
  }
  return Scalar(0);
}

/// The same with inv_boundary_layer = 1/Phi precomputed: sat multiplies by it, which is what
/// the controller's hot path wants (sign and tanh as above).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar switching(SwitchingFunction kind, Scalar surface, Scalar boundary_layer,
                                              Scalar inv_boundary_layer) {
  if (kind == SwitchingFunction::saturation) return clamp_abs(surface * inv_boundary_layer, Scalar(1));
  return switching(kind, surface, boundary_layer);
}

}  // namespace quadsmc
