/* crazyflie_to_quadsmc.h: the Crazyflie firmware's units and conventions to quadsmc's C API, as
 * plain C99 on plain values (no firmware header), so that host tests check it without the
 * firmware's sources (tests/crazyflie/test_crazyflie_conversion.cpp).
 *
 * The firmware's frames are ENU/FLU (world z up, body x forward, y left, z up):
 *   state_t.position (m), velocity (m/s), attitudeQuaternion (fields x, y, z, w: body to world);
 *   state_t.attitude in degrees with the legacy CF2 pitch inverted (not used: the quaternion is);
 *   sensorData_t.gyro in deg/s (body rates);
 *   setpoint_t.position (m), velocity (m/s, world or body per velocity_body), acceleration (m/s^2),
 *   attitude.yaw (deg), attitudeRate.yaw (deg/s), and a mode per axis: disable, abs, velocity. */
#ifndef CRAZYFLIE_TO_QUADSMC_H
#define CRAZYFLIE_TO_QUADSMC_H

#include <math.h>

#include "quadsmc/c/quadsmc.h"

/* The firmware's stab_mode_t values (stabilizer_types.h: modeDisable, modeAbs, modeVelocity). */
#define CF_MODE_DISABLE 0
#define CF_MODE_ABS 1
#define CF_MODE_VELOCITY 2

/* The fields of setpoint_t the conversion reads, in the firmware's units. */
typedef struct {
  float position[3];        /* m */
  float velocity[3];        /* m/s; body frame (x forward, y left) when velocity_body */
  float acceleration[3];    /* m/s^2 */
  float yaw_deg;            /* attitude.yaw */
  float yaw_rate_deg;       /* attitudeRate.yaw (deg/s) */
  float quaternion_xyzw[4]; /* attitudeQuaternion, for mode_quat */
  float thrust;             /* thrust, read when z is disabled (manual modes) */
  int mode_x, mode_y, mode_z, mode_roll, mode_pitch, mode_yaw, mode_quat;
  int velocity_body;        /* non-zero: velocity is in the body's yaw frame */
} cf_setpoint_view;

/* What cf_setpoint_to_quadsmc makes of a setpoint. */
#define CF_SETPOINT_OFF 0 /* the firmware's stop (z disabled, no thrust: its null setpoint): motors off */
#define CF_SETPOINT_FLY 1 /* the quadsmc setpoint written is to be flown */

/* What a setpoint asked for that is not flown, as bits: the rest of it is flown, and an axis
 * refused is held where it was. quadsmc is a position controller: it flies no attitude, attitude
 * rate or thrust of a manual mode. */
#define CF_REFUSED_ATTITUDE (1u << 0)      /* roll or pitch in abs mode (or mode.quat) with x or y disabled */
#define CF_REFUSED_ATTITUDE_RATE (1u << 1) /* roll or pitch in velocity (rate) mode with x or y disabled */
#define CF_REFUSED_MANUAL_THRUST (1u << 2) /* z disabled with thrust: z held in flight, motors stay off on the ground */
#define CF_REFUSED_MODE (1u << 3)          /* a mode that is not disable, abs or velocity: that axis held */
#define CF_REFUSED_NONFINITE (1u << 4)     /* a value read is NaN or infinite: the last setpoint flown again */

/* What the conversion holds between ticks: the position a velocity-mode axis integrates, the
 * held yaw, whether the vehicle was flying at the last tick, the setpoint flown last, and what
 * was refused at the last tick (CF_REFUSED_* bits). */
typedef struct {
  float position[3];
  float yaw;
  int flying;
  quadsmc_setpoint_f last;
  unsigned refused;
} cf_setpoint_memory;

static inline float cf_radians(float degrees) { return degrees * (3.14159265358979f / 180.0f); }

/* Heading of the body x axis of a quaternion (w, x, y, z) in the world (rad, ZYX yaw). */
static inline float cf_yaw_of_quaternion(const float q_wxyz[4]) {
  const float w = q_wxyz[0], x = q_wxyz[1], y = q_wxyz[2], z = q_wxyz[3];
  return atan2f(2.0f * (w * z + x * y), 1.0f - 2.0f * (y * y + z * z));
}

