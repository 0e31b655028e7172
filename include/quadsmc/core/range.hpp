// quadsmc: a validation range, the one source of the bounds that the library checks and that
// quad_sim prints in --help and in its messages.
#pragma once

#include <cmath>

namespace quadsmc {

/// [lo, hi] with each end open or closed. Bounds are doubles (they are printed); values are
/// compared in their own precision. NaN and infinity are outside every range.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;

  template <class Scalar>
  bool contains(Scalar value) const {
    const Scalar low = Scalar(lo), high = Scalar(hi);
    return std::isfinite(value) && (lo_open ? value > low : value >= low) && (hi_open ? value < high : value <= high);
  }
};

namespace ranges {
/// (0, hi]
constexpr Range positive(double hi) { return {0, hi, true, false}; }
/// [0, hi]
constexpr Range non_negative(double hi) { return {0, hi, false, false}; }
}  // namespace ranges

}  // namespace quadsmc
