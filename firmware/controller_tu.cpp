// The flight software's side of the example: it uses quadsmc through the C API only
// (include/quadsmc/c/quadsmc.h; src/c_api/quadsmc_c.cpp is the only quadsmc code in the image),
// float, one update per tick. The controller it flies is chosen when it is built
// (-DFW_CONTROLLER): the sliding-mode controller with the paper's vehicle and gains, or with
// QUADSMC_FW_SUPER_TWISTING, QUADSMC_FW_GEOMETRIC or QUADSMC_FW_PID the Crazyflie with the
// super-twisting law's, the geometric controller's or the PID's gains designed for 500 Hz.
#include <cstring>

#include <quadsmc/c/quadsmc.h>

#include "fw_io.hpp"

namespace {
// The flight loop's state lives in static storage, as in a firmware task: the stack holds
// only what one update needs.
quadsmc_controller_f g_controller;
quadsmc_state_f g_state;
quadsmc_setpoint_f g_setpoint;
quadsmc_output_f g_output;
}  // namespace

extern "C" int fw_controller_init(void) {
  quadsmc_vehicle_f vehicle;
#if defined(QUADSMC_FW_GEOMETRIC)
  quadsmc_geometric_config_f config;
  if (quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE) != QUADSMC_OK) return 1;
  if (quadsmc_geometric_config_design_f(&config, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, nullptr) != QUADSMC_OK) return 1;
  return quadsmc_init_geometric_f(&g_controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK ? 0
                                                                                                                  : 1;
#elif defined(QUADSMC_FW_SUPER_TWISTING)
  quadsmc_config_f config;
  if (quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE) != QUADSMC_OK) return 1;
  if (quadsmc_config_design_law_f(&config, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, QUADSMC_ALGORITHM_SUPER_TWISTING,
                                  nullptr) != QUADSMC_OK)
    return 1;
  return quadsmc_init_f(&g_controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK ? 0 : 1;
#elif defined(QUADSMC_FW_PID)
  quadsmc_pid_config_f config;
  if (quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE) != QUADSMC_OK) return 1;
  if (quadsmc_pid_config_design_f(&config, &vehicle, 500.0f, 0.5f, 0.3f, 2.0f, nullptr) != QUADSMC_OK) return 1;
  return quadsmc_init_pid_f(&g_controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK ? 0 : 1;
#else
  quadsmc_config_f config;
  if (quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_PAPER) != QUADSMC_OK) return 1;
  if (quadsmc_config_preset_f(&config, QUADSMC_PRESET_PAPER, 1000.0f) != QUADSMC_OK) return 1;
  return quadsmc_init_f(&g_controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK ? 0 : 1;
#endif
}

extern "C" void fw_controller_update(const FwInput* in, FwOutput* out) {
  std::memcpy(g_state.position, in->position, sizeof in->position);
  std::memcpy(g_state.velocity, in->velocity, sizeof in->velocity);
  std::memcpy(g_state.quaternion, in->quaternion, sizeof in->quaternion);
  std::memcpy(g_state.body_rate, in->body_rate, sizeof in->body_rate);
  std::memcpy(g_state.rotor_speed, in->rotor_speed, sizeof in->rotor_speed);
  g_state.rotor_speed_valid = 1;
  std::memcpy(g_setpoint.position, in->sp_position, sizeof in->sp_position);
  std::memcpy(g_setpoint.velocity, in->sp_velocity, sizeof in->sp_velocity);
  std::memcpy(g_setpoint.acceleration, in->sp_acceleration, sizeof in->sp_acceleration);
  g_setpoint.yaw = in->yaw;
  g_setpoint.yaw_rate = in->yaw_rate;
  g_setpoint.yaw_accel = in->yaw_accel;
  fw_update_begin();
  quadsmc_update_f(&g_controller, &g_state, &g_setpoint, in->dt, &g_output);
  fw_update_end();
  out->thrust = g_output.thrust;
  std::memcpy(out->torque, g_output.torque, sizeof out->torque);
  std::memcpy(out->rotor_speed, g_output.rotor_speed, sizeof out->rotor_speed);
  std::memcpy(out->voltage, g_output.voltage, sizeof out->voltage);
  out->status = g_output.status;
}
