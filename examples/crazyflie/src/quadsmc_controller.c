/* quadsmc as a Crazyflie out-of-tree controller: the sliding-mode controller of quadsmc, through
 * its C API, with the Crazyflie 2.x preset and its designed gains, at the firmware's attitude
 * rate (500 Hz), answering in controlModeForceTorque. Gains and limits are parameters (group
 * ctrlSmc; set ctrlSmc.apply to 1 to fly the new values), the surfaces, the status, the
 * saturation and what was refused are log variables (group ctrlSmc). What it does is in
 * quadsmc_app.c; this file connects it to the firmware. */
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

#include "quadsmc_app.h"

/* The app task is not needed: the stabilizer calls the controller. */
void appMain(void) {
  while (1) vTaskDelay(M2T(2000));
}

/* Everything in static storage: no heap. The parameters point into g_app.vehicle and
 * g_app.config; the controller flies them only once applied. */
static cf_quadsmc_app g_app;
/* ctrlSmc.law is written as a PARAM_INT32 */
_Static_assert(sizeof g_app.config.algorithm == sizeof(int32_t), "quadsmc_algorithm is 32 bits wide");
static volatile uint8_t g_apply_pending;
static uint8_t g_apply;

/* Runs in the parameter task: the set is applied at the controller's next tick, in the stabilizer's. */
static void request_apply(void) { g_apply_pending = 1; }

/* A console line for each refusal newly met (quadsmc_app.h's CF_REFUSED_* bits). */
static void print_refusals(unsigned bits) {
  unsigned bit;
  for (bit = 1u; bit != 0u && bit <= bits; bit <<= 1) {
    if (bits & bit) DEBUG_PRINT("setpoint refused: %s\n", cf_refusal_text(bit));
  }
}

void controllerOutOfTreeInit(void) {
  const char* message = NULL;
  if (cf_app_init(&g_app, (float)ATTITUDE_RATE, &message) != QUADSMC_OK) {
    DEBUG_PRINT("preset refused: %s\n", message);
  }
}

bool controllerOutOfTreeTest(void) { return g_app.initialised != 0; }

void controllerOutOfTree(control_t* control, const setpoint_t* setpoint, const sensorData_t* sensors,
                         const state_t* state, const stabilizerStep_t stabilizerStep) {
  const float dt = 1.0f / (float)ATTITUDE_RATE;
  const float position[3] = {state->position.x, state->position.y, state->position.z};
  const float velocity[3] = {state->velocity.x, state->velocity.y, state->velocity.z};
  const float quaternion[4] = {state->attitudeQuaternion.x, state->attitudeQuaternion.y, state->attitudeQuaternion.z,
                               state->attitudeQuaternion.w};
  const float gyro[3] = {sensors->gyro.x, sensors->gyro.y, sensors->gyro.z};
  cf_setpoint_view view;
  cf_wrench wrench;
  unsigned refused;
  if (!RATE_DO_EXECUTE(ATTITUDE_RATE, stabilizerStep)) return;
  if (g_apply_pending) {
    const char* message = NULL;
    g_apply_pending = 0;
    g_apply = 0;
    if (cf_app_apply(&g_app, &message) == QUADSMC_OK) {
      DEBUG_PRINT("configuration applied\n");
    } else {
      DEBUG_PRINT("configuration refused, the previous one flies on: %s\n", message);
    }
  }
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
  view.thrust = setpoint->thrust;
  view.mode_x = (int)setpoint->mode.x;
  view.mode_y = (int)setpoint->mode.y;
  view.mode_z = (int)setpoint->mode.z;
  view.mode_roll = (int)setpoint->mode.roll;
  view.mode_pitch = (int)setpoint->mode.pitch;
  view.mode_yaw = (int)setpoint->mode.yaw;
  view.mode_quat = (int)setpoint->mode.quat;
  view.velocity_body = setpoint->velocity_body ? 1 : 0;

  refused = cf_app_step(&g_app, &view, position, velocity, quaternion, gyro, dt, &wrench);
  if (refused != 0u) print_refusals(refused);
  control->controlMode = controlModeForceTorque;
  control->thrustSi = wrench.thrust_N;
  control->torqueX = wrench.torque_Nm[0];
  control->torqueY = wrench.torque_Nm[1];
  control->torqueZ = wrench.torque_Nm[2];
}

/* Gains of the six laws (x, y, z, yaw, pitch, roll), the law (0 first-order, 1 super-twisting
 * with k1_*, k2_* and every ki_* 0), the command filter, the limits and the mass. Set apply to 1
 * to fly them, integrals kept; a refused set is logged (ctrlSmc.initError, and the console) and
 * the vehicle flies on with the previous one. */
