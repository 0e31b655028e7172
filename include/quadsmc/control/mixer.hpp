// quadsmc: control allocation: the rotor forces that produce a thrust and body torque, eqs.
// (9)-(12) inverted on the vehicle's airframe, within the rotors' range and with priorities.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "quadsmc/core/math.hpp"
#include "quadsmc/model/airframe.hpp"
#include "quadsmc/model/rotor.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// What the mixer had to give up, as bit flags.
enum MixerSaturation : std::uint32_t {
  mixer_ok = 0,
  mixer_thrust_clipped = 1u << 0,     ///< collective thrust changed to fit the rotor range
  mixer_roll_pitch_scaled = 1u << 1,  ///< roll/pitch torques reduced (their ratio kept)
  mixer_yaw_scaled = 1u << 2,         ///< yaw torque reduced
};

template <class Scalar>
struct MixerOutput {
  Vector4<Scalar> rotor_force;  ///< F_i, each in [0, F_max] (N)
  Vector4<Scalar> rotor_speed;  ///< w_i = sqrt(F_i / kf) (rad/s)
  RotorWrench<Scalar> wrench;   ///< what these speeds produce: thrust and torques actually allocated
  std::uint32_t saturation;     ///< MixerSaturation flags
};

/// The mixer's constants, worked out once from the vehicle.
template <class Scalar>
struct MixerConstants {
  // the plus layout with identical rotors (the paper's), solved in closed form
  Scalar force_max;         ///< F_max = kf w_max^2 (N)
  Scalar half_inv_arm;      ///< 1 / (2 l) (1/m)
  Scalar drag_per_thrust;   ///< kd / kf = tau_Mi / F_i (m)
  Scalar inv_yaw_share;     ///< 1 / (4 kd / kf): yaw torque to per-rotor force (1/m)
  Scalar inv_thrust_coeff;  ///< 1 / kf (s^2/rad^2 per N)
  Scalar arm_length;        ///< l (m)
  Scalar roll_pitch_max;    ///< l F_max: the largest roll or pitch torque (N m)
  Scalar yaw_max;           ///< 2 kd / kf F_max: the largest yaw torque (N m)
  // any airframe: F = B^-1 (u, tau) column by column, B = allocation_matrix()
  bool paper_plus;                         ///< use the closed form above
  Vector4<Scalar> thrust_share;            ///< B^-1 column 0: each rotor's share of u (-)
  Vector4<Scalar> inv_thrust_share;        ///< 1 / thrust_share (-)
  Vector4<Scalar> roll_share;              ///< B^-1 column 1 (1/m)
  Vector4<Scalar> pitch_share;             ///< B^-1 column 2 (1/m)
  Vector4<Scalar> yaw_share;               ///< B^-1 column 3 (1/m)
  Vector4<Scalar> rotor_force_min;         ///< kf_i w_min^2 (N)
  Vector4<Scalar> rotor_force_max;         ///< kf_i w_max^2 (N)
  Vector4<Scalar> inv_rotor_thrust_coeff;  ///< 1 / kf_i
  Eigen::Matrix<Scalar, 4, 4> allocation;  ///< B: (u, tau) = B F
  Vector3<Scalar> torque_max;              ///< the largest |tau_x|, |tau_y|, |tau_z| each alone (N m)
  Scalar share_min, share_max;  ///< min_i F_max,i / a_i - max_i F_min,i / a_i > 0: the u range at zero torque

