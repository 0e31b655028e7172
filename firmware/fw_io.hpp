// The firmware example's interface to its controller translation unit: plain C structs, so
// the flight software around it needs nothing of quadsmc's headers.
#pragma once

#include <cstdint>

extern "C" {

struct FwInput {
  float position[3];       // estimator state, ENU world (m)
  float velocity[3];       // (m/s)
  float quaternion[4];     // w, x, y, z: FLU body to ENU world
  float body_rate[3];      // FLU body (rad/s)
  float rotor_speed[4];    // measured (rad/s)
  float sp_position[3];    // setpoint (m)
  float sp_velocity[3];    // (m/s)
  float sp_acceleration[3];  // (m/s^2)
  float yaw, yaw_rate, yaw_accel;
  float dt;                // since the last update (s)
};

struct FwOutput {
  float thrust;            // N
  float torque[3];         // N m
  float rotor_speed[4];    // rad/s
  float voltage[4];        // V
  std::uint32_t status;    // QUADSMC_STATUS_* bits
};

/// 0 when the paper preset and gains are valid (always, unless the headers change).
int fw_controller_init(void);
void fw_controller_update(const FwInput* in, FwOutput* out);
/// Markers of the instruction count: empty functions called just before and after the C API's
/// update (fw_update_*), and inside it just around the C++ controller's (quadsmc_c_profile_*).
void fw_update_begin(void);
void fw_update_end(void);
void quadsmc_c_profile_begin(void);
void quadsmc_c_profile_end(void);
}

constexpr int kFwInputWords = 3 + 3 + 4 + 3 + 4 + 3 + 3 + 3 + 3 + 1;
constexpr int kFwOutputWords = 1 + 3 + 4 + 4 + 1;