PARAM_GROUP_START(ctrlSmc)
PARAM_ADD(PARAM_FLOAT, lambda_x, &g_app.config.lambda[0])
PARAM_ADD(PARAM_FLOAT, lambda_y, &g_app.config.lambda[1])
PARAM_ADD(PARAM_FLOAT, lambda_z, &g_app.config.lambda[2])
PARAM_ADD(PARAM_FLOAT, lambda_yaw, &g_app.config.lambda[3])
PARAM_ADD(PARAM_FLOAT, lambda_pitch, &g_app.config.lambda[4])
PARAM_ADD(PARAM_FLOAT, lambda_roll, &g_app.config.lambda[5])
PARAM_ADD(PARAM_FLOAT, k_x, &g_app.config.k[0])
PARAM_ADD(PARAM_FLOAT, k_y, &g_app.config.k[1])
PARAM_ADD(PARAM_FLOAT, k_z, &g_app.config.k[2])
PARAM_ADD(PARAM_FLOAT, k_yaw, &g_app.config.k[3])
PARAM_ADD(PARAM_FLOAT, k_pitch, &g_app.config.k[4])
PARAM_ADD(PARAM_FLOAT, k_roll, &g_app.config.k[5])
PARAM_ADD(PARAM_FLOAT, phi_x, &g_app.config.boundary_layer[0])
PARAM_ADD(PARAM_FLOAT, phi_y, &g_app.config.boundary_layer[1])
PARAM_ADD(PARAM_FLOAT, phi_z, &g_app.config.boundary_layer[2])
PARAM_ADD(PARAM_FLOAT, phi_yaw, &g_app.config.boundary_layer[3])
PARAM_ADD(PARAM_FLOAT, phi_pitch, &g_app.config.boundary_layer[4])
PARAM_ADD(PARAM_FLOAT, phi_roll, &g_app.config.boundary_layer[5])
PARAM_ADD(PARAM_FLOAT, ki_x, &g_app.config.integral_gain[0])
PARAM_ADD(PARAM_FLOAT, ki_y, &g_app.config.integral_gain[1])
PARAM_ADD(PARAM_FLOAT, ki_z, &g_app.config.integral_gain[2])
PARAM_ADD(PARAM_INT32, law, &g_app.config.algorithm)
PARAM_ADD(PARAM_FLOAT, k1_x, &g_app.config.twisting_root_gain[0])
PARAM_ADD(PARAM_FLOAT, k1_y, &g_app.config.twisting_root_gain[1])
PARAM_ADD(PARAM_FLOAT, k1_z, &g_app.config.twisting_root_gain[2])
PARAM_ADD(PARAM_FLOAT, k1_yaw, &g_app.config.twisting_root_gain[3])
PARAM_ADD(PARAM_FLOAT, k1_pitch, &g_app.config.twisting_root_gain[4])
PARAM_ADD(PARAM_FLOAT, k1_roll, &g_app.config.twisting_root_gain[5])
PARAM_ADD(PARAM_FLOAT, k2_x, &g_app.config.twisting_sign_gain[0])
PARAM_ADD(PARAM_FLOAT, k2_y, &g_app.config.twisting_sign_gain[1])
PARAM_ADD(PARAM_FLOAT, k2_z, &g_app.config.twisting_sign_gain[2])
PARAM_ADD(PARAM_FLOAT, k2_yaw, &g_app.config.twisting_sign_gain[3])
PARAM_ADD(PARAM_FLOAT, k2_pitch, &g_app.config.twisting_sign_gain[4])
PARAM_ADD(PARAM_FLOAT, k2_roll, &g_app.config.twisting_sign_gain[5])
PARAM_ADD(PARAM_FLOAT, filterFreq, &g_app.config.command_filter_frequency)
PARAM_ADD(PARAM_FLOAT, maxTilt, &g_app.config.max_tilt)
PARAM_ADD(PARAM_FLOAT, maxIntegral, &g_app.config.max_integral_accel)
PARAM_ADD(PARAM_FLOAT, maxTrackErr, &g_app.config.max_tracking_error)
PARAM_ADD(PARAM_FLOAT, mass, &g_app.vehicle.mass)
PARAM_ADD_WITH_CALLBACK(PARAM_UINT8, apply, &g_apply, &request_apply)
PARAM_GROUP_STOP(ctrlSmc)

/* Surfaces S (x, y, z, yaw, pitch, roll), status bits, saturation, the wrench sent. */
LOG_GROUP_START(ctrlSmc)
LOG_ADD(LOG_FLOAT, S_x, &g_app.output.surface[0])
LOG_ADD(LOG_FLOAT, S_y, &g_app.output.surface[1])
LOG_ADD(LOG_FLOAT, S_z, &g_app.output.surface[2])
LOG_ADD(LOG_FLOAT, S_yaw, &g_app.output.surface[3])
LOG_ADD(LOG_FLOAT, S_pitch, &g_app.output.surface[4])
LOG_ADD(LOG_FLOAT, S_roll, &g_app.output.surface[5])
LOG_ADD(LOG_UINT32, status, &g_app.output.status)
LOG_ADD(LOG_UINT32, convStatus, &g_app.output.conversion_status)
LOG_ADD(LOG_FLOAT, saturated, &g_app.saturated)
LOG_ADD(LOG_UINT32, initError, &g_app.apply_error)
LOG_ADD(LOG_UINT32, refused, &g_app.refused)
LOG_ADD(LOG_UINT32, refusedTicks, &g_app.refused_ticks)
LOG_ADD(LOG_FLOAT, thrustSi, &g_app.output.thrust)
LOG_ADD(LOG_FLOAT, torqueX, &g_app.output.torque[0])
LOG_ADD(LOG_FLOAT, torqueY, &g_app.output.torque[1])
LOG_ADD(LOG_FLOAT, torqueZ, &g_app.output.torque[2])
LOG_ADD(LOG_FLOAT, thrustReq, &g_app.output.thrust_request)
LOG_ADD(LOG_FLOAT, yawRef, &g_app.setpoint.yaw)
LOG_GROUP_STOP(ctrlSmc)