/* The estimator's state: position, velocity, attitudeQuaternion (x, y, z, w) and gyro (deg/s). */
static inline void cf_state_to_quadsmc(const float position[3], const float velocity[3], const float quaternion_xyzw[4],
                                       const float gyro_deg_s[3], quadsmc_state_f* out) {
  int i;
  for (i = 0; i < 3; ++i) {
    out->position[i] = position[i];
    out->velocity[i] = velocity[i];
    out->body_rate[i] = cf_radians(gyro_deg_s[i]);
  }
  out->quaternion[0] = quaternion_xyzw[3]; /* w first for quadsmc */
  out->quaternion[1] = quaternion_xyzw[0];
  out->quaternion[2] = quaternion_xyzw[1];
  out->quaternion[3] = quaternion_xyzw[2];
  for (i = 0; i < 4; ++i) out->rotor_speed[i] = 0.0f;
  out->rotor_speed_valid = false; /* the Crazyflie does not measure them */
}

/* The legacy state_t.attitude (degrees, pitch inverted) as quadsmc's ZYX (psi, theta, phi) in
 * radians, for a host that has no quaternion. */
static inline void cf_legacy_attitude_to_euler(float roll_deg, float pitch_deg, float yaw_deg, float psi_theta_phi[3]) {
  psi_theta_phi[0] = cf_radians(yaw_deg);
  psi_theta_phi[1] = -cf_radians(pitch_deg);
  psi_theta_phi[2] = cf_radians(roll_deg);
}

static inline int cf_mode_known(int mode) {
  return mode == CF_MODE_DISABLE || mode == CF_MODE_ABS || mode == CF_MODE_VELOCITY;
}

static inline int cf_setpoint_finite(const quadsmc_setpoint_f* sp, const cf_setpoint_memory* m) {
  int i, finite = isfinite(sp->yaw) && isfinite(sp->yaw_rate) && isfinite(sp->yaw_accel) && isfinite(m->yaw);
  for (i = 0; i < 3; ++i) {
    finite = finite && isfinite(sp->position[i]) && isfinite(sp->velocity[i]) && isfinite(sp->acceleration[i]) &&
             isfinite(m->position[i]);
  }
  return finite;
}

/* Whether every value the setpoint's modes make the conversion read is finite. */
static inline int cf_setpoint_reads_finite(const cf_setpoint_view* in) {
  const int modes[3] = {in->mode_x, in->mode_y, in->mode_z};
  int i, finite = 1;
  for (i = 0; i < 3; ++i) {
    const int body_xy = in->velocity_body && i < 2; /* a body velocity mixes x and y */
    if (modes[i] == CF_MODE_ABS) {
      finite = finite && isfinite(in->position[i]) && isfinite(in->acceleration[i]);
    }
    if (modes[i] == CF_MODE_ABS || modes[i] == CF_MODE_VELOCITY) {
      finite = finite && (body_xy ? isfinite(in->velocity[0]) && isfinite(in->velocity[1]) : isfinite(in->velocity[i]));
    }
  }
  if (in->mode_yaw == CF_MODE_ABS) finite = finite && isfinite(in->yaw_deg);
  if (in->mode_yaw == CF_MODE_VELOCITY) finite = finite && isfinite(in->yaw_rate_deg);
  if (in->mode_yaw == CF_MODE_DISABLE && in->mode_quat == CF_MODE_ABS) {
    for (i = 0; i < 4; ++i) finite = finite && isfinite(in->quaternion_xyzw[i]);
  }
  return finite;
}

