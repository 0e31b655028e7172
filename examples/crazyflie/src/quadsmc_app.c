/* The Crazyflie app's logic (quadsmc_app.h). */
#include "quadsmc_app.h"

#include <string.h>

quadsmc_result cf_app_init(cf_quadsmc_app* app, float control_rate_hz, const char** message) {
  quadsmc_result code;
  memset(app, 0, sizeof *app);
  quadsmc_vehicle_preset_f(&app->vehicle, QUADSMC_PRESET_CRAZYFLIE);
  quadsmc_config_preset_f(&app->config, QUADSMC_PRESET_CRAZYFLIE, control_rate_hz);
  /* the super-twisting gains designed for the same vehicle, rate and default budget, in the
     parameters for when ctrlSmc.law selects that law (flown_config is the scratch: set below) */
  if (quadsmc_config_design_law_f(&app->flown_config, &app->vehicle, control_rate_hz, 0.5f, 0.3f, 2.0f,
                                  QUADSMC_ALGORITHM_SUPER_TWISTING, NULL) == QUADSMC_OK) {
    memcpy(app->config.twisting_root_gain, app->flown_config.twisting_root_gain, sizeof app->config.twisting_root_gain);
    memcpy(app->config.twisting_sign_gain, app->flown_config.twisting_sign_gain, sizeof app->config.twisting_sign_gain);
  }
  code = quadsmc_init_f(&app->controller, &app->vehicle, &app->config, QUADSMC_FRAME_ENU_FLU, message);
  app->apply_error = (uint32_t)code;
  app->initialised = code == QUADSMC_OK;
  app->flown_vehicle = app->vehicle;
  app->flown_config = app->config;
  return code;
}

quadsmc_result cf_app_apply(cf_quadsmc_app* app, const char** message) {
  const quadsmc_result code = app->initialised
                       ? quadsmc_retune_f(&app->controller, &app->vehicle, &app->config, message)
                       : quadsmc_init_f(&app->controller, &app->vehicle, &app->config, QUADSMC_FRAME_ENU_FLU, message);
  app->apply_error = (uint32_t)code;
  if (code != QUADSMC_OK) { /* the parameters show what is flown again */
    app->vehicle = app->flown_vehicle;
    app->config = app->flown_config;
    return code;
  }
  app->initialised = 1;
  app->flown_vehicle = app->vehicle;
  app->flown_config = app->config;
  return code;
}

unsigned cf_app_step(cf_quadsmc_app* app, const cf_setpoint_view* setpoint, const float position[3],
                     const float velocity[3], const float quaternion_xyzw[4], const float gyro_deg_s[3], float dt,
                     cf_wrench* out) {
  const unsigned before = app->refused;
  int i;
  cf_state_to_quadsmc(position, velocity, quaternion_xyzw, gyro_deg_s, &app->state);
  if (cf_setpoint_to_quadsmc(setpoint, &app->state, dt, &app->memory, &app->setpoint) == CF_SETPOINT_OFF) {
    memset(out, 0, sizeof *out);
    memset(&app->output, 0, sizeof app->output);
    app->saturated = 0.0f;
    quadsmc_reset_f(&app->controller);
  } else {
    quadsmc_update_f(&app->controller, &app->state, &app->setpoint, dt, &app->output);
    app->saturated = (app->output.status & (QUADSMC_STATUS_THRUST_SATURATED | QUADSMC_STATUS_ROLL_PITCH_SATURATED |
                                            QUADSMC_STATUS_YAW_SATURATED)) != 0u
                         ? 1.0f
                         : 0.0f;
    out->thrust_N = app->output.thrust;
    for (i = 0; i < 3; ++i) out->torque_Nm[i] = app->output.torque[i];
  }
  app->refused = app->memory.refused;
  if (app->refused != 0u) ++app->refused_ticks;
  return app->refused & ~before;
}
