// quadsmc: the polynomial kernels and range reductions behind sin_cos and arctan, and the
// two-angle sin_cos of pitch and roll.
// Rationale: plain arithmetic in the argument's own precision (float stays float, no table, no
// errno) gives the host and a microcontroller the same bits, and is cheaper than libm on a
// Cortex-M4F. The kernels are fdlibm's (double) and cephes' (float).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "quadsmc/core/build.hpp"

namespace quadsmc {

template <class Scalar>
struct SinCos {
  Scalar sin;
  Scalar cos;
};

namespace detail {

// sin and cos of r in [-pi/4, pi/4] (slightly beyond is fine); the caller places the quadrant.
// Written for any type with double's arithmetic (a double, or the simulator's lanes of doubles)
// and float's (below), so that both give the same bits.
template <class Double>
inline QUADSMC_ALWAYS_INLINE SinCos<Double> sin_cos_kernel_double(Double r) {
  const Double z = r * r;
  // fdlibm __kernel_sin: r + r^3 (S1 + z S2 + ... + z^5 S6)
  using D = Double;
  const Double sin_poly = D(8.33333333332248946124e-03) +
                          z * (D(-1.98412698298579493134e-04) +
                               z * (D(2.75573137070700676789e-06) +
                                    z * (D(-2.50507602534068634195e-08) + z * D(1.58969099521155010221e-10))));
  const Double s = r + (z * r) * (D(-1.66666666666666324348e-01) + z * sin_poly);
  // fdlibm __kernel_cos: 1 - z/2 + z^2 (C1 + ... + z^5 C6), with 1 - z/2 split for accuracy
  const Double cos_poly =
      z * (D(4.16666666666666019037e-02) +
           z * (D(-1.38888888888741095749e-03) +
                z * (D(2.48015872894767294178e-05) +
                     z * (D(-2.75573143513906633035e-07) +
                          z * (D(2.08757232129817482790e-09) + z * D(-1.13596475577881948265e-11))))));
  const Double half_z = D(0.5) * z;
  const Double w = D(1.0) - half_z;
  const Double c = w + (((D(1.0) - w) - half_z) + z * cos_poly);
  return {s, c};
}

template <class Float>
inline QUADSMC_ALWAYS_INLINE SinCos<Float> sin_cos_kernel_float(Float r) {
  using F = Float;
  const Float z = r * r;
  // cephes sinf / cosf polynomials on [-pi/4, pi/4]
  const Float s = ((F(-1.9515295891e-4f) * z + F(8.3321608736e-3f)) * z - F(1.6666654611e-1f)) * z * r + r;
  const Float c = ((F(2.443315711809948e-5f) * z - F(1.388731625493765e-3f)) * z + F(4.166664568298827e-2f)) * z * z -
                  F(0.5f) * z + F(1.0f);
  return {s, c};
}

inline QUADSMC_ALWAYS_INLINE SinCos<double> sin_cos_kernel(double r) { return sin_cos_kernel_double(r); }
inline QUADSMC_ALWAYS_INLINE SinCos<float> sin_cos_kernel(float r) { return sin_cos_kernel_float(r); }

// Reduction constants: pi/2 split so that n * part is exact for every n of the fast range.
template <class Scalar>
struct TrigReduction;
template <>
struct TrigReduction<double> {
  static constexpr double fast_range = 1e5;  // |n| < 2^17: n * pio2_1 exact (33 bits)
  static constexpr double two_over_pi = 6.36619772367581382433e-01;
  static constexpr double round_shift = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  static constexpr double pio2_1 = 1.57079632673412561417e+00;
  static constexpr double pio2_2 = 6.07710050630396597660e-11;
  static constexpr double pio2_3 = 2.02226624871116645580e-21;
};
template <>
struct TrigReduction<float> {
  static constexpr float fast_range = 1e4f;  // |n| < 2^13: n * pio2_2 exact (11 bits)
  static constexpr float two_over_pi = 0.636619772367581f;
  static constexpr float round_shift = 12582912.0f;  // 1.5 * 2^23
  static constexpr float pio2_1 = 1.5703125f;
  static constexpr float pio2_2 = 4.837512969970703125e-4f;
  static constexpr float pio2_3 = 7.54978995489188216e-8f;
};

// Out of the fast range: kept out of line so that the fast path saves no registers for it.
template <class Scalar>
#if defined(__GNUC__)
__attribute__((noinline, cold))
#endif
SinCos<Scalar>
sin_cos_outside_fast_range(Scalar x) {
  using std::cos;
  using std::sin;
  if (!std::isfinite(x)) return {std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::quiet_NaN()};
  return {sin(x), cos(x)};
}

template <class Scalar>
constexpr bool fast_trig = std::is_same<Scalar, float>::value || std::is_same<Scalar, double>::value;

// atan(x) for x not NaN (infinity is fine), fdlibm s_atan.c: |x| reduced to [0, 7/16] around
// atan(0.5), atan(1), atan(1.5) and atan(inf).
inline QUADSMC_ALWAYS_INLINE double arctan_kernel(double x) {
  static constexpr double atan_hi[4] = {4.63647609000806093515e-01, 7.85398163397448278999e-01,
                                        9.82793723247329054082e-01, 1.57079632679489655800e+00};
  static constexpr double atan_lo[4] = {2.26987774529616870924e-17, 3.06161699786838301793e-17,
                                        1.39033110312309984516e-17, 6.12323399573676603587e-17};
  const bool negative = std::signbit(x);
  double a = negative ? -x : x;
  int id;
  if (a < 0.4375) {
    id = -1;
  } else if (a < 0.6875) {
    id = 0;
    a = (2.0 * a - 1.0) / (2.0 + a);
  } else if (a < 1.1875) {
    id = 1;
    a = (a - 1.0) / (a + 1.0);
  } else if (a < 2.4375) {
    id = 2;
    a = (a - 1.5) / (1.0 + 1.5 * a);
  } else {
    id = 3;
    a = -1.0 / a;
  }
  const double z = a * a;
  const double w = z * z;
  const double odd = z * (3.33333333333329318027e-01 +
                          w * (1.42857142725034663711e-01 +
                               w * (9.09088713343650656196e-02 +
                                    w * (6.66107313738753120669e-02 +
                                         w * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)))));
  const double even =
      w *
      (-1.99999999998764832476e-01 +
       w * (-1.11111104054623557880e-01 +
            w * (-7.69187620504482999495e-02 + w * (-5.83357013379057348645e-02 + w * -3.65315727442169155270e-02))));
  double result;
  if (id < 0) {
    result = a - a * (odd + even);
  } else {
    result = atan_hi[id] - ((a * (odd + even) - atan_lo[id]) - a);
  }
  return negative ? -result : result;
}

// The same in float, cephes atanf: reduced to |a| <= tan(pi/8) around pi/4 and pi/2.
inline QUADSMC_ALWAYS_INLINE float arctan_kernel(float x) {
  const bool negative = std::signbit(x);
  float a = negative ? -x : x;
  float offset = 0.0f;
  if (a > 2.414213562373095f) {
    offset = 1.5707963267948966f;
    a = -1.0f / a;
  } else if (a > 0.4142135623730950f) {
    offset = 0.7853981633974483f;
    a = (a - 1.0f) / (a + 1.0f);
  }
  const float z = a * a;
  const float result =
      offset +
      ((((8.05374449538e-2f * z - 1.38776856032e-1f) * z + 1.99777106478e-1f) * z - 3.33329491539e-1f) * z * a + a);
  return negative ? -result : result;
}

/// atan(x) for x not NaN (infinity is fine).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Scalar arctan_not_nan(Scalar x) {
  using std::atan;
  if constexpr (fast_trig<Scalar>) {
    return arctan_kernel(x);
  } else {
    return atan(x);
  }
}

}  // namespace detail
}  // namespace quadsmc
