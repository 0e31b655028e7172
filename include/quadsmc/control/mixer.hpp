// quadsmc: control allocation for the plus airframe: the rotor forces that produce a thrust and
// body torque, eqs. (9)-(12) inverted, within the rotors' range and with priorities.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/core/math.hpp"
#include "quadsmc/model/airframe.hpp"
#include "quadsmc/model/rotor.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

/// What the mixer had to give up, as bit flags.
enum MixerSaturation : std::uint32_t {
  mixer_ok = 0,
  mixer_thrust_clipped = 1u << 0,      ///< collective thrust changed to fit the rotor range
  mixer_roll_pitch_scaled = 1u << 1,   ///< roll/pitch torques reduced (their ratio kept)
  mixer_yaw_scaled = 1u << 2,          ///< yaw torque reduced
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
  Scalar force_max;         ///< F_max = kf w_max^2 (N)
  Scalar half_inv_arm;      ///< 1 / (2 l) (1/m)
  Scalar drag_per_thrust;   ///< kd / kf = tau_Mi / F_i (m)
  Scalar inv_yaw_share;     ///< 1 / (4 kd / kf): yaw torque to per-rotor force (1/m)
  Scalar inv_thrust_coeff;  ///< 1 / kf (s^2/rad^2 per N)
  Scalar arm_length;        ///< l (m)
  Scalar roll_pitch_max;    ///< l F_max: the largest roll or pitch torque (N m)
  Scalar yaw_max;           ///< 2 kd / kf F_max: the largest yaw torque (N m)

  static MixerConstants from(const VehicleParams<Scalar>& p) {
    const Scalar force_max = max_rotor_force(p.rotor);
    const Scalar drag_per_thrust = p.rotor.drag_coeff / p.rotor.thrust_coeff;
    return {force_max,
            Scalar(0.5) / p.arm_length,
            drag_per_thrust,
            Scalar(1) / (Scalar(4) * drag_per_thrust),
            Scalar(1) / p.rotor.thrust_coeff,
            p.arm_length,
            p.arm_length * force_max,
            Scalar(2) * p.rotor.drag_coeff / p.rotor.thrust_coeff * force_max};
  }
};

/// Inverts eqs. (9)-(12) for the rotor forces and saturates them to [0, F_max].
/// Priority: roll and pitch torque first (collective thrust moves to keep them; if their
/// spread alone exceeds the range they are scaled together), then collective thrust, then
/// yaw torque, which is scaled down last. Never a negative thrust.
/// Non-finite requests must be filtered by the caller (the controller does).
template <class Scalar>
inline QUADSMC_ALWAYS_INLINE MixerOutput<Scalar> mix(const MixerConstants<Scalar>& c, Scalar thrust,
                                                     const Vector3<Scalar>& torque) {
  using std::fabs;
  const Scalar force_max = c.force_max;
  std::uint32_t flags = mixer_ok;

  // Per-rotor shares of the inverse allocation (MODEL.md layout): rotors 1 and 3 carry pitch,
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
  const Scalar bound[3] = {c.roll_pitch_max, c.roll_pitch_max, c.yaw_max};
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
