/* The C API from an outside C project: hover at 1 m for one update, in NED/FRD. */
#include <stdio.h>
#include <string.h>

#include <quadsmc/c/quadsmc.h>

static quadsmc_controller_f controller; /* static storage: no heap */

int main(void) {
  quadsmc_vehicle_f vehicle;
  quadsmc_config_f config;
  quadsmc_state_f state;
  quadsmc_setpoint_f setpoint;
  quadsmc_output_f out;
  const char* message = NULL;
  quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE);
  quadsmc_config_preset_f(&config, QUADSMC_PRESET_CRAZYFLIE, 500.0f);
  if (quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_NED_FRD, &message) != QUADSMC_OK) {
    fprintf(stderr, "quadsmc_init_f: %s\n", message);
    return 1;
  }
  memset(&state, 0, sizeof state);
  memset(&setpoint, 0, sizeof setpoint);
  state.quaternion[0] = 1.0f;
  state.position[2] = -1.0f; /* 1 m up */
  setpoint.position[2] = -1.0f;
  quadsmc_update_f(&controller, &state, &setpoint, 0.002f, &out);
  printf("hover thrust %.4f N (m g = %.4f N), status %lu\n", (double)out.thrust, (double)(vehicle.mass * vehicle.gravity),
         (unsigned long)out.status);
  return out.status == 0 && out.thrust > 0.9f * vehicle.mass * vehicle.gravity ? 0 : 1;
}
