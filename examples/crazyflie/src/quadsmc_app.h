/* quadsmc_app.h: what the Crazyflie app does at each tick and at each parameter apply, as plain
 * C99 on plain values (no firmware header), so that the host flies it in the loop
 * (tests/crazyflie/test_crazyflie_app.cpp) exactly as the firmware does. quadsmc_controller.c is the glue
 * between this and the firmware's controller, parameter and log interfaces. */
#ifndef QUADSMC_APP_H
#define QUADSMC_APP_H

#include <stdint.h>

#include "crazyflie_to_quadsmc.h"
#include "quadsmc/c/quadsmc.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The wrench the app answers with (controlModeForceTorque): body FLU. */
typedef struct {
  float thrust_N;
  float torque_Nm[3];
} cf_wrench;

/* Everything the app keeps, in the caller's static storage: no heap. */
typedef struct {
  quadsmc_controller_f controller;
  quadsmc_vehicle_f vehicle;       /* what the parameters write */
  quadsmc_config_f config;         /* what the parameters write */
  quadsmc_vehicle_f flown_vehicle; /* what the controller flies */
  quadsmc_config_f flown_config;
  quadsmc_state_f state;
  quadsmc_setpoint_f setpoint;
  quadsmc_output_f output;
  cf_setpoint_memory memory;
  uint32_t apply_error;      /* QUADSMC_OK, or the code of the last refused parameter set */
  uint32_t refused;          /* CF_REFUSED_* bits of the last tick */
  uint32_t refused_ticks;    /* ticks with anything refused, since init */
  float saturated;           /* 1 when the mixer saturated in the last update */
  int initialised;           /* the controller flies a configuration */
} cf_quadsmc_app;

/* The Crazyflie preset with its designed gains at control_rate_hz, flying the first-order law;
 * the super-twisting gains designed for it are in the configuration too, for a switch of law in
 * flight. Returns QUADSMC_OK or the C API's code, with *message naming the value. */
quadsmc_result cf_app_init(cf_quadsmc_app* app, float control_rate_hz, const char** message);

/* Flies app->vehicle and app->config from the next tick on, keeping what the controller has
 * built up (quadsmc_retune_f: no integral is reset in flight). A refused set changes nothing the
 * vehicle flies: app->vehicle and app->config go back to what is flown, the code is kept in
 * apply_error and returned, *message names the value. */
quadsmc_result cf_app_apply(cf_quadsmc_app* app, const char** message);

/* One control tick: the estimator's state in the firmware's units (position m, velocity m/s,
 * attitudeQuaternion x, y, z, w, gyro deg/s) and the setpoint. Writes the wrench; returns the
 * CF_REFUSED_* bits newly set at this tick (for a console line), 0 when nothing new. */
unsigned cf_app_step(cf_quadsmc_app* app, const cf_setpoint_view* setpoint, const float position[3],
                     const float velocity[3], const float quaternion_xyzw[4], const float gyro_deg_s[3], float dt,
                     cf_wrench* out);

#ifdef __cplusplus
}
#endif

#endif /* QUADSMC_APP_H */