/* What a setpoint asks for that quadsmc does not fly (CF_REFUSED_* bits, without NONFINITE). */
static inline unsigned cf_setpoint_refusals(const cf_setpoint_view* in) {
  const int xy_flown = (in->mode_x == CF_MODE_ABS || in->mode_x == CF_MODE_VELOCITY) &&
                       (in->mode_y == CF_MODE_ABS || in->mode_y == CF_MODE_VELOCITY);
  unsigned refused = 0u;
  if (!cf_mode_known(in->mode_x) || !cf_mode_known(in->mode_y) || !cf_mode_known(in->mode_z) ||
      !cf_mode_known(in->mode_roll) || !cf_mode_known(in->mode_pitch) || !cf_mode_known(in->mode_yaw) ||
      !cf_mode_known(in->mode_quat)) {
    refused |= CF_REFUSED_MODE;
  }
  if (!xy_flown) { /* the position modes, when flown, take precedence over attitude (as the firmware's own) */
    if (in->mode_roll == CF_MODE_ABS || in->mode_pitch == CF_MODE_ABS || in->mode_quat == CF_MODE_ABS) {
      refused |= CF_REFUSED_ATTITUDE;
    }
    if (in->mode_roll == CF_MODE_VELOCITY || in->mode_pitch == CF_MODE_VELOCITY) refused |= CF_REFUSED_ATTITUDE_RATE;
  }
  if (in->mode_z == CF_MODE_DISABLE && !islessequal(fabsf(in->thrust), 0.0f)) refused |= CF_REFUSED_MANUAL_THRUST;
  return refused;
}

/* A setpoint with a NaN or infinite value read: for this tick, the last setpoint flown again
 * (or, if none was, a hover where the vehicle is); memory is not advanced. */
static inline int cf_setpoint_hold(const quadsmc_state_f* state, unsigned refused, cf_setpoint_memory* memory,
                                   quadsmc_setpoint_f* out) {
  int i;
  memory->refused = refused | CF_REFUSED_NONFINITE;
  if (!memory->flying) {
    for (i = 0; i < 3; ++i) {
      memory->position[i] = state->position[i];
      memory->last.position[i] = state->position[i];
      memory->last.velocity[i] = 0.0f;
      memory->last.acceleration[i] = 0.0f;
    }
    memory->yaw = memory->last.yaw = cf_yaw_of_quaternion(state->quaternion);
    memory->last.yaw_rate = memory->last.yaw_accel = 0.0f;
    memory->flying = 1;
  }
  *out = memory->last;
  return CF_SETPOINT_FLY;
}

/* quadsmc's setpoint from the firmware's, for one tick of dt seconds. Returns CF_SETPOINT_FLY
 * with the setpoint in *out, or CF_SETPOINT_OFF for the firmware's stop (z disabled with zero
 * thrust) and while the vehicle is on the ground and the setpoint flies nothing quadsmc flies.
 * memory->refused says what was not flown (CF_REFUSED_*); in flight, nothing refused turns the
 * motors off: a refused axis is held, and a setpoint with a NaN or infinite value read (or
 * whose integration overflows) is replaced, for that tick only, by the last one flown.
 *   abs axis:      position, velocity and acceleration as given
 *   velocity axis: the velocity (rotated by the current yaw when velocity_body), the position
 *                  integrated from where the axis was held
 *   disabled x, y: the position held
 *   disabled z:    zero thrust is the stop; with thrust, in flight, the altitude held
 *   yaw:           abs: attitude.yaw; velocity: integrated from the held yaw at attitudeRate.yaw;
 *                  quat abs: the quaternion's yaw; otherwise held */
