// The batch engine's lanes: W flights' values of one quantity side by side, in one SIMD register
// (std::experimental::simd), with the operators and functions the plant's templates call, so that
// the plant, the rotors and RK4 instantiate on a pack exactly as on a scalar. Every operation is
// the IEEE operation of the scalar code, lane by lane (+ - * /, no fused multiply-add), and
// the selects replace the scalar's ?:, so each lane's bits are those of the scalar loop.
#pragma once

#include <cstddef>
#include <experimental/simd>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "quadsmc/core/trig.hpp"

namespace quadsmc::lanes {

namespace stdx = std::experimental;

/// The instruction set a pack's code is built for: part of the pack's type, so that the functions
/// instantiated on it in one kernel's file are never merged with another's at link time.
namespace isa {
struct sse2;
struct avx2;
struct host;  // built with the program's flags (tests)
}  // namespace isa

template <class T, int W, class Isa>
struct Pack {
  using value_type = T;
  using Lanes = stdx::simd<T, stdx::simd_abi::deduce_t<T, static_cast<std::size_t>(W)>>;
  using Mask = typename Lanes::mask_type;
  static constexpr int width = W;

  Lanes v;

  Pack() = default;
  Pack(const Lanes& lanes) : v(lanes) {}  // NOLINT: a pack is its lanes
  // Scalar(0.5) in a template: the constant rounded to T once, then broadcast
  template <class U, std::enable_if_t<std::is_arithmetic_v<U>, int> = 0>
  Pack(U value) : v(static_cast<T>(value)) {}  // NOLINT: broadcast, as Scalar(x)

  static Pack load(const T* lanes) { return Lanes(lanes, stdx::element_aligned); }
  void store(T* lanes) const { v.copy_to(lanes, stdx::element_aligned); }
  T operator[](int lane) const { return v[static_cast<std::size_t>(lane)]; }
  void set(int lane, T value) { v[static_cast<std::size_t>(lane)] = value; }

