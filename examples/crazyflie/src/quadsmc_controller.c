/* quadsmc as a Crazyflie out-of-tree controller: the sliding-mode controller of quadsmc, through
 * its C API, with the Crazyflie 2.x preset and its designed gains, at the firmware's attitude
 * rate (500 Hz), answering in controlModeForceTorque. Gains and limits are parameters (group
 * ctrlSmc; set ctrlSmc.apply to 1 to fly the new values), the surfaces, the status and the
 * saturation are log variables (group ctrlSmc). */
#include <stdbool.h>
#include <stdint.h>
#include <string.h>

#include "FreeRTOS.h"
#include "app.h"
#include "task.h"

#define DEBUG_MODULE "QUADSMC"
#include "debug.h"

#include "controller.h"
#include "log.h"
#include "param.h"
#include "stabilizer_types.h"

#include "crazyflie_to_quadsmc.h"
#include "quadsmc/c/quadsmc.h"

/* The app task is not needed: the stabilizer calls the controller. */
void appMain(void) {
  while (1) vTaskDelay(M2T(2000));
}

/* Everything in static storage: no heap. */
static quadsmc_controller_f g_controller;
static quadsmc_vehicle_f g_vehicle;
static quadsmc_config_f g_config;   /* the parameters point into it */
static quadsmc_config_f g_applied;  /* the configuration flying now */
static quadsmc_state_f g_state;
static quadsmc_setpoint_f g_setpoint;
static quadsmc_output_f g_output;
static cf_setpoint_memory g_memory;
static volatile uint8_t g_apply_pending;
static uint8_t g_apply;
static uint32_t g_init_error; /* QUADSMC_OK or the last refused configuration's code */
static float g_saturation;    /* 1 when the mixer saturated in the last update, for the log */

/* Builds the controller from g_config; a refused configuration leaves the previous one flying. */
static void apply_config(void) {
  const char* message = NULL;
  const int code = quadsmc_init_f(&g_controller, &g_vehicle, &g_config, QUADSMC_FRAME_ENU_FLU, &message);
  g_init_error = (uint32_t)code;
  if (code == QUADSMC_OK) {
    g_applied = g_config;
    DEBUG_PRINT("configuration applied\n");
    return;
  }
  DEBUG_PRINT("configuration refused: %s\n", message);
  g_config = g_applied;
  quadsmc_init_f(&g_controller, &g_vehicle, &g_applied, QUADSMC_FRAME_ENU_FLU, NULL);
}

/* Runs in the parameter task: the controller is rebuilt at its next tick, in the stabilizer's. */
static void request_apply(void) { g_apply_pending = 1; }

void controllerOutOfTreeInit(void) {
  quadsmc_vehicle_preset_f(&g_vehicle, QUADSMC_PRESET_CRAZYFLIE);
  quadsmc_config_preset_f(&g_config, QUADSMC_PRESET_CRAZYFLIE, (float)ATTITUDE_RATE);
  g_applied = g_config;
  memset(&g_memory, 0, sizeof g_memory);
  apply_config();
}

bool controllerOutOfTreeTest(void) { return g_init_error == QUADSMC_OK; }

void controllerOutOfTree(control_t* control, const setpoint_t* setpoint, const sensorData_t* sensors,
                         const state_t* state, const stabilizerStep_t stabilizerStep) {
  const float dt = 1.0f / (float)ATTITUDE_RATE;
  const float position[3] = {state->position.x, state->position.y, state->position.z};
  const float velocity[3] = {state->velocity.x, state->velocity.y, state->velocity.z};
  const float quaternion[4] = {state->attitudeQuaternion.x, state->attitudeQuaternion.y, state->attitudeQuaternion.z,
                               state->attitudeQuaternion.w};
  const float gyro[3] = {sensors->gyro.x, sensors->gyro.y, sensors->gyro.z};
  cf_setpoint_view view;
  if (!RATE_DO_EXECUTE(ATTITUDE_RATE, stabilizerStep)) return;
  if (g_apply_pending) {
    g_apply_pending = 0;
    g_apply = 0;
    apply_config();
  }
  cf_state_to_quadsmc(position, velocity, quaternion, gyro, &g_state);
  view.position[0] = setpoint->position.x;
  view.position[1] = setpoint->position.y;
  view.position[2] = setpoint->position.z;
  view.velocity[0] = setpoint->velocity.x;
  view.velocity[1] = setpoint->velocity.y;
  view.velocity[2] = setpoint->velocity.z;
  view.acceleration[0] = setpoint->acceleration.x;
  view.acceleration[1] = setpoint->acceleration.y;
  view.acceleration[2] = setpoint->acceleration.z;
  view.yaw_deg = setpoint->attitude.yaw;
  view.yaw_rate_deg = setpoint->attitudeRate.yaw;
  view.quaternion_xyzw[0] = setpoint->attitudeQuaternion.x;
  view.quaternion_xyzw[1] = setpoint->attitudeQuaternion.y;
  view.quaternion_xyzw[2] = setpoint->attitudeQuaternion.z;
  view.quaternion_xyzw[3] = setpoint->attitudeQuaternion.w;
  view.mode_x = (int)setpoint->mode.x;
  view.mode_y = (int)setpoint->mode.y;
  view.mode_z = (int)setpoint->mode.z;
  view.mode_yaw = (int)setpoint->mode.yaw;
  view.mode_quat = (int)setpoint->mode.quat;
  view.velocity_body = setpoint->velocity_body ? 1 : 0;

  control->controlMode = controlModeForceTorque;
  if (!cf_setpoint_to_quadsmc(&view, &g_state, dt, &g_memory, &g_setpoint)) {
    /* nothing to fly (on the ground, or a manual attitude mode quadsmc does not fly): motors off */
    control->thrustSi = 0.0f;
    control->torqueX = 0.0f;
    control->torqueY = 0.0f;
    control->torqueZ = 0.0f;
    quadsmc_reset_f(&g_controller);
    return;
  }
  quadsmc_update_f(&g_controller, &g_state, &g_setpoint, dt, &g_output);
  g_saturation = (g_output.status & (QUADSMC_STATUS_THRUST_SATURATED | QUADSMC_STATUS_ROLL_PITCH_SATURATED |
                                     QUADSMC_STATUS_YAW_SATURATED)) != 0u ? 1.0f : 0.0f;
  control->thrustSi = g_output.thrust;
  control->torqueX = g_output.torque[0];
  control->torqueY = g_output.torque[1];
  control->torqueZ = g_output.torque[2];
}

