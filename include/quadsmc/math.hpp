// quadsmc: small scalar helpers used by the models and the controller.
// Firmware-facing: no allocation, no exceptions, no I/O.
#pragma once

#include <cmath>
#include <cstdint>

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

/// Wraps an angle to (-pi, pi]. A non-finite input is returned unchanged.
template <class Scalar>
Scalar wrap_pi(Scalar angle) {
  using std::floor;
  using std::isfinite;
  if (!isfinite(angle)) return angle;
  const Scalar two_pi = Scalar(2) * pi<Scalar>();
  // angle - 2 pi * floor((pi - angle) / 2 pi) lies in (-pi, pi] up to rounding
  Scalar wrapped = angle + two_pi * floor((pi<Scalar>() - angle) / two_pi);
  if (wrapped <= -pi<Scalar>()) wrapped += two_pi;
  if (wrapped > pi<Scalar>()) wrapped -= two_pi;
  return wrapped;
}

/// True when every entry is finite. std::isfinite classifies without raising a
/// floating-point exception, so this is safe to call on NaN and infinity with traps on.
template <class Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  using std::isfinite;
  bool finite = true;
  for (Eigen::Index i = 0; i < m.size(); ++i) finite = finite && isfinite(m.derived().coeff(i));
  return finite;
}

/// True when x is finite and |x| <= bound (no exception raised for NaN or infinity).
template <class Scalar>
bool finite_within(Scalar x, Scalar bound) {
  using std::abs;
  using std::isfinite;
  return isfinite(x) && abs(x) <= bound;
}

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
      return clamp(surface / boundary_layer, Scalar(-1), Scalar(1));
    case SwitchingFunction::tanh:
      return tanh(surface / boundary_layer);
  }
  return Scalar(0);
}

}  // namespace quadsmc
