/* A C API built with QUADSMC_C_CONTROLLERS=1 (the sliding-mode controller alone, as a firmware
 * that flies only it): the baselines' inits are refused naming QUADSMC_C_CONTROLLERS and leave no
 * controller, their configurations are still filled and designed, and the sliding-mode controller
 * is built, flies and retunes. Compiled as C99; exit 0 when everything holds. */
#include <stdio.h>
#include <string.h>

#include "quadsmc/c/quadsmc.h"

#include "check.h"

int main(void) {
  quadsmc_vehicle_f vehicle;
  quadsmc_config_f config;
  quadsmc_geometric_config_f geometric;
  quadsmc_pid_config_f pid;
  static quadsmc_controller_f controller;
  quadsmc_state_f state;
  quadsmc_setpoint_f setpoint;
  quadsmc_output_f out;
  const char* message = NULL;
  memset(&state, 0, sizeof state);
  memset(&setpoint, 0, sizeof setpoint);
  state.quaternion[0] = 1.0f;
  CHECK(quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE) == QUADSMC_OK &&
            quadsmc_config_preset_f(&config, QUADSMC_PRESET_CRAZYFLIE, 500.0f) == QUADSMC_OK,
        "presets");
  CHECK(quadsmc_geometric_config_design_f(&geometric, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_OK &&
            quadsmc_pid_config_design_f(&pid, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, &message) == QUADSMC_OK,
        "the baselines' designs: %s", message ? message : "");
  message = NULL;
  CHECK(quadsmc_init_geometric_f(&controller, &vehicle, &geometric, QUADSMC_FRAME_ENU_FLU, &message) ==
                QUADSMC_ERROR_ARGUMENT &&
            message != NULL && strstr(message, "QUADSMC_C_CONTROLLERS") != NULL &&
            quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_NONE,
        "geometric init in a sliding-mode-only build: %s", message ? message : "(no message)");
  message = NULL;
  CHECK(quadsmc_init_pid_f(&controller, &vehicle, &pid, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_ERROR_ARGUMENT &&
            message != NULL && strstr(message, "QUADSMC_C_CONTROLLERS") != NULL,
        "PID init in a sliding-mode-only build: %s", message ? message : "(no message)");
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  CHECK(out.status == QUADSMC_STATUS_CONFIG_INVALID && out.thrust == 0.0f, "a refused baseline: not the zeros");
  CHECK(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, &message) == QUADSMC_OK &&
            quadsmc_controller_kind_f(&controller) == QUADSMC_CONTROLLER_SLIDING_MODE &&
            quadsmc_retune_f(&controller, &vehicle, &config, &message) == QUADSMC_OK,
        "the sliding-mode controller: %s", message);
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  CHECK((out.status & QUADSMC_STATUS_FALLBACK_MASK) == 0 && out.thrust > 0.2f, "sliding mode: status %#lx",
        (unsigned long)out.status);
  printf("%s: %d failures\n", g_failures ? "FAILED" : "passed", g_failures);
  return g_failures ? 1 : 0;
}