static inline int cf_setpoint_to_quadsmc(const cf_setpoint_view* in, const quadsmc_state_f* state, float dt,
                                         cf_setpoint_memory* memory, quadsmc_setpoint_f* out) {
  const int modes[3] = {in->mode_x, in->mode_y, in->mode_z};
  const float yaw_now = cf_yaw_of_quaternion(state->quaternion);
  const int z_flown = in->mode_z == CF_MODE_ABS || in->mode_z == CF_MODE_VELOCITY;
  cf_setpoint_memory next = *memory;
  quadsmc_setpoint_f sp;
  float velocity[3];
  int i;
  next.refused = cf_setpoint_refusals(in);
  if (in->mode_z == CF_MODE_DISABLE && islessequal(fabsf(in->thrust), 0.0f)) { /* the stop */
    next.flying = 0;
    *memory = next;
    return CF_SETPOINT_OFF;
  }
  if (!z_flown && !memory->flying) { /* nothing quadsmc flies asked of a vehicle on the ground */
    *memory = next;
    return CF_SETPOINT_OFF;
  }
  if (!cf_setpoint_reads_finite(in)) return cf_setpoint_hold(state, next.refused, memory, out);
  if (!next.flying) { /* take off from where the vehicle is */
    for (i = 0; i < 3; ++i) next.position[i] = state->position[i];
    next.yaw = yaw_now;
    next.flying = 1;
  }
  for (i = 0; i < 3; ++i) velocity[i] = in->velocity[i];
  if (in->velocity_body) { /* body yaw frame to world */
    const float c = cosf(yaw_now), s = sinf(yaw_now);
    velocity[0] = c * in->velocity[0] - s * in->velocity[1];
    velocity[1] = s * in->velocity[0] + c * in->velocity[1];
  }
  for (i = 0; i < 3; ++i) {
    if (modes[i] == CF_MODE_ABS) {
      next.position[i] = in->position[i];
      sp.velocity[i] = velocity[i];
      sp.acceleration[i] = in->acceleration[i];
    } else if (modes[i] == CF_MODE_VELOCITY) {
      next.position[i] += velocity[i] * dt;
      sp.velocity[i] = velocity[i];
      sp.acceleration[i] = 0.0f;
    } else { /* disabled or unknown: held */
      sp.velocity[i] = 0.0f;
      sp.acceleration[i] = 0.0f;
    }
    sp.position[i] = next.position[i];
  }
  sp.yaw_rate = 0.0f;
  sp.yaw_accel = 0.0f;
  if (in->mode_yaw == CF_MODE_ABS) {
    next.yaw = cf_radians(in->yaw_deg);
  } else if (in->mode_yaw == CF_MODE_VELOCITY) {
    sp.yaw_rate = cf_radians(in->yaw_rate_deg);
    next.yaw += sp.yaw_rate * dt;
    /* kept in (-pi, pi]: the controller wraps the error, and float keeps its resolution */
    if (isgreater(next.yaw, 3.14159265358979f)) next.yaw -= 6.28318530717959f;
    if (islessequal(next.yaw, -3.14159265358979f)) next.yaw += 6.28318530717959f;
  } else if (in->mode_yaw == CF_MODE_DISABLE && in->mode_quat == CF_MODE_ABS) {
    const float q_wxyz[4] = {in->quaternion_xyzw[3], in->quaternion_xyzw[0], in->quaternion_xyzw[1],
                             in->quaternion_xyzw[2]};
    next.yaw = cf_yaw_of_quaternion(q_wxyz);
  }
  sp.yaw = next.yaw;
  if (!cf_setpoint_finite(&sp, &next)) return cf_setpoint_hold(state, next.refused, memory, out); /* overflowed */
  next.last = sp;
  *memory = next;
  *out = sp;
  return CF_SETPOINT_FLY;
}

/* A short text for each CF_REFUSED_* bit, for the console. */
static inline const char* cf_refusal_text(unsigned bit) {
  switch (bit) {
    case CF_REFUSED_ATTITUDE: return "attitude setpoint not flown (quadsmc flies position): x, y held";
    case CF_REFUSED_ATTITUDE_RATE: return "attitude-rate setpoint not flown (quadsmc flies position): x, y held";
    case CF_REFUSED_MANUAL_THRUST: return "manual thrust not flown (quadsmc flies position): z held in flight, off on the ground";
    case CF_REFUSED_MODE: return "a setpoint mode is not modeDisable, modeAbs or modeVelocity: that axis held";
    case CF_REFUSED_NONFINITE: return "a setpoint value is NaN or infinite: the last setpoint flown for this tick";
    default: return "unknown refusal";
  }
}

#endif /* CRAZYFLIE_TO_QUADSMC_H */