  static MixerConstants from(const VehicleParams<Scalar>& p) {
    const Scalar force_max = max_rotor_force(p.rotor);
    const Scalar drag_per_thrust = p.rotor.drag_coeff / p.rotor.thrust_coeff;
    MixerConstants c;
    c.force_max = force_max;
    c.half_inv_arm = Scalar(0.5) / p.arm_length;
    c.drag_per_thrust = drag_per_thrust;
    c.inv_yaw_share = Scalar(1) / (Scalar(4) * drag_per_thrust);
    c.inv_thrust_coeff = Scalar(1) / p.rotor.thrust_coeff;
    c.arm_length = p.arm_length;
    c.roll_pitch_max = p.arm_length * force_max;
    c.yaw_max = Scalar(2) * p.rotor.drag_coeff / p.rotor.thrust_coeff * force_max;
    const RotorGeometry<Scalar> g = rotor_geometry(p);
    const Scalar speed_min = min_rotor_speed(p.rotor), speed_max = max_rotor_speed(p.rotor);
    c.paper_plus = g.paper_plus && !(speed_min > Scalar(0));
    c.allocation = allocation_matrix(g);
    const Eigen::Matrix<Scalar, 4, 4> inverse = c.allocation.inverse();
    c.thrust_share = inverse.col(0);
    c.inv_thrust_share = c.thrust_share.cwiseInverse();
    c.roll_share = inverse.col(1);
    c.pitch_share = inverse.col(2);
    c.yaw_share = inverse.col(3);
    c.rotor_force_min = g.thrust_coeff * (speed_min * speed_min);
    c.rotor_force_max = g.thrust_coeff * (speed_max * speed_max);
    c.inv_rotor_thrust_coeff = g.thrust_coeff.cwiseInverse();
    // each torque alone: the rotors on one side of its axis at F_max, the others at F_min
    for (int axis = 0; axis < 3; ++axis) {
      Scalar positive = Scalar(0), negative = Scalar(0);
      for (int i = 0; i < 4; ++i) {
        const Scalar arm = c.allocation(axis + 1, i);
        const Scalar range = c.rotor_force_max[i] - c.rotor_force_min[i];
        (arm > Scalar(0) ? positive : negative) += std::fabs(arm) * range;
      }
      c.torque_max[axis] = positive < negative ? positive : negative;
    }
    if (c.paper_plus) c.torque_max = Vector3<Scalar>(c.roll_pitch_max, c.roll_pitch_max, c.yaw_max);
    c.share_min = (c.rotor_force_min.cwiseProduct(c.inv_thrust_share)).maxCoeff();
    c.share_max = (c.rotor_force_max.cwiseProduct(c.inv_thrust_share)).minCoeff();
    return c;
  }
};

