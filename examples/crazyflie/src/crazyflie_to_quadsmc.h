/* crazyflie_to_quadsmc.h: the Crazyflie firmware's units and conventions to quadsmc's C API, as
 * plain C99 on plain values (no firmware header), so that host tests check it without the
 * firmware's sources (tests/test_crazyflie_conversion.cpp).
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
  int mode_x, mode_y, mode_z, mode_yaw, mode_quat;
  int velocity_body;        /* 1: velocity is in the body's yaw frame */
} cf_setpoint_view;

/* What the conversion holds between ticks: the position a velocity-mode axis integrates, the
 * held yaw, and whether the vehicle was flying at the last tick. */
typedef struct {
  float position[3];
  float yaw;
  int flying;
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
  out->rotor_speed_valid = 0; /* the Crazyflie does not measure them */
}

/* The legacy state_t.attitude (degrees, pitch inverted) as quadsmc's ZYX (psi, theta, phi) in
 * radians, for a host that has no quaternion. */
static inline void cf_legacy_attitude_to_euler(float roll_deg, float pitch_deg, float yaw_deg, float psi_theta_phi[3]) {
  psi_theta_phi[0] = cf_radians(yaw_deg);
  psi_theta_phi[1] = -cf_radians(pitch_deg);
  psi_theta_phi[2] = cf_radians(roll_deg);
}

/* quadsmc's setpoint from the firmware's, for one tick of dt seconds. Returns 1 when there is
 * something to fly (z in abs or velocity mode), 0 otherwise: the caller then outputs no thrust
 * (on the ground, or a manual attitude mode, which quadsmc does not fly).
 *   abs axis:      position, velocity and acceleration as given
 *   velocity axis: the velocity (rotated by the current yaw when velocity_body), the position
 *                  integrated from where the axis was held
 *   disabled x, y: the position held
 *   yaw:           abs: attitude.yaw; velocity: integrated from the held yaw at attitudeRate.yaw;
 *                  quat abs: the quaternion's yaw; otherwise held */
static inline int cf_setpoint_to_quadsmc(const cf_setpoint_view* in, const quadsmc_state_f* state, float dt,
                                         cf_setpoint_memory* memory, quadsmc_setpoint_f* out) {
  const int modes[3] = {in->mode_x, in->mode_y, in->mode_z};
  const float yaw_now = cf_yaw_of_quaternion(state->quaternion);
  float velocity[3];
  int i;
  if (in->mode_z != CF_MODE_ABS && in->mode_z != CF_MODE_VELOCITY) {
    memory->flying = 0;
    return 0;
  }
  if (!memory->flying) { /* take off from where the vehicle is */
    for (i = 0; i < 3; ++i) memory->position[i] = state->position[i];
    memory->yaw = yaw_now;
    memory->flying = 1;
  }
  for (i = 0; i < 3; ++i) velocity[i] = in->velocity[i];
  if (in->velocity_body) { /* body yaw frame to world */
    const float c = cosf(yaw_now), s = sinf(yaw_now);
    velocity[0] = c * in->velocity[0] - s * in->velocity[1];
    velocity[1] = s * in->velocity[0] + c * in->velocity[1];
  }
  for (i = 0; i < 3; ++i) {
    if (modes[i] == CF_MODE_ABS) {
      memory->position[i] = in->position[i];
      out->velocity[i] = velocity[i];
      out->acceleration[i] = in->acceleration[i];
    } else if (modes[i] == CF_MODE_VELOCITY) {
      memory->position[i] += velocity[i] * dt;
      out->velocity[i] = velocity[i];
      out->acceleration[i] = 0.0f;
    } else {
      out->velocity[i] = 0.0f;
      out->acceleration[i] = 0.0f;
    }
    out->position[i] = memory->position[i];
  }
  out->yaw_rate = 0.0f;
  out->yaw_accel = 0.0f;
  if (in->mode_yaw == CF_MODE_ABS) {
    memory->yaw = cf_radians(in->yaw_deg);
  } else if (in->mode_yaw == CF_MODE_VELOCITY) {
    out->yaw_rate = cf_radians(in->yaw_rate_deg);
    memory->yaw += out->yaw_rate * dt;
    /* kept in (-pi, pi]: the controller wraps the error, and float keeps its resolution */
    if (memory->yaw > 3.14159265358979f) memory->yaw -= 6.28318530717959f;
    if (memory->yaw <= -3.14159265358979f) memory->yaw += 6.28318530717959f;
  } else if (in->mode_quat == CF_MODE_ABS) {
    const float q_wxyz[4] = {in->quaternion_xyzw[3], in->quaternion_xyzw[0], in->quaternion_xyzw[1],
                             in->quaternion_xyzw[2]};
    memory->yaw = cf_yaw_of_quaternion(q_wxyz);
  }
  out->yaw = memory->yaw;
  return 1;
}

#endif /* CRAZYFLIE_TO_QUADSMC_H */
