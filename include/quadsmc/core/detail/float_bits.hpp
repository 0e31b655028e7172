// quadsmc: IEEE 754 bit patterns, so that finiteness and range tests are integer operations.
// Rationale: an integer test raises no floating-point exception whatever the value (safe with
// traps on), and on a Cortex-M4F it is several times cheaper than a chain of float compares.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace quadsmc::detail {

// For |x| the bit patterns are ordered like the values, with infinity above every finite
// value and NaN above infinity.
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

template <class Scalar>
constexpr bool has_magnitude_bits = std::is_same<Scalar, float>::value || std::is_same<Scalar, double>::value;

/// The bit pattern of x, sign included.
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

/// dst = src for a struct of N packed floats or doubles (Eigen's fixed-size vectors included),
/// as one block of words: GCC and Clang copy an aggregate of words with load/store-multiple (8
/// instructions for 12 floats on a Cortex-M4F), where the member-wise copy of Eigen types is a
/// loop of single loads and stores. The words type may alias anything, so this is no type pun.
template <class Scalar, std::size_t N, class T>
inline void copy_packed(T& dst, const T& src) {
  static_assert(has_magnitude_bits<Scalar> && sizeof(T) == N * sizeof(Scalar), "a struct of N packed scalars");
#if defined(__GNUC__)
  struct __attribute__((may_alias)) Words {
    typename MagnitudeBits<Scalar>::Bits word[N];
  };
  *reinterpret_cast<Words*>(&dst) = *reinterpret_cast<const Words*>(&src);
#else
  dst = src;
#endif
}

}  // namespace quadsmc::detail
