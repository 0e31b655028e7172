// The only quadsmc code in the image: the paper's float controller, one update per tick.
// Firmware-facing headers only (no simulator, no iostream).
#include <cstring>
#include <new>

#include <quadsmc/firmware.hpp>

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
  // fixed-size Eigen vectors are contiguous floats: block copies
  std::memcpy(g_state.data(), in->state, sizeof in->state);
  std::memcpy(g_setpoint.position.data(), in->position, sizeof in->position);
  std::memcpy(g_setpoint.velocity.data(), in->velocity, sizeof in->velocity);
  std::memcpy(g_setpoint.acceleration.data(), in->acceleration, sizeof in->acceleration);
  g_setpoint.yaw = in->yaw;
  g_setpoint.yaw_rate = in->yaw_rate;
  g_setpoint.yaw_accel = in->yaw_accel;
  std::memcpy(g_measured.data(), in->rotor_speed, sizeof in->rotor_speed);
  fw_update_begin();
  g_controller->update(g_output, g_state, g_setpoint, in->dt, &g_measured);
  fw_update_end();
  const quadsmc::ControlOutput<float>& o = g_output;
  out->thrust = o.thrust;
  std::memcpy(out->torque, o.torque.data(), sizeof out->torque);
  std::memcpy(out->rotor_speed, o.rotor_speed.data(), sizeof out->rotor_speed);
  std::memcpy(out->voltage, o.voltage.data(), sizeof out->voltage);
  out->status = o.status;
}
