// The Crazyflie app's conversion (examples/crazyflie/src/crazyflie_to_quadsmc.h), without the
// firmware: known attitudes, rates and setpoints in the firmware's units and conventions in,
// quadsmc's out.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "crazyflie_to_quadsmc.h"
#include <quadsmc/quadsmc.hpp>

namespace {

constexpr float kDeg = 3.14159265358979f / 180.0f;

// The firmware's attitudeQuaternion (x, y, z, w) of a ZYX attitude, built with Eigen.
void quaternion_xyzw(float yaw, float pitch, float roll, float out[4]) {
  const Eigen::Quaternionf q = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) *
                               Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY()) *
                               Eigen::AngleAxisf(roll, Eigen::Vector3f::UnitX());
  out[0] = q.x();
  out[1] = q.y();
  out[2] = q.z();
  out[3] = q.w();
}

quadsmc_state_f state_at(float yaw, float pitch, float roll, const float gyro_deg[3] = nullptr) {
  const float position[3] = {0.5f, -0.25f, 1.0f}, velocity[3] = {0.1f, 0.2f, -0.3f}, zero[3] = {0, 0, 0};
  float q[4];
  quaternion_xyzw(yaw, pitch, roll, q);
  quadsmc_state_f s;
  cf_state_to_quadsmc(position, velocity, q, gyro_deg ? gyro_deg : zero, &s);
  return s;
}

cf_setpoint_view hover_view() {
  cf_setpoint_view v{};
  v.position[2] = 1.0f;
  v.mode_x = v.mode_y = v.mode_z = CF_MODE_ABS;
  v.mode_yaw = CF_MODE_ABS;
  return v;
}

}  // namespace

TEST_CASE("A Crazyflie attitude reads as the same ZYX angles through the quaternion and the legacy attitude",
          "[crazyflie]") {
  const float yaw = 30 * kDeg, pitch = 20 * kDeg, roll = -10 * kDeg;  // pitch > 0: nose down in FLU
  const quadsmc_state_f s = state_at(yaw, pitch, roll);
  quadsmc::EstimatorState<float> e;
  e.q_WB = {s.quaternion[0], s.quaternion[1], s.quaternion[2], s.quaternion[3]};
  const quadsmc::ConvertedState<float> c = quadsmc::from_estimator(e, quadsmc::FrameConvention::enu_flu);
  CHECK(c.state[quadsmc::StateIndex::psi] == Approx(yaw).margin(1e-6));
  CHECK(c.state[quadsmc::StateIndex::theta] == Approx(pitch).margin(1e-6));
  CHECK(c.state[quadsmc::StateIndex::phi] == Approx(roll).margin(1e-6));
  // the firmware's state_t.attitude of that attitude: degrees, legacy pitch inverted (nose down < 0)
  float euler[3];
  cf_legacy_attitude_to_euler(-10.0f, -20.0f, 30.0f, euler);
  CHECK(euler[0] == Approx(yaw).margin(1e-6));
  CHECK(euler[1] == Approx(pitch).margin(1e-6));
  CHECK(euler[2] == Approx(roll).margin(1e-6));
  CHECK(cf_yaw_of_quaternion(s.quaternion) == Approx(yaw).margin(1e-6));
}

TEST_CASE("The Crazyflie state's fields, order and units reach quadsmc", "[crazyflie]") {
  const float gyro[3] = {90.0f, -45.0f, 180.0f};  // deg/s
  const quadsmc_state_f s = state_at(0, 0, 0, gyro);
  CHECK(s.position[0] == Approx(0.5f).margin(0));
  CHECK(s.velocity[2] == Approx(-0.3f).margin(0));
  CHECK(s.quaternion[0] == Approx(1.0f));  // w first
  CHECK(s.body_rate[0] == Approx(0.5f * 3.14159265f));
  CHECK(s.body_rate[1] == Approx(-0.25f * 3.14159265f));
  CHECK(s.body_rate[2] == Approx(3.14159265f));
  CHECK(s.rotor_speed_valid == 0);
}