/* Gains of the six laws (x, y, z, yaw, pitch, roll), the command filter and the limits. Set
 * apply to 1 to fly them; a refused set is logged (ctrlSmc.initError) and the old one kept. */
PARAM_GROUP_START(ctrlSmc)
PARAM_ADD(PARAM_FLOAT, lambda_x, &g_config.lambda[0])
PARAM_ADD(PARAM_FLOAT, lambda_y, &g_config.lambda[1])
PARAM_ADD(PARAM_FLOAT, lambda_z, &g_config.lambda[2])
PARAM_ADD(PARAM_FLOAT, lambda_yaw, &g_config.lambda[3])
PARAM_ADD(PARAM_FLOAT, lambda_pitch, &g_config.lambda[4])
PARAM_ADD(PARAM_FLOAT, lambda_roll, &g_config.lambda[5])
PARAM_ADD(PARAM_FLOAT, k_x, &g_config.k[0])
PARAM_ADD(PARAM_FLOAT, k_y, &g_config.k[1])
PARAM_ADD(PARAM_FLOAT, k_z, &g_config.k[2])
PARAM_ADD(PARAM_FLOAT, k_yaw, &g_config.k[3])
PARAM_ADD(PARAM_FLOAT, k_pitch, &g_config.k[4])
PARAM_ADD(PARAM_FLOAT, k_roll, &g_config.k[5])
PARAM_ADD(PARAM_FLOAT, phi_x, &g_config.boundary_layer[0])
PARAM_ADD(PARAM_FLOAT, phi_y, &g_config.boundary_layer[1])
PARAM_ADD(PARAM_FLOAT, phi_z, &g_config.boundary_layer[2])
PARAM_ADD(PARAM_FLOAT, phi_yaw, &g_config.boundary_layer[3])
PARAM_ADD(PARAM_FLOAT, phi_pitch, &g_config.boundary_layer[4])
PARAM_ADD(PARAM_FLOAT, phi_roll, &g_config.boundary_layer[5])
PARAM_ADD(PARAM_FLOAT, ki_x, &g_config.integral_gain[0])
PARAM_ADD(PARAM_FLOAT, ki_y, &g_config.integral_gain[1])
PARAM_ADD(PARAM_FLOAT, ki_z, &g_config.integral_gain[2])
PARAM_ADD(PARAM_FLOAT, filterFreq, &g_config.command_filter_frequency)
PARAM_ADD(PARAM_FLOAT, maxTilt, &g_config.max_tilt)
PARAM_ADD(PARAM_FLOAT, maxIntegral, &g_config.max_integral_accel)
PARAM_ADD(PARAM_FLOAT, maxTrackErr, &g_config.max_tracking_error)
PARAM_ADD(PARAM_FLOAT, mass, &g_vehicle.mass)
PARAM_ADD_WITH_CALLBACK(PARAM_UINT8, apply, &g_apply, &request_apply)
PARAM_GROUP_STOP(ctrlSmc)

/* Surfaces S (x, y, z, yaw, pitch, roll), status bits, saturation, the wrench sent. */
LOG_GROUP_START(ctrlSmc)
LOG_ADD(LOG_FLOAT, S_x, &g_output.surface[0])
LOG_ADD(LOG_FLOAT, S_y, &g_output.surface[1])
LOG_ADD(LOG_FLOAT, S_z, &g_output.surface[2])
LOG_ADD(LOG_FLOAT, S_yaw, &g_output.surface[3])
LOG_ADD(LOG_FLOAT, S_pitch, &g_output.surface[4])
LOG_ADD(LOG_FLOAT, S_roll, &g_output.surface[5])
LOG_ADD(LOG_UINT32, status, &g_output.status)
LOG_ADD(LOG_UINT32, convStatus, &g_output.conversion_status)
LOG_ADD(LOG_FLOAT, saturated, &g_saturation)
LOG_ADD(LOG_UINT32, initError, &g_init_error)
LOG_ADD(LOG_FLOAT, thrustSi, &g_output.thrust)
LOG_ADD(LOG_FLOAT, torqueX, &g_output.torque[0])
LOG_ADD(LOG_FLOAT, torqueY, &g_output.torque[1])
LOG_ADD(LOG_FLOAT, torqueZ, &g_output.torque[2])
LOG_ADD(LOG_FLOAT, thrustReq, &g_output.thrust_request)
LOG_ADD(LOG_FLOAT, yawRef, &g_setpoint.yaw)
LOG_GROUP_STOP(ctrlSmc)