namespace detail {
// Any airframe: the same priorities as the closed form below, in force space with per-rotor
// bounds F_min,i <= F_i <= F_max,i and shares a_i = B^-1 column 0 (all > 0, validate()).
template <class Scalar>
MixerOutput<Scalar> mix_any_airframe(const MixerConstants<Scalar>& c, Scalar thrust, const Vector3<Scalar>& torque) {
  std::uint32_t flags = mixer_ok;
  // 1. roll and pitch: their part r_i, scaled together when no collective thrust fits it
  Vector4<Scalar> roll_pitch = c.roll_share * torque[0] + c.pitch_share * torque[1];
  Scalar need_up = Scalar(0), need_down = Scalar(0);  // max_i r_i / a_i, max_i -r_i / a_i
  for (int i = 0; i < 4; ++i) {
    const Scalar r = roll_pitch[i] * c.inv_thrust_share[i];
    need_up = r > need_up ? r : need_up;
    need_down = -r > need_down ? -r : need_down;
  }
  const Scalar room = c.share_max - c.share_min;
  if (need_up + need_down > room) {
    roll_pitch *= room / (need_up + need_down);
    flags |= mixer_roll_pitch_scaled;
  }
  // 2. collective thrust: the u that keeps every rotor in range with r
  Scalar lo = -std::numeric_limits<Scalar>::infinity(), hi = std::numeric_limits<Scalar>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Scalar low = (c.rotor_force_min[i] - roll_pitch[i]) * c.inv_thrust_share[i];
    const Scalar high = (c.rotor_force_max[i] - roll_pitch[i]) * c.inv_thrust_share[i];
    lo = low > lo ? low : lo;
    hi = high < hi ? high : hi;
  }
  hi = hi > lo ? hi : lo;  // rounding after the scaling
  Scalar collective = thrust;
  if (!(collective >= lo)) {
    collective = lo;
    flags |= mixer_thrust_clipped;
  } else if (collective > hi) {
    collective = hi;
    flags |= mixer_thrust_clipped;
  }
  const Vector4<Scalar> base = c.thrust_share * collective + roll_pitch;
  // 3. yaw: the largest fraction in [0, 1] that keeps every rotor in range
  const Vector4<Scalar> yaw = c.yaw_share * torque[2];
  Scalar fraction = Scalar(1);
  for (int i = 0; i < 4; ++i) {
    const Scalar limit = yaw[i] > Scalar(0) ? c.rotor_force_max[i] - base[i] : c.rotor_force_min[i] - base[i];
    if ((yaw[i] > Scalar(0) || yaw[i] < Scalar(0)) && limit / yaw[i] < fraction) fraction = limit / yaw[i];
  }
  if (fraction < Scalar(1)) {
    fraction = fraction > Scalar(0) ? fraction : Scalar(0);
    flags |= mixer_yaw_scaled;
  }
  MixerOutput<Scalar> out;
  for (int i = 0; i < 4; ++i) {
    out.rotor_force[i] = clamp(base[i] + fraction * yaw[i], c.rotor_force_min[i], c.rotor_force_max[i]);
    out.rotor_speed[i] = sqrt_nonnegative(out.rotor_force[i] * c.inv_rotor_thrust_coeff[i]);
  }
  // the wrench the forces give, A f, its sums written out column by column (as a host's SIMD
  // product adds them): the same bits on a target without SIMD (math.hpp's dot3)
  Vector4<Scalar> wrench = c.allocation.col(0) * out.rotor_force[0];
  for (int j = 1; j < 4; ++j) wrench += c.allocation.col(j) * out.rotor_force[j];
  out.wrench.thrust = wrench[0];
  out.wrench.torque = wrench.template tail<3>();
  out.saturation = flags;
  return out;
}
}  // namespace detail

