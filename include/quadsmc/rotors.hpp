// quadsmc: rotor model and mixer, eqs. (9)-(14), plus layout (MODEL.md).
// Firmware-facing: no allocation, no exceptions.
//
// Layout: rotor 1 on +x_b, 2 on +y_b, 3 on -x_b, 4 on -y_b, arm length l.
// Spin: rotors 1 and 3 turn clockwise seen from above (angular velocity along -z_b),
// 2 and 4 counter-clockwise (+z_b). The drag torque on the body opposes each rotor's
// spin, so tau_z = kd (w1^2 - w2^2 + w3^2 - w4^2), and the rotors' angular momentum
// is Jr * (-w1 + w2 - w3 + w4) along z_b.
#pragma once

#include <cmath>
#include <cstdint>

#include "quadsmc/params.hpp"

namespace quadsmc {

/// Total thrust and body torque of the four rotors, eqs. (9)-(12).
template <class Scalar>
struct RotorWrench {
  Scalar thrust;             ///< u = sum F_i along z_b (N)
  Vector3<Scalar> torque;    ///< tau_b = (tau_x, tau_y, tau_z) in the body frame (N m)
};

/// eq. (14): wdot = b V - beta0 - beta1 w - beta2 w^2, with V clamped to [0, V_max].
/// The rotor cannot turn backwards: at w <= 0 a negative acceleration is cut to 0.
template <class Scalar>
Scalar rotor_acceleration(const RotorParams<Scalar>& r, Scalar rotor_speed, Scalar voltage) {
  const Scalar v = clamp(voltage, Scalar(0), r.voltage_max);
  const Scalar accel = r.motor_gain * v - r.friction_const - r.friction_lin * rotor_speed -
                       r.friction_quad * rotor_speed * rotor_speed;
  return (rotor_speed <= Scalar(0) && accel < Scalar(0)) ? Scalar(0) : accel;
}

/// Voltage that holds a rotor at a constant speed: eq. (14) with wdot = 0.
template <class Scalar>
Scalar steady_state_voltage(const RotorParams<Scalar>& r, Scalar rotor_speed) {
  return (r.friction_const + r.friction_lin * rotor_speed + r.friction_quad * rotor_speed * rotor_speed) /
         r.motor_gain;
}

/// Highest steady rotor speed, at V_max (rad/s).
template <class Scalar>
Scalar max_rotor_speed(const RotorParams<Scalar>& r) {
  return steady_state_rotor_speed(r, r.voltage_max);
}

/// Sign of each rotor's angular momentum along z_b (see the file comment).
template <class Scalar>
constexpr Scalar rotor_spin_sign(int rotor) {
  return (rotor % 2 == 0) ? Scalar(-1) : Scalar(1);
}

/// Thrust and torques from rotor speeds, eqs. (9)-(12). Negative speeds count as 0.
template <class Scalar>
RotorWrench<Scalar> rotor_wrench(const VehicleParams<Scalar>& p, const Vector4<Scalar>& rotor_speed) {
  Vector4<Scalar> force;
  Scalar yaw = Scalar(0);
  for (int i = 0; i < 4; ++i) {
    const Scalar w = rotor_speed[i] > Scalar(0) ? rotor_speed[i] : Scalar(0);
    force[i] = p.rotor.thrust_coeff * w * w;
    yaw -= rotor_spin_sign<Scalar>(i) * p.rotor.drag_coeff * w * w;
  }
  // u summed in a written order, the same bits whether or not Eigen vectorises
  return {(force[0] + force[2]) + (force[1] + force[3]),
          Vector3<Scalar>(p.arm_length * (force[1] - force[3]), p.arm_length * (force[2] - force[0]), yaw)};
}

/// Signed sum of rotor speeds, Omega_r = -w1 + w2 - w3 + w4: the rotors' angular momentum
/// is Jr Omega_r along z_b (gyroscopic term of the rigid-body model).
template <class Scalar>
Scalar rotor_momentum_speed(const Vector4<Scalar>& rotor_speed) {
  Scalar sum = Scalar(0);
  for (int i = 0; i < 4; ++i) sum += rotor_spin_sign<Scalar>(i) * rotor_speed[i];
  return sum;
}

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

/// Constants of the mixer, computed once from the vehicle (divisions off the hot path).
template <class Scalar>
struct MixerConstants {
  Scalar force_max;        ///< kf w_max^2 (N)
  Scalar half_inv_arm;     ///< 1 / (2 l) (1/m)
  Scalar drag_per_thrust;  ///< kd / kf = tau_Mi / F_i (m)
  Scalar inv_yaw_share;    ///< 1 / (4 kd / kf): yaw torque to per-rotor force (1/m)
  Scalar inv_thrust_coeff; ///< 1 / kf (s^2/rad^2 per N)
  Scalar arm_length;       ///< l (m)

  static MixerConstants from(const VehicleParams<Scalar>& p, Scalar force_max) {
    const Scalar drag_per_thrust = p.rotor.drag_coeff / p.rotor.thrust_coeff;
    return {force_max,
            Scalar(0.5) / p.arm_length,
            drag_per_thrust,
            Scalar(1) / (Scalar(4) * drag_per_thrust),
            Scalar(1) / p.rotor.thrust_coeff,
            p.arm_length};
  }
};

/// Inverts eqs. (9)-(12) for the rotor forces and saturates them to [0, kf w_max^2].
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

/// The same for a vehicle; `force_max` = kf w_max^2 (N).
template <class Scalar>
MixerOutput<Scalar> mix(const VehicleParams<Scalar>& p, Scalar thrust, const Vector3<Scalar>& torque,
                        Scalar force_max) {
  return mix(MixerConstants<Scalar>::from(p, force_max), thrust, torque);
}

/// Largest thrust of one rotor, kf w_max^2 (N).
template <class Scalar>
Scalar max_rotor_force(const RotorParams<Scalar>& r) {
  const Scalar speed_max = max_rotor_speed(r);
  return r.thrust_coeff * speed_max * speed_max;
}

template <class Scalar>
MixerOutput<Scalar> mix(const VehicleParams<Scalar>& p, Scalar thrust, const Vector3<Scalar>& torque) {
  return mix(p, thrust, torque, max_rotor_force(p.rotor));
}

}  // namespace quadsmc
