// The firmware example's interface to its controller translation unit: plain C structs, so
// the flight software around it needs nothing of quadsmc's headers.
#pragma once

#include <cstdint>

extern "C" {

struct FwInput {
  float state[12];         // eq. (22): x, xdot, y, ydot, z, zdot, psi, psidot, theta, thetadot, phi, phidot
  float position[3];       // setpoint (m)
  float velocity[3];       // (m/s)
  float acceleration[3];   // (m/s^2)
  float yaw, yaw_rate, yaw_accel;
  float dt;                // since the last update (s)
  float rotor_speed[4];    // measured (rad/s)
};

struct FwOutput {
  float thrust;            // N
  float torque[3];         // N m
  float rotor_speed[4];    // rad/s
  float voltage[4];        // V
  std::uint32_t status;    // quadsmc::ControlStatus bits
};

/// 0 when the paper preset and gains are valid (always, unless the headers change).
int fw_controller_init(void);
void fw_controller_update(const FwInput* in, FwOutput* out);
/// Markers of the instruction count: empty functions called just before and after the
/// controller's update (the host counts the instructions executed between them).
void fw_update_begin(void);
void fw_update_end(void);
}

constexpr int kFwInputWords = 12 + 3 + 3 + 3 + 3 + 1 + 4;
constexpr int kFwOutputWords = 1 + 3 + 4 + 4 + 1;
