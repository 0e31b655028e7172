// The X layouts against the mixers of the flight stacks they are named after, written out as
// numbers: crazyflie-firmware's force-torque power distribution
// (src/modules/src/power_distribution_quadrotor.c, powerDistributionForceTorque), PX4's
// control-allocation geometry of its "Quadrotor x" (CA_ROTORn_PX, _PY, _KM in FRD) and
// Betaflight's mixerQuadX table (src/main/flight/mixer.c). docs/frames.md states the same.
#include <catch2/catch.hpp>

#include "quadsmc/quadsmc.hpp"

using namespace quadsmc;

namespace {

RotorGeometry<double> geometry(AirframeLayout layout, double arm, double kf, double kd) {
  Airframe<double> a;
  a.layout = layout;
  RotorParams<double> rotor = presets::literature_rotor<double>();
  rotor.thrust_coeff = kf;
  rotor.drag_coeff = kd;
  return RotorGeometry<double>::from(a, arm, rotor);
}

// |a - b| within a few ulp of the matrix' scale.
void require_equal(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      INFO("row " << r << ", column " << c << ": " << a(r, c) << " against " << b(r, c));
      REQUIRE(std::fabs(a(r, c) - b(r, c)) <= 1e-12 * (1.0 + std::fabs(b(r, c))));
    }
  }
}

}  // namespace

TEST_CASE("The X layout's rotor forces are crazyflie-firmware's, motor by motor, sign by sign", "[airframe]") {
  // The firmware: arm = 0.707106781 ARM_LENGTH, and per motor
  //   m1 = T/4 - tx/(4 arm) - ty/(4 arm) - tz/(4 c)
  //   m2 = T/4 - tx/(4 arm) + ty/(4 arm) + tz/(4 c)
  //   m3 = T/4 + tx/(4 arm) + ty/(4 arm) - tz/(4 c)
  //   m4 = T/4 + tx/(4 arm) - ty/(4 arm) + tz/(4 c)
  // with c = THRUST2TORQUE, the drag torque per newton of thrust.
  const VehicleParams<double> cf = presets::crazyflie<double>();
  const double arm = 0.707106781 * cf.arm_length;
  const double c = cf.rotor.drag_coeff / cf.rotor.thrust_coeff;
  const double signs[4][3] = {{-1, -1, -1}, {-1, +1, +1}, {+1, +1, -1}, {+1, -1, +1}};
  Eigen::Matrix4d firmware;
  for (int m = 0; m < 4; ++m) {
    firmware.row(m) << 0.25, signs[m][0] * 0.25 / arm, signs[m][1] * 0.25 / arm, signs[m][2] * 0.25 / c;
  }
  const RotorGeometry<double> g = RotorGeometry<double>::from(cf.airframe, cf.arm_length, cf.rotor);
  REQUIRE(cf.airframe.layout == AirframeLayout::x);
  const Eigen::Matrix4d inverse = allocation_matrix(g).inverse();
  // the firmware's 0.707106781 is cos(45 deg) to 9 digits
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) {
      INFO("motor " << r + 1 << ", input " << col);
      REQUIRE(inverse(r, col) == Approx(firmware(r, col)).epsilon(1e-8));
    }
  }
  // M1 and M3 turn counter-clockwise seen from above: a positive yaw torque needs less of them
  CHECK(exactly(g.spin[0], 1.0));
  CHECK(exactly(g.spin[1], -1.0));
  CHECK(exactly(g.spin[2], 1.0));
  CHECK(exactly(g.spin[3], -1.0));
}

TEST_CASE("The PX4 quad X layout is PX4's control-allocation geometry, converted from FRD", "[airframe]") {
  // PX4's "Quadrotor x": rotor n at (CA_ROTORn_PX, CA_ROTORn_PY) in FRD with moment ratio
  // CA_ROTORn_KM (> 0: counter-clockwise seen from above). Thrust T_n along -z_FRD gives
  // r x F = (-PY T, PX T, 0) and the drag moment KM T about z_FRD. In FLU (y and z negated):
  // tau_x = -PY T, tau_y = -PX T, tau_z = -KM T.
  const double d = 0.15, km = 0.05;
  const double px[4] = {d, -d, d, -d}, py[4] = {d, -d, -d, d}, kms[4] = {km, km, -km, -km};
  Eigen::Matrix4d px4;
  for (int n = 0; n < 4; ++n) px4.col(n) << 1.0, -py[n], -px[n], -kms[n];
  const RotorGeometry<double> g = geometry(AirframeLayout::px4_quad_x, d * std::sqrt(2.0), 1e-5, km * 1e-5);
  require_equal(allocation_matrix(g), px4);
}

