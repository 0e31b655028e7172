// quadsmc: the state as a flight stack's estimator gives it (world position and velocity, the
// attitude quaternion, body angular rates) in ENU/FLU or NED/FRD, to and from the controller's
// state of eq. (22) (ENU world, FLU body, ZYX Euler angles). Frames and orders: docs/frames.md.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "quadsmc/core/math.hpp"
#include "quadsmc/core/trig.hpp"
#include "quadsmc/model/kinematics.hpp"
#include "quadsmc/model/state.hpp"

namespace quadsmc {

/// World and body frames of a host.
enum class FrameConvention : std::uint8_t {
  enu_flu,  ///< world east-north-up, body forward-left-up (ROS REP 103, Crazyflie): quadsmc's own
  ned_frd,  ///< world north-east-down, body forward-right-down (PX4, ArduPilot)
};

/// Hamilton quaternion of the body's attitude: it rotates body vectors into the world frame.
/// Fields by name, so no storage order is assumed.
template <class Scalar>
struct AttitudeQuaternion {
  Scalar w = Scalar(1), x = Scalar(0), y = Scalar(0), z = Scalar(0);
};

/// The estimator's state, in the frames of one convention.
template <class Scalar>
struct EstimatorState {
  Vector3<Scalar> position_W = Vector3<Scalar>::Zero();  ///< world frame (m)
  Vector3<Scalar> velocity_W = Vector3<Scalar>::Zero();  ///< world frame (m/s)
  AttitudeQuaternion<Scalar> q_WB;                       ///< body to world
  Vector3<Scalar> rate_B = Vector3<Scalar>::Zero();      ///< body angular rate, body frame (rad/s)
};

/// What a conversion met, as bit flags.
enum StateConversionStatus : std::uint32_t {
  conversion_ok = 0,
  conversion_quaternion_invalid =
      1u << 0,  ///< zero, non-finite or |q| beyond 1 +- 0.1: attitude set to NaN, so the controller refuses it
  conversion_attitude_singular =
      1u << 1,  ///< pitch within 1e-3 rad of +-90 deg: yaw and roll rates split by convention (yaw rate 0)
};

template <class Scalar>
struct ConvertedState {
  BodyState<Scalar> state;  ///< eq. (22): ENU world, ZYX angles of the FLU body
  std::uint32_t status = conversion_ok;
};

namespace detail {
// ENU = (y, x, -z) of NED; FLU = (x, -y, -z) of FRD. Each is its own inverse.
template <class Scalar>
Vector3<Scalar> swap_world(const Vector3<Scalar>& v) {
  return {v[1], v[0], -v[2]};
}
template <class Scalar>
Vector3<Scalar> swap_body(const Vector3<Scalar>& v) {
  return {v[0], -v[1], -v[2]};
}

// R_ENU_FLU = T_w R_NED_FRD T_b with T_w = [[0,1,0],[1,0,0],[0,0,-1]], T_b = diag(1,-1,-1), and
// back the same way: rows 0 and 1 swapped, row 2 negated, then columns 1 and 2 negated.
template <class Scalar>
Matrix3<Scalar> swap_frames(const Matrix3<Scalar>& r) {
  Matrix3<Scalar> out;
  out << r(1, 0), -r(1, 1), -r(1, 2), r(0, 0), -r(0, 1), -r(0, 2), -r(2, 0), r(2, 1), r(2, 2);
  return out;
}

// R_WB of a unit quaternion (Hamilton).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE Matrix3<Scalar> rotation_of(const AttitudeQuaternion<Scalar>& q) {
  const Scalar w = q.w, x = q.x, y = q.y, z = q.z, two = Scalar(2);
  Matrix3<Scalar> r;
  r << Scalar(1) - two * (y * y + z * z), two * (x * y - w * z), two * (x * z + w * y), two * (x * y + w * z),
      Scalar(1) - two * (x * x + z * z), two * (y * z - w * x), two * (x * z - w * y), two * (y * z + w * x),
      Scalar(1) - two * (x * x + y * y);
  return r;
}
}  // namespace detail

/// Body torque from quadsmc's FLU frame to the convention's body frame (a torque is a body
/// vector: FRD = (x, -y, -z) of FLU).
template <class Scalar>
Vector3<Scalar> body_vector_to(FrameConvention c, const Vector3<Scalar>& v_FLU) {
  return c == FrameConvention::enu_flu ? v_FLU : detail::swap_body(v_FLU);
}

