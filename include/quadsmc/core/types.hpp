// quadsmc: the fixed-size Eigen types every layer uses, and pi in the scalar's precision.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(), quaternions

#include "quadsmc/core/build.hpp"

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

}  // namespace quadsmc