TEST_CASE("Crazyflie setpoints become quadsmc's by their modes", "[crazyflie]") {
  const quadsmc_state_f s = state_at(90 * kDeg, 0, 0);  // facing world +y
  cf_setpoint_memory memory{};
  quadsmc_setpoint_f out{};

  SECTION("z disabled with no thrust (the firmware's null setpoint): motors off") {
    cf_setpoint_view v = hover_view();
    v.mode_z = CF_MODE_DISABLE;
    CHECK(cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out) == CF_SETPOINT_OFF);
    CHECK(memory.flying == 0);
  }
  SECTION("absolute position, velocity, acceleration and yaw in degrees") {
    cf_setpoint_view v = hover_view();
    v.position[0] = 1.5f;
    v.velocity[1] = 0.4f;
    v.acceleration[0] = -0.7f;
    v.yaw_deg = 45.0f;
    REQUIRE(cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out) == CF_SETPOINT_FLY);
    CHECK(out.position[0] == Approx(1.5f).margin(0));
    CHECK(out.position[2] == Approx(1.0f).margin(0));
    CHECK(out.velocity[1] == Approx(0.4f).margin(0));
    CHECK(out.acceleration[0] == Approx(-0.7f).margin(0));
    CHECK(out.yaw == Approx(45 * kDeg));
    CHECK(out.yaw_rate == Approx(0.0f).margin(0));
  }
  SECTION("velocity mode: position integrated from take-off, body velocity turned by the yaw") {
    cf_setpoint_view v = hover_view();
    v.mode_x = v.mode_y = CF_MODE_VELOCITY;
    v.velocity[0] = 1.0f;  // forward in the body's yaw frame: world +y
    v.velocity_body = 1;
    for (int k = 0; k < 500; ++k) REQUIRE(cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out) == CF_SETPOINT_FLY);
    CHECK(out.velocity[0] == Approx(0.0f).margin(1e-6));
    CHECK(out.velocity[1] == Approx(1.0f));
    CHECK(out.position[0] == Approx(0.5f).margin(1e-5));            // held where it took off
    CHECK(out.position[1] == Approx(-0.25f + 1.0f).epsilon(1e-5));  // 1 s at 1 m/s
    CHECK(out.position[2] == Approx(1.0f).margin(0));
  }
  SECTION("yaw rate mode: yaw integrated from the held yaw, rate in rad/s") {
    cf_setpoint_view v = hover_view();
    v.mode_yaw = CF_MODE_VELOCITY;
    v.yaw_rate_deg = 90.0f;
    for (int k = 0; k < 250; ++k) cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out);  // 0.5 s
    CHECK(out.yaw_rate == Approx(90 * kDeg));
    CHECK(out.yaw == Approx(135 * kDeg).epsilon(1e-4));
    for (int k = 0; k < 1000; ++k) cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out);  // 2 s more: 315 deg
    CHECK(out.yaw == Approx(-45 * kDeg).margin(1e-3));                                     // kept in (-pi, pi]
  }
  SECTION("quaternion yaw mode") {
    cf_setpoint_view v = hover_view();
    v.mode_yaw = CF_MODE_DISABLE;
    v.mode_quat = CF_MODE_ABS;
    quaternion_xyzw(-60 * kDeg, 0, 0, v.quaternion_xyzw);
    cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out);
    CHECK(out.yaw == Approx(-60 * kDeg).margin(1e-6));
  }
  SECTION("x disabled holds the take-off position") {
    cf_setpoint_view v = hover_view();
    v.mode_x = CF_MODE_DISABLE;
    v.position[0] = 9.0f;
    cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &out);
    CHECK(out.position[0] == Approx(0.5f).margin(0));
  }
}

TEST_CASE("The Crazyflie app's path hovers the Crazyflie preset: thrust m g, no torque", "[crazyflie]") {
  quadsmc_vehicle_f vehicle;
  quadsmc_config_f config;
  static quadsmc_controller_f controller;
  REQUIRE(quadsmc_vehicle_preset_f(&vehicle, QUADSMC_PRESET_CRAZYFLIE) == QUADSMC_OK);
  REQUIRE(quadsmc_config_preset_f(&config, QUADSMC_PRESET_CRAZYFLIE, 500.0f) == QUADSMC_OK);
  REQUIRE(quadsmc_init_f(&controller, &vehicle, &config, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK);
  quadsmc_state_f s = state_at(0, 0, 0);
  s.velocity[0] = s.velocity[1] = s.velocity[2] = 0;
  cf_setpoint_memory memory{};
  cf_setpoint_view v = hover_view();
  v.position[0] = 0.5f;
  v.position[1] = -0.25f;
  quadsmc_setpoint_f sp{};
  REQUIRE(cf_setpoint_to_quadsmc(&v, &s, 0.002f, &memory, &sp) == CF_SETPOINT_FLY);
  quadsmc_output_f out;
  quadsmc_update_f(&controller, &s, &sp, 0.002f, &out);
  CHECK(out.status == 0u);
  CHECK(out.thrust == Approx(vehicle.mass * vehicle.gravity).epsilon(1e-5));
  for (int i = 0; i < 3; ++i) CHECK(std::abs(out.torque[i]) < 1e-9f);
}