TEST_CASE("The Betaflight quad X layout is Betaflight's mixerQuadX, props in", "[airframe]") {
  // mixerQuadX, columns throttle, roll, pitch, yaw, motors 1 to 4 (REAR_R, FRONT_R, REAR_L,
  // FRONT_L); yaw -1 for a clockwise propeller. A positive roll (right wing down) is +tau_x in
  // FLU, a positive pitch (nose down) +tau_y, a positive yaw (nose right) -tau_z.
  const double mix[4][4] = {{1, -1, 1, -1}, {1, -1, -1, 1}, {1, 1, 1, 1}, {1, 1, -1, -1}};
  const double d = 0.1, ratio = 0.02;
  const RotorGeometry<double> g = geometry(AirframeLayout::betaflight_quad_x, d * std::sqrt(2.0), 1e-5, ratio * 1e-5);
  const Eigen::Matrix4d inverse = allocation_matrix(g).inverse();
  Eigen::Matrix4d betaflight;
  for (int m = 0; m < 4; ++m) {
    betaflight.row(m) << 0.25 * mix[m][0], 0.25 * mix[m][1] / d, 0.25 * mix[m][2] / d, -0.25 * mix[m][3] / ratio;
  }
  require_equal(inverse, betaflight);
}

TEST_CASE("Every X layout is the same vehicle: the same wrench from the same corner forces", "[airframe]") {
  // corner forces front right, back right, back left, front left
  const double corner[4] = {0.11, 0.07, 0.13, 0.05};
  const int crazyflie[4] = {0, 1, 2, 3}, px4[4] = {0, 2, 3, 1}, betaflight[4] = {1, 0, 2, 3};  // corner of rotor i
  const struct {
    AirframeLayout layout;
    const int* corner_of;
  } layouts[] = {{AirframeLayout::x, crazyflie},
                 {AirframeLayout::px4_quad_x, px4},
                 {AirframeLayout::betaflight_quad_x, betaflight}};
  Eigen::Vector4d wrench[3];
  for (int k = 0; k < 3; ++k) {
    const RotorGeometry<double> g = geometry(layouts[k].layout, 0.2, 1e-5, 2e-7);
    Eigen::Vector4d f;
    for (int i = 0; i < 4; ++i) f[i] = corner[layouts[k].corner_of[i]];
    wrench[k] = allocation_matrix(g) * f;
  }
  for (int k = 1; k < 3; ++k) {
    for (int r = 0; r < 4; ++r) REQUIRE(wrench[k][r] == Approx(wrench[0][r]).epsilon(1e-14).margin(1e-17));
  }
  CHECK(std::fabs(wrench[0][3]) > 1e-9);  // the corners' forces differ, so the yaw torque is not trivially zero
}

TEST_CASE("An airframe layout beyond the named ones is refused", "[airframe]") {
  VehicleParams<double> v = presets::crazyflie<double>();
  v.airframe.layout = static_cast<AirframeLayout>(airframe_layout_count);
  const char* e = validate(v);
  REQUIRE(e != nullptr);
  CHECK(std::string(e).find("airframe.layout") != std::string::npos);
}

TEST_CASE("The output invariants' torque bounds are what the layout's rotors can give: sqrt(2) l F_max on X",
          "[airframe][invariants]") {
  for (const bool x_layout : {false, true}) {
    const VehicleParams<double> v = x_layout ? presets::crazyflie<double>() : presets::paper<double>();
    const double force_max = max_rotor_force(v.rotor), l = v.arm_length;
    const OutputBounds<double> bounds = OutputBounds<double>::from(v, SmcLimits<double>{});
    const double roll_pitch = x_layout ? std::sqrt(2.0) * l * force_max : l * force_max;
    INFO((x_layout ? "X" : "plus") << " layout");
    CHECK(bounds.thrust_max == Approx(4 * force_max).epsilon(1e-14));
    CHECK(bounds.torque_max[0] == Approx(roll_pitch).epsilon(1e-12));
    CHECK(bounds.torque_max[1] == Approx(roll_pitch).epsilon(1e-12));
    CHECK(bounds.torque_max[2] == Approx(2 * v.rotor.drag_coeff / v.rotor.thrust_coeff * force_max).epsilon(1e-12));
    // the mixer at full roll and half thrust reaches the bound, and the output keeps the invariant
    const MixerConstants<double> c = MixerConstants<double>::from(v);
    const MixerOutput<double> full = mix(c, 2 * force_max, Vector3<double>(10 * roll_pitch, 0, 0));
    ControlOutput<double> out;
    out.thrust = full.wrench.thrust;
    out.torque = full.wrench.torque;
    out.rotor_speed = full.rotor_speed;
    CHECK(out.torque[0] == Approx(roll_pitch).epsilon(1e-9));
    CHECK(bounds.violations(out) == 0u);
    // and a torque beyond what the rotors give is flagged
    out.torque[0] = roll_pitch * 1.001;
    CHECK(bounds.violations(out) == std::uint32_t(invariant_torque));
  }
}