/// The controller's state from the estimator's. ZYX angles of R_WB = Rz(psi) Ry(theta) Rx(phi),
/// Euler rates etadot = T^-1 w (eq. (3)). At pitch +-90 deg only phidot - psidot is observable:
/// the yaw rate is set to 0, and the status says so. q and -q give the same state.
/// Written into `out` (a flight controller's storage, no copy on the way).
template <class Scalar>
void from_estimator(const EstimatorState<Scalar>& in, FrameConvention c, ConvertedState<Scalar>& out) {
  using std::sqrt;
  const bool ned = c == FrameConvention::ned_frd;
  out.status = conversion_ok;
  const Vector3<Scalar> p = ned ? detail::swap_world(in.position_W) : in.position_W;
  const Vector3<Scalar> v = ned ? detail::swap_world(in.velocity_W) : in.velocity_W;
  const Vector3<Scalar> w = ned ? detail::swap_body(in.rate_B) : in.rate_B;
  const AttitudeQuaternion<Scalar>& q = in.q_WB;
  const Scalar norm = sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  if (!(std::isfinite(norm) && std::fabs(norm - Scalar(1)) <= Scalar(0.1))) {
    const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
    out.state = make_body_state<Scalar>(p, v, Vector3<Scalar>::Constant(nan), Vector3<Scalar>::Constant(nan));
    out.status = conversion_quaternion_invalid;
    return;
  }
  const AttitudeQuaternion<Scalar> unit{q.w / norm, q.x / norm, q.y / norm, q.z / norm};
  const Matrix3<Scalar> r = ned ? detail::swap_frames(detail::rotation_of(unit)) : detail::rotation_of(unit);
  // quadsmc's own arctangent (core/trig.hpp): the same bits on the host and a microcontroller
  const Scalar sin_pitch = clamp(-r(2, 0), Scalar(-1), Scalar(1));
  const Scalar cos_pitch = sqrt(r(0, 0) * r(0, 0) + r(1, 0) * r(1, 0));
  const Scalar theta = arctan2(sin_pitch, cos_pitch);
  const bool singular = std::fabs(sin_pitch) > Scalar(0.9999995);  // cos(1e-3 rad)
  Scalar psi, phi;
  Vector3<Scalar> eta_dot;
  if (!singular) {
    psi = arctan2(r(1, 0), r(0, 0));
    phi = arctan2(r(2, 1), r(2, 2));
    // the sines and cosines of pitch and roll are R's entries: c_theta (s_phi, c_phi) = (r21, r22)
    const Scalar inv_cos_pitch = Scalar(1) / cos_pitch;
    const AttitudeTrig<Scalar> a{sin_pitch, cos_pitch, r(2, 1) * inv_cos_pitch, r(2, 2) * inv_cos_pitch};
    eta_dot = solve_euler_rate_matrix(a, w);
  } else {  // R = Rz(psi -+ phi) ... : only the combination is defined; roll 0 by convention
    psi = arctan2(-r(0, 1), r(1, 1));
    phi = Scalar(0);
    // w = (phidot - s_theta psidot, c_phi thetadot + ..., -s_phi thetadot + ...) with c_theta ~ 0, phi = 0
    eta_dot = Vector3<Scalar>(Scalar(0), w[1], w[0]);
    out.status |= conversion_attitude_singular;
  }
  out.state = make_body_state<Scalar>(p, v, Vector3<Scalar>(psi, theta, phi), eta_dot);
}

template <class Scalar>
ConvertedState<Scalar> from_estimator(const EstimatorState<Scalar>& in, FrameConvention c) {
  ConvertedState<Scalar> out;
  from_estimator(in, c, out);
  return out;
}

/// The estimator's form of a controller state (a simulator feeding a host's interface).
template <class Scalar>
EstimatorState<Scalar> to_estimator(const BodyState<Scalar>& s, FrameConvention c) {
  using std::sqrt;
  const bool ned = c == FrameConvention::ned_frd;
  const AttitudeTrig<Scalar> a = AttitudeTrig<Scalar>::from(s[StateIndex::theta], s[StateIndex::phi]);
  const Matrix3<Scalar> r_enu = rotation_matrix(s[StateIndex::psi], a);  // R_ENU_FLU
  const Matrix3<Scalar> r = ned ? detail::swap_frames(r_enu) : r_enu;
  const Vector3<Scalar> w = body_rates(a, euler_rates(s));
  EstimatorState<Scalar> out;
  out.position_W = ned ? detail::swap_world(position(s)) : position(s);
  out.velocity_W = ned ? detail::swap_world(velocity(s)) : velocity(s);
  out.rate_B = ned ? detail::swap_body(w) : w;
  // the quaternion of R (Shepperd: from the largest of 1 + trace and the diagonal)
  const Scalar trace = r(0, 0) + r(1, 1) + r(2, 2);
  AttitudeQuaternion<Scalar>& q = out.q_WB;
  if (trace > r(0, 0) && trace > r(1, 1) && trace > r(2, 2)) {
    const Scalar k = Scalar(2) * sqrt(Scalar(1) + trace);
    q = {k / Scalar(4), (r(2, 1) - r(1, 2)) / k, (r(0, 2) - r(2, 0)) / k, (r(1, 0) - r(0, 1)) / k};
  } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
    const Scalar k = Scalar(2) * sqrt(Scalar(1) + r(0, 0) - r(1, 1) - r(2, 2));
    q = {(r(2, 1) - r(1, 2)) / k, k / Scalar(4), (r(0, 1) + r(1, 0)) / k, (r(0, 2) + r(2, 0)) / k};
  } else if (r(1, 1) >= r(2, 2)) {
    const Scalar k = Scalar(2) * sqrt(Scalar(1) + r(1, 1) - r(0, 0) - r(2, 2));
    q = {(r(0, 2) - r(2, 0)) / k, (r(0, 1) + r(1, 0)) / k, k / Scalar(4), (r(1, 2) + r(2, 1)) / k};
  } else {
    const Scalar k = Scalar(2) * sqrt(Scalar(1) + r(2, 2) - r(0, 0) - r(1, 1));
    q = {(r(1, 0) - r(0, 1)) / k, (r(0, 2) + r(2, 0)) / k, (r(1, 2) + r(2, 1)) / k, k / Scalar(4)};
  }
  return out;
}

}  // namespace quadsmc
