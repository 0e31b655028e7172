// quadsmc: scalar helpers of the models and the controller: clamps, square root, angle
// wrapping, finiteness and range tests. No allocation, no exceptions, no I/O.
#pragma once

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "quadsmc/core/build.hpp"
#include "quadsmc/core/detail/float_bits.hpp"
#include "quadsmc/core/types.hpp"

namespace quadsmc {

template <class Scalar>
constexpr Scalar clamp(Scalar value, Scalar lo, Scalar hi) {
  return value < lo ? lo : (value > hi ? hi : value);
}

/// condition ? a : b. The models write their value tests with it so that the simulator's batch
/// engine, which runs them on lanes of flights, can overload it.
template <class Scalar>
constexpr Scalar select(bool condition, Scalar a, Scalar b) {
  return condition ? a : b;
}

/// a == b, where an exact comparison is meant (a configured 1 or 0, not a computed value).
template <class Scalar>
constexpr bool exactly(Scalar a, Scalar b) {
  return a <= b && a >= b;  // false for NaN
}

/// Every entry of v is exactly `value`.
template <class Derived, class Scalar>
bool all_exactly(const Eigen::MatrixBase<Derived>& v, Scalar value) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!exactly(Scalar(v(i)), value)) return false;
  }
  return true;
}

/// clamp(value, -bound, bound) for a finite value and bound >= 0, in one test of |value|.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar clamp_abs(Scalar value, Scalar bound) {
  using std::copysign;
  using std::fabs;
  return fabs(value) > bound ? copysign(bound, value) : value;
}

/// Square root of an argument that is >= 0 by construction: the same IEEE result as std::sqrt.
/// On a single-precision ARM FPU it is the VSQRT instruction alone, without the errno branch a
/// compiler puts around std::sqrt.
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

// Products of 3-vectors and 3x3 matrices with their operations written out in one order: Eigen's
// vectorised reductions add in another order on a host with SIMD than on a target without, and a
// controller must give the same bits on both.

/// a . b = (a0 b0 + a1 b1) + a2 b2
template <class A, class B>
typename A::Scalar dot3(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return a.coeff(0) * b.coeff(0) + a.coeff(1) * b.coeff(1) + a.coeff(2) * b.coeff(2);
}

/// |a|, as sqrt(a . a)
template <class A>
typename A::Scalar norm3(const Eigen::MatrixBase<A>& a) {
  using std::sqrt;
  return sqrt(dot3(a, a));
}

/// a x b
template <class A, class B>
Vector3<typename A::Scalar> cross3(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return {a.coeff(1) * b.coeff(2) - a.coeff(2) * b.coeff(1), a.coeff(2) * b.coeff(0) - a.coeff(0) * b.coeff(2),
          a.coeff(0) * b.coeff(1) - a.coeff(1) * b.coeff(0)};
}

/// M^T v: the dot products of M's columns with v
template <class Scalar>
Vector3<Scalar> transpose_times(const Matrix3<Scalar>& m, const Vector3<Scalar>& v) {
  return {dot3(m.col(0), v), dot3(m.col(1), v), dot3(m.col(2), v)};
}

/// A^T B: the dot products of A's and B's columns
template <class Scalar>
Matrix3<Scalar> transpose_times(const Matrix3<Scalar>& a, const Matrix3<Scalar>& b) {
  Matrix3<Scalar> p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p(i, j) = dot3(a.col(i), b.col(j));
  }
  return p;
}

/// True when every entry is finite; raises no floating-point exception for NaN or infinity.
/// For float and double: a magnitude reaches the sign bit when one unit of exponent is added
/// iff its exponent is all ones (infinity or NaN).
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

/// True when every one of the scalars is finite, as all_finite (no floating-point exception).
template <class Scalar, class... Rest>
bool all_finite_scalars(Scalar first, Rest... rest) {
  static_assert((std::is_same<Scalar, Rest>::value && ...), "one scalar type");
  if constexpr (detail::has_magnitude_bits<Scalar>) {
    using Bits = typename detail::MagnitudeBits<Scalar>::Bits;
    constexpr Bits exponent_unit = Bits(1) << detail::MagnitudeBits<Scalar>::mantissa_bits;
    const Bits any =
        ((detail::magnitude_bits(first) + exponent_unit) | ... | (detail::magnitude_bits(rest) + exponent_unit));
    return (any >> (sizeof(Bits) * 8 - 1)) == 0;
  } else {
    using std::isfinite;
    return isfinite(first) && (isfinite(rest) && ...);
  }
}

/// Accumulates |x| <= bound tests over many values, for finite bounds >= 0; NaN and infinity
/// fail. No floating-point exception for any input. For float and double each test is an
/// integer subtraction of magnitudes (both below the sign bit: the difference wraps past it
/// iff |x| > bound), or-ed into one word and tested once at the end.
template <class Scalar>
class RangeCheck {
  static constexpr bool bits = detail::has_magnitude_bits<Scalar>;
  using Word = typename std::conditional<bits, typename detail::MagnitudeBits<Scalar>::Bits, Scalar>::type;

 public:
  struct Bound {
    Word value;
  };
  static Bound bound(Scalar limit) {
    if constexpr (bits) {
      return {detail::magnitude_bits(limit)};
    } else {
      return {limit};
    }
  }
  void check(Scalar x, Bound b) {
    if constexpr (bits) {
      failed_ |= b.value - detail::magnitude_bits(x);
    } else {
      using std::abs;
      using std::isfinite;
      ok_ = ok_ && isfinite(x) && abs(x) <= b.value;
    }
  }
  bool ok() const {
    if constexpr (bits) {
      return (failed_ >> (sizeof(failed_) * 8 - 1)) == 0;
    } else {
      return ok_;
    }
  }

 private:
  typename std::conditional<bits, Word, bool>::type failed_{};
  bool ok_ = true;
};

}  // namespace quadsmc
