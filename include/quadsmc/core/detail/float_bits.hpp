// quadsmc: IEEE 754 bit patterns, so that finiteness and range tests are integer operations.
// Rationale: an integer test raises no floating-point exception whatever the value (safe with
// traps on), and on a Cortex-M4F it is several times cheaper than a chain of float compares.
#pragma once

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

}  // namespace quadsmc::detail