/// Inverts eqs. (9)-(12) for the rotor forces and saturates them to [F_min, F_max] (F_min = 0
/// but for an idle speed). The plus layout with identical rotors is solved in closed form below.
/// Priority: roll and pitch torque first (collective thrust moves to keep them; if their
/// spread alone exceeds the range they are scaled together), then collective thrust, then
/// yaw torque, which is scaled down last. Never a negative thrust.
/// Non-finite requests must be filtered by the caller (the controller does).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE MixerOutput<Scalar> mix(const MixerConstants<Scalar>& c, Scalar thrust,
                                                     const Vector3<Scalar>& torque) {
  using std::fabs;
  if (!c.paper_plus) return detail::mix_any_airframe(c, thrust, torque);
  const Scalar force_max = c.force_max;
  std::uint32_t flags = mixer_ok;

  // Per-rotor shares of the inverse allocation (the plus layout of docs/model.md): rotors 1 and 3 carry pitch,
  // 2 and 4 roll, each pair symmetric, so the roll/pitch part spans [-a, a] with
  // a = max(|tau_y|, |tau_x|) / (2 l).
  Scalar pitch = torque[1] * c.half_inv_arm;  // F3 - F1 = 2 pitch
  Scalar roll = torque[0] * c.half_inv_arm;   // F2 - F4 = 2 roll
  const Scalar pitch_abs = fabs(pitch);
  const Scalar roll_abs = fabs(roll);
  Scalar spread = pitch_abs > roll_abs ? pitch_abs : roll_abs;  // half the roll/pitch range
  if (Scalar(2) * spread > force_max) {
    const Scalar scale = force_max / (Scalar(2) * spread);
    pitch *= scale;
    roll *= scale;
    spread = Scalar(0.5) * force_max;
    flags |= mixer_roll_pitch_scaled;
  }
  // Collective share such that every rotor stays in [0, F_max] with the roll/pitch part.
  Scalar collective = thrust * Scalar(0.25);
  if (collective < spread) {
    collective = spread;
    flags |= mixer_thrust_clipped;
  } else if (collective > force_max - spread) {
    collective = force_max - spread;
    flags |= mixer_thrust_clipped;
  }

  // Yaw share +y on rotors 1 and 3, -y on 2 and 4: the largest fraction in [0, 1] that keeps
  // every rotor in range. The rotors it raises need headroom to F_max, those it lowers to 0.
  const Scalar yaw = torque[2] * c.inv_yaw_share;
  const Scalar base[4] = {collective - pitch, collective + roll, collective + pitch, collective - roll};
  const bool raises_13 = yaw > Scalar(0);
  const Scalar yaw_abs = fabs(yaw);
  const Scalar up_a = force_max - (raises_13 ? base[0] : base[1]), up_b = force_max - (raises_13 ? base[2] : base[3]);
  const Scalar down_a = raises_13 ? base[1] : base[0], down_b = raises_13 ? base[3] : base[2];
  Scalar room = up_a < up_b ? up_a : up_b;
  room = down_a < room ? down_a : room;
  room = down_b < room ? down_b : room;
  Scalar yaw_applied = yaw;
  if (yaw_abs > room && yaw_abs > Scalar(0)) {  // room >= 0 but for rounding
    const Scalar fraction = room > Scalar(0) ? room / yaw_abs : Scalar(0);
    yaw_applied = fraction * yaw;
    flags |= mixer_yaw_scaled;
  }

  MixerOutput<Scalar> out;
  QUADSMC_UNROLL
  for (int i = 0; i < 4; ++i) {
    // clamp guards the last rounding of the sums above
    out.rotor_force[i] = clamp(base[i] + ((i % 2 == 0) ? yaw_applied : -yaw_applied), Scalar(0), force_max);
    out.rotor_speed[i] = sqrt_nonnegative(out.rotor_force[i] * c.inv_thrust_coeff);
  }
  // what these forces produce, eqs. (9)-(12)
  const Vector4<Scalar>& f = out.rotor_force;
  out.wrench.thrust = (f[0] + f[1]) + (f[2] + f[3]);
  out.wrench.torque = Vector3<Scalar>(c.arm_length * (f[1] - f[3]), c.arm_length * (f[2] - f[0]),
                                      c.drag_per_thrust * ((f[0] - f[1]) + (f[2] - f[3])));
  out.saturation = flags;
  return out;
}

/// The controller's allocation: torque requests first bounded to what the rotors can produce
/// (each axis alone), so the mixer sees finite numbers, then mixed.
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE MixerOutput<Scalar> allocate(const MixerConstants<Scalar>& c, Scalar thrust,
                                                          const Vector3<Scalar>& torque) {
  const Scalar bound[3] = {c.torque_max[0], c.torque_max[1], c.torque_max[2]};
  std::uint32_t flags = mixer_ok;
  Vector3<Scalar> bounded = torque;
  QUADSMC_UNROLL
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(torque[i]) > bound[i]) {
      bounded[i] = std::copysign(bound[i], torque[i]);
      flags |= i < 2 ? mixer_roll_pitch_scaled : mixer_yaw_scaled;
    }
  }
  MixerOutput<Scalar> mixed = mix(c, thrust, bounded);
  mixed.saturation |= flags;
  return mixed;
}

/// mix() for a vehicle, its constants worked out on the call.
template <class Scalar>
MixerOutput<Scalar> mix(const VehicleParams<Scalar>& p, Scalar thrust, const Vector3<Scalar>& torque) {
  return mix(MixerConstants<Scalar>::from(p), thrust, torque);
}

}  // namespace quadsmc