  friend Pack operator+(const Pack& a, const Pack& b) { return a.v + b.v; }
  friend Pack operator-(const Pack& a, const Pack& b) { return a.v - b.v; }
  friend Pack operator*(const Pack& a, const Pack& b) { return a.v * b.v; }
  friend Pack operator/(const Pack& a, const Pack& b) { return a.v / b.v; }
  friend Pack operator-(const Pack& a) { return -a.v; }
  friend Pack operator+(const Pack& a) { return a; }
  Pack& operator+=(const Pack& b) {
    v += b.v;
    return *this;
  }
  Pack& operator-=(const Pack& b) {
    v -= b.v;
    return *this;
  }
  Pack& operator*=(const Pack& b) {
    v *= b.v;
    return *this;
  }
  Pack& operator/=(const Pack& b) {
    v /= b.v;
    return *this;
  }
  friend Mask operator<(const Pack& a, const Pack& b) { return a.v < b.v; }
  friend Mask operator<=(const Pack& a, const Pack& b) { return a.v <= b.v; }
  friend Mask operator>(const Pack& a, const Pack& b) { return a.v > b.v; }
  friend Mask operator>=(const Pack& a, const Pack& b) { return a.v >= b.v; }
};

/// mask ? a : b, lane by lane: the scalar code's select (core/math.hpp) and its ?:.
template <class T, int W, class Isa>
Pack<T, W, Isa> select(const typename Pack<T, W, Isa>::Mask& mask, const Pack<T, W, Isa>& a, const Pack<T, W, Isa>& b) {
  typename Pack<T, W, Isa>::Lanes r = b.v;
  stdx::where(mask, r) = a.v;
  return r;
}

/// core/math.hpp's clamp: value < lo ? lo : (value > hi ? hi : value), the same tests.
template <class T, int W, class Isa>
Pack<T, W, Isa> clamp(const Pack<T, W, Isa>& value, const Pack<T, W, Isa>& lo, const Pack<T, W, Isa>& hi) {
  return select<T, W, Isa>(value < lo, lo, select<T, W, Isa>(value > hi, hi, value));
}

template <class T, int W, class Isa>
Pack<T, W, Isa> abs(const Pack<T, W, Isa>& x) {
  return stdx::abs(x.v);  // the sign bit cleared, as std::abs
}

/// quadsmc::sin_cos of one value: defined in a translation unit built for the baseline ISA, so
/// that the lanes out of the fast range take the scalar function's own code.
SinCos<double> scalar_sin_cos(double x);
SinCos<float> scalar_sin_cos(float x);

namespace internal {
template <class T, int W, class Isa>
SinCos<Pack<T, W, Isa>> sin_cos_kernel(const Pack<T, W, Isa>& r) {
  if constexpr (std::is_same_v<T, double>) {
    return quadsmc::detail::sin_cos_kernel_double(r);
  } else {
    return quadsmc::detail::sin_cos_kernel_float(r);
  }
}
}  // namespace internal

/// core/trig.hpp's sin_cos lane by lane, with the same bits. Its |x| <= pi/4 branch is the kernel
/// on |x|; the reduction branch, taken by the lanes beyond pi/4, puts back the quadrant with
/// selects; lanes beyond the fast range or not finite go to the scalar function.
template <class T, int W, class Isa>
SinCos<Pack<T, W, Isa>> sin_cos(const Pack<T, W, Isa>& x) {
  using P = Pack<T, W, Isa>;
  using Mask = typename P::Mask;
  using R = quadsmc::detail::TrigReduction<T>;
  const P a = abs(x);
  const Mask negative = stdx::signbit(x.v);
  // quiet comparisons, as the scalar's islessequal: a NaN lane raises no FP exception
  const Mask small = stdx::islessequal(a.v, P(0.7853981633974483).v);
  if (stdx::all_of(small)) {
    const SinCos<P> k = internal::sin_cos_kernel(a);
    return {select<T, W, Isa>(negative, -k.sin, k.sin), k.cos};
  }
  const Mask fast = stdx::islessequal(a.v, P(R::fast_range).v);  // false for NaN
  const P a_fast = select<T, W, Isa>(fast, a, P(0));
  P n = (a_fast * P(R::two_over_pi) + P(R::round_shift)) - P(R::round_shift);
  n = select<T, W, Isa>(small, P(0), n);
  const P r = select<T, W, Isa>(small, a, ((a_fast - n * P(R::pio2_1)) - n * P(R::pio2_2)) - n * P(R::pio2_3));
  const SinCos<P> k = internal::sin_cos_kernel(r);
  // quadrant q = n mod 4 from the exact integer n: bit 0 swaps sin and cos, bit 1 negates
  const P half = stdx::floor((n * P(0.5)).v);
  const Mask bit0 = (n - P(2) * half) > P(0);
  const Mask bit1 = (half - P(2) * P(stdx::floor((half * P(0.5)).v))) > P(0);
  const P s = select<T, W, Isa>(bit0, k.cos, k.sin), c = select<T, W, Isa>(bit0, k.sin, k.cos);
  const Mask negate_sin = bit1 ^ negative, negate_cos = bit0 ^ bit1;
  SinCos<P> out{select<T, W, Isa>(negate_sin, -s, s), select<T, W, Isa>(negate_cos, -c, c)};
  if (!stdx::all_of(fast)) {
    for (int i = 0; i < W; ++i) {
      if (fast[static_cast<std::size_t>(i)]) continue;
      const SinCos<T> lane = scalar_sin_cos(x[i]);
      out.sin.set(i, lane.sin);
      out.cos.set(i, lane.cos);
    }
  }
  return out;
}

}  // namespace quadsmc::lanes

namespace Eigen {
template <class T, int W, class Isa>
struct NumTraits<quadsmc::lanes::Pack<T, W, Isa>> : NumTraits<T> {
  using Self = quadsmc::lanes::Pack<T, W, Isa>;
  using Real = Self;
  using NonInteger = Self;
  using Nested = Self;
  using Literal = Self;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
  static Self epsilon() { return Self(std::numeric_limits<T>::epsilon()); }
  static Self dummy_precision() { return Self(NumTraits<T>::dummy_precision()); }
  static Self highest() { return Self(std::numeric_limits<T>::max()); }
  static Self lowest() { return Self(std::numeric_limits<T>::lowest()); }
};
}  // namespace Eigen
