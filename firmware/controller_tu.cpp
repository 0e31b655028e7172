// The only quadsmc code in the image: the paper's float controller, one update per tick.
// Firmware-facing headers only (no simulator, no iostream).
#include <new>

#include <quadsmc/controller.hpp>

#include "fw_io.hpp"

namespace {
using Controller = quadsmc::SlidingModeController<float>;
alignas(Controller) unsigned char g_storage[sizeof(Controller)];  // no heap: static storage
Controller* g_controller = nullptr;
// The flight loop's state lives in static storage, as in a firmware task: the stack holds
// only what one update needs.
quadsmc::BodyState<float> g_state;
quadsmc::Setpoint<float> g_setpoint;
quadsmc::Vector4<float> g_measured;
quadsmc::ControlOutput<float> g_output;
}  // namespace

extern "C" int fw_controller_init(void) {
  const quadsmc::VehicleParams<float> vehicle = quadsmc::presets::paper<float>();
  g_controller = ::new (static_cast<void*>(g_storage)) Controller(vehicle, quadsmc::presets::paper_config<float>());
  return g_controller->config_error() == nullptr ? 0 : 1;
}

extern "C" void fw_controller_update(const FwInput* in, FwOutput* out) {
  for (int i = 0; i < 12; ++i) g_state[i] = in->state[i];
  for (int i = 0; i < 3; ++i) {
    g_setpoint.position[i] = in->position[i];
    g_setpoint.velocity[i] = in->velocity[i];
    g_setpoint.acceleration[i] = in->acceleration[i];
  }
  g_setpoint.yaw = in->yaw;
  g_setpoint.yaw_rate = in->yaw_rate;
  g_setpoint.yaw_accel = in->yaw_accel;
  for (int i = 0; i < 4; ++i) g_measured[i] = in->rotor_speed[i];
  g_controller->update(g_output, g_state, g_setpoint, in->dt, &g_measured);
  const quadsmc::ControlOutput<float>& o = g_output;
  out->thrust = o.thrust;
  for (int i = 0; i < 3; ++i) out->torque[i] = o.torque[i];
  for (int i = 0; i < 4; ++i) {
    out->rotor_speed[i] = o.rotor_speed[i];
    out->voltage[i] = o.voltage[i];
  }
  out->status = o.status;
}
