// The Crazyflie app in the loop on the host: quadsmc_app.c, the code the firmware runs at each
// tick and parameter apply, flies quadsmc's rigid-body Crazyflie (first-order motors) through
// crazyflie-firmware's force-torque power distribution (its per-motor formulas, as written out
// in test_airframe_layout.cpp, with each motor's force capped to [0, kf w_max^2]). The
// stabilizer runs at 1 kHz, the controller at 500 Hz. Setpoints and parameter writes arrive as
// the firmware's commander and parameter task deliver them.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <string>
#include <limits>

#include <quadsmc/quadsmc.hpp>

#include "quadsmc_app.h"

namespace {

using namespace quadsmc;

constexpr double kPhysicsDt = 0.001;  // the stabilizer's tick (RATE_MAIN_LOOP)
constexpr float kControlDt = 0.002f;  // ATTITUDE_RATE
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The firmware's setpoint of a position hold (its high-level commander's form): x, y, z and yaw abs.
cf_setpoint_view position_setpoint(float x, float y, float z, float yaw_deg = 0.0f) {
  cf_setpoint_view v{};
  v.position[0] = x;
  v.position[1] = y;
  v.position[2] = z;
  v.yaw_deg = yaw_deg;
  v.mode_x = v.mode_y = v.mode_z = v.mode_yaw = CF_MODE_ABS;
  return v;
}

// cflib's MotionCommander / the generic commander's hover packet: body velocity, z abs, yaw rate.
cf_setpoint_view hover_setpoint(float vx_body, float vy_body, float z, float yaw_rate_deg) {
  cf_setpoint_view v{};
  v.velocity[0] = vx_body;
  v.velocity[1] = vy_body;
  v.position[2] = z;
  v.yaw_rate_deg = yaw_rate_deg;
  v.velocity_body = 1;
  v.mode_x = v.mode_y = CF_MODE_VELOCITY;
  v.mode_z = CF_MODE_ABS;
  v.mode_yaw = CF_MODE_VELOCITY;
  return v;
}

struct Harness {
  VehicleParams<double> vehicle = presets::crazyflie<double>();
  Plant<double> plant;
  PlantState<double> x;
  ActuatorCommand<double> command;
  cf_quadsmc_app& app;
  cf_wrench wrench{};
  long tick = 0;
  unsigned new_refusals = 0;  // CF_REFUSED_* bits cf_app_step reported as new, since the last look

  static PlantConfig<double> plant_config(double mass_scale) {
    PlantConfig<double> c;
    c.vehicle = presets::crazyflie<double>();
    c.vehicle.mass *= mass_scale;
    c.model = PlantModel::rigid_body;
    c.rotors = RotorModel::first_order;
    return c;
  }

  Harness(cf_quadsmc_app& storage, double mass_scale = 1.0, Vector3<double> start = {0.0, 0.0, 1.0})
      : plant(plant_config(mass_scale)), x(hover_state(vehicle, start)), app(storage) {
    const char* message = nullptr;
    REQUIRE(cf_app_init(&app, 500.0f, &message) == QUADSMC_OK);
  }

  Vector3<double> position_W() const { return position(x); }
  double yaw() const { return x[StateIndex::psi]; }

  // crazyflie-firmware's powerDistributionForceTorque, then each motor's force as a speed command
  void distribute(const cf_wrench& w) {
    const double arm = 0.707106781 * vehicle.arm_length;
    const double c = vehicle.rotor.drag_coeff / vehicle.rotor.thrust_coeff;
    const double signs[4][3] = {{-1, -1, -1}, {-1, +1, +1}, {+1, +1, -1}, {+1, -1, +1}};
    const double max_force = vehicle.rotor.thrust_coeff * vehicle.rotor.speed_max * vehicle.rotor.speed_max;
    for (int m = 0; m < 4; ++m) {
      double force = double(w.thrust_N) / 4.0 + signs[m][0] * double(w.torque_Nm[0]) / (4.0 * arm) +
                     signs[m][1] * double(w.torque_Nm[1]) / (4.0 * arm) +
                     signs[m][2] * double(w.torque_Nm[2]) / (4.0 * c);
      force = std::min(std::max(force, 0.0), max_force);
      command.rotor_speed[m] = std::sqrt(force / vehicle.rotor.thrust_coeff);
    }
  }

  // One stabilizer tick: the controller at every second one, then 1 ms of physics.
  void step(const cf_setpoint_view& setpoint) {
    if (tick % 2 == 0) {
      const EstimatorState<double> e =
          to_estimator(BodyState<double>(x.head<StateIndex::body_size>()), FrameConvention::enu_flu);
      const float p[3] = {float(e.position_W[0]), float(e.position_W[1]), float(e.position_W[2])};
      const float v[3] = {float(e.velocity_W[0]), float(e.velocity_W[1]), float(e.velocity_W[2])};
      const float q[4] = {float(e.q_WB.x), float(e.q_WB.y), float(e.q_WB.z), float(e.q_WB.w)};
      const double to_deg = 180.0 / 3.14159265358979323846;
      const float gyro[3] = {float(e.rate_B[0] * to_deg), float(e.rate_B[1] * to_deg), float(e.rate_B[2] * to_deg)};
      new_refusals |= cf_app_step(&app, &setpoint, p, v, q, gyro, kControlDt, &wrench);
      distribute(wrench);
    }
    x = project_plant_state(rk4_step([&](double, const PlantState<double>& s) { return plant.derivative(s, command); },
                                     0.0, x, kPhysicsDt));
    ++tick;
  }

  // Flies `seconds` of one setpoint; the largest distance from `target` met (m).
  double fly(const cf_setpoint_view& setpoint, double seconds, const Vector3<double>& target) {
    double worst = 0.0;
    const long ticks = std::lround(seconds / kPhysicsDt);
    for (long k = 0; k < ticks; ++k) {
      step(setpoint);
      worst = std::max(worst, (position_W() - target).norm());
    }
    return worst;
  }
};

// Bit for bit (the same float, NaN never equal to itself aside).
bool same(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool wrench_finite(const cf_wrench& w) {
  return std::isfinite(w.thrust_N) && std::isfinite(w.torque_Nm[0]) && std::isfinite(w.torque_Nm[1]) &&
         std::isfinite(w.torque_Nm[2]);
}

cf_quadsmc_app storage_a, storage_b;  // static: the app's storage is what the firmware keeps static

}  // namespace

TEST_CASE("The app holds the Crazyflie's hover through the firmware's power distribution", "[crazyflie_app]") {
  Harness h(storage_a);
  const Vector3<double> target(0.0, 0.0, 1.0);
  h.fly(position_setpoint(0.0f, 0.0f, 1.0f), 2.0, target);
  CHECK(h.fly(position_setpoint(0.0f, 0.0f, 1.0f), 1.0, target) < 1e-4);
  CHECK(h.wrench.thrust_N == Approx(h.vehicle.mass * h.vehicle.gravity).epsilon(1e-3));
  CHECK(h.app.refused == 0u);
}

TEST_CASE("A refused parameter write leaves the vehicle flying on the configuration it had", "[crazyflie_app]") {
  Harness h(storage_a);
  const Vector3<double> target(0.0, 0.0, 1.0);
  const cf_setpoint_view hold = position_setpoint(0.0f, 0.0f, 1.0f);
  h.fly(hold, 2.0, target);
  const float bad_masses[] = {-1.0f, 0.0f, kNaN, std::numeric_limits<float>::infinity()};
  for (const float mass : bad_masses) {
    INFO("ctrlSmc.mass = " << mass);
    h.app.vehicle.mass = mass;
    const char* message = nullptr;
    CHECK(cf_app_apply(&h.app, &message) == QUADSMC_ERROR_VEHICLE);
    REQUIRE(message != nullptr);
    CHECK(std::string(message).find("mass") != std::string::npos);
    CHECK(h.app.apply_error == uint32_t(QUADSMC_ERROR_VEHICLE));
    CHECK(same(h.app.vehicle.mass, 0.027f));  // the parameter shows what flies
    double lowest_thrust = 1e9;
    for (int k = 0; k < 500; ++k) {
      h.step(hold);
      lowest_thrust = std::min(lowest_thrust, double(h.wrench.thrust_N));
    }
    CHECK(lowest_thrust > 0.5 * h.vehicle.mass * h.vehicle.gravity);
    CHECK((h.position_W() - target).norm() < 1e-3);
  }
  h.app.config.k[0] = -1.0f;  // a gain
  CHECK(cf_app_apply(&h.app, nullptr) == QUADSMC_ERROR_CONFIG);
  CHECK(same(h.app.config.k[0], h.app.flown_config.k[0]));
  CHECK(h.fly(hold, 1.0, target) < 1e-3);
}

TEST_CASE("A gain set applied in flight keeps what the controller has built up", "[crazyflie_app]") {
  // a vehicle 20 % heavier than the controller believes: the z integral carries the difference
  Harness a(storage_a, 1.2), b(storage_b, 1.2);
  const cf_setpoint_view hold = position_setpoint(0.0f, 0.0f, 1.0f);
  for (int k = 0; k < 4000; ++k) {
    a.step(hold);
    b.step(hold);
  }
  REQUIRE(cf_app_apply(&b.app, nullptr) == QUADSMC_OK);  // the same values: nothing may change
  for (int k = 0; k < 200; ++k) {
    a.step(hold);
    b.step(hold);
    REQUIRE(std::memcmp(&a.wrench, &b.wrench, sizeof a.wrench) == 0);
  }
  // a new gain and the mass corrected in flight: the thrust the integral holds is kept through
  // the change (bumpless), and the vehicle goes on closing its error instead of jumping
  const double error_before = (b.position_W() - Vector3<double>(0.0, 0.0, 1.0)).norm();
  const double thrust_before = double(b.wrench.thrust_N);
  b.app.config.lambda[0] *= 1.25f;
  b.app.vehicle.mass = 0.0324f;
  REQUIRE(cf_app_apply(&b.app, nullptr) == QUADSMC_OK);
  b.step(hold);
  CHECK(std::fabs(double(b.wrench.thrust_N) - thrust_before) < 0.002 * thrust_before);
  CHECK(b.fly(hold, 1.0, Vector3<double>(0.0, 0.0, 1.0)) < error_before + 2e-4);
  CHECK(same(b.app.flown_vehicle.mass, 0.0324f));
}

TEST_CASE("ctrlSmc.law switches to super-twisting in flight with its designed gains, bumpless", "[crazyflie_app]") {
  // 20 % heavier than the controller believes: the z integral holds the difference, then w does
  Harness h(storage_a, 1.2);
  const Vector3<double> target(0.0, 0.0, 1.0);
  const cf_setpoint_view hold = position_setpoint(0.0f, 0.0f, 1.0f);
  h.fly(hold, 8.0, target);
  // the gains designed for it are in the parameters already, for the same vehicle and rate
  quadsmc_config_f designed;
  REQUIRE(quadsmc_config_design_law_f(&designed, &h.app.vehicle, 500.0f, 0.5f, 0.3f, 2.0f,
                                      QUADSMC_ALGORITHM_SUPER_TWISTING, nullptr) == QUADSMC_OK);
  for (int c = 0; c < 6; ++c) {
    CHECK(same(h.app.config.twisting_root_gain[c], designed.twisting_root_gain[c]));
    CHECK(same(h.app.config.twisting_sign_gain[c], designed.twisting_sign_gain[c]));
  }
  REQUIRE(designed.twisting_sign_gain[Channel::z] > 0.0f);
  // law = 1 with the integral surfaces still on: refused, and the vehicle flies on
  h.app.config.algorithm = QUADSMC_ALGORITHM_SUPER_TWISTING;
  const char* message = nullptr;
  CHECK(cf_app_apply(&h.app, &message) == QUADSMC_ERROR_CONFIG);
  REQUIRE(message != nullptr);
  CHECK(std::string(message).find("gains.integral_gain") != std::string::npos);
  CHECK(h.app.config.algorithm == QUADSMC_ALGORITHM_FIRST_ORDER);  // the parameter shows what flies
  CHECK(h.fly(hold, 0.5, target) < 1e-3);
  // law = 1 with ki_* = 0: the weight the z integral held passes to w, no thrust step
  const double thrust_before = double(h.wrench.thrust_N);
  h.app.config.algorithm = QUADSMC_ALGORITHM_SUPER_TWISTING;
  for (int c = 0; c < 3; ++c) h.app.config.integral_gain[c] = 0.0f;
  REQUIRE(cf_app_apply(&h.app, &message) == QUADSMC_OK);
  h.step(hold);
  h.step(hold);
  INFO("thrust " << thrust_before << " N before the switch, " << h.wrench.thrust_N << " N after");
  CHECK(std::fabs(double(h.wrench.thrust_N) - thrust_before) < 0.002 * thrust_before);
  const double worst = h.fly(hold, 4.0, target);
  // the last second: w carries the weight (the thrust's mean), around it the cycle behind the
  // rotors' lag (docs/gain-design.md, "Super-twisting")
  double thrust_sum = 0, thrust_low = 1e9, thrust_high = 0;
  for (int k = 0; k < 1000; ++k) {
    h.step(hold);
    if (k % 2 == 0) {
      thrust_sum += double(h.wrench.thrust_N);
      thrust_low = std::min(thrust_low, double(h.wrench.thrust_N));
      thrust_high = std::max(thrust_high, double(h.wrench.thrust_N));
    }
    REQUIRE(wrench_finite(h.wrench));
  }
  const double weight = 1.2 * h.vehicle.mass * h.vehicle.gravity;
  INFO("super-twisting hover, 20 % heavy: within " << worst * 1e3 << " mm; thrust " << thrust_sum / 500 << " N mean, "
                                                   << thrust_low << " to " << thrust_high << " N; weight " << weight);
  CHECK(worst < 3e-3);
  CHECK((h.position_W() - target).norm() < 3e-3);
  CHECK(thrust_sum / 500 == Approx(weight).epsilon(1e-2));  // measured 0.47 % above (a part of a cycle)
  CHECK(thrust_high - thrust_low < 0.25 * weight);          // measured 0.042 N, 13 % of the weight
}

TEST_CASE("A NaN or infinite setpoint value is held over for that tick only", "[crazyflie_app]") {
  Harness h(storage_a);
  h.fly(hover_setpoint(0.0f, 0.0f, 1.0f, 0.0f), 2.0, Vector3<double>(0.0, 0.0, 1.0));
  SECTION("a NaN yaw rate in velocity mode, then a turn at 45 deg/s") {
    h.new_refusals = 0;
    cf_setpoint_view bad = hover_setpoint(0.0f, 0.0f, 1.0f, kNaN);
    h.step(bad);
    h.step(bad);  // one controller tick
    CHECK(h.new_refusals == CF_REFUSED_NONFINITE);
    CHECK(wrench_finite(h.wrench));
    const cf_setpoint_view turn = hover_setpoint(0.0f, 0.0f, 1.0f, 45.0f);
    h.step(turn);
    CHECK(h.app.refused == 0u);  // the next good setpoint is flown
    h.fly(turn, 2.0 - 0.001, Vector3<double>(0.0, 0.0, 1.0));
    CHECK(h.app.setpoint.yaw == Approx(90.0 * 3.14159265 / 180.0).margin(0.01));
    CHECK(h.yaw() == Approx(90.0 * 3.14159265 / 180.0).margin(0.05));
  }
  SECTION("every value a mode reads, NaN or infinite in turn") {
    for (int field = 0; field < 6; ++field) {
      for (const float bad_value : {kNaN, std::numeric_limits<float>::infinity()}) {
        INFO("field " << field << " = " << bad_value);
        cf_setpoint_view bad = position_setpoint(0.0f, 0.0f, 1.0f);
        if (field == 0) bad.position[0] = bad_value;
        if (field == 1) bad.position[2] = bad_value;
        if (field == 2) bad.velocity[1] = bad_value;
        if (field == 3) bad.acceleration[2] = bad_value;
        if (field == 4) bad.yaw_deg = bad_value;
        if (field == 5) {  // velocity mode: the integrated position
          bad = hover_setpoint(bad_value, 0.0f, 1.0f, 0.0f);
        }
        const quadsmc_setpoint_f before = h.app.setpoint;
        h.step(bad);
        h.step(bad);
        CHECK(h.app.refused == CF_REFUSED_NONFINITE);
        CHECK(std::memcmp(&before, &h.app.setpoint, sizeof before) == 0);
        CHECK(wrench_finite(h.wrench));
        CHECK(h.wrench.thrust_N > 0.0f);
      }
    }
    CHECK(h.fly(position_setpoint(0.0f, 0.0f, 1.0f), 1.0, Vector3<double>(0.0, 0.0, 1.0)) < 2e-3);
    CHECK(h.app.refused == 0u);
  }
}

TEST_CASE("Every setpoint mode is flown or refused with its reason, and in flight only the stop turns the motors off",
          "[crazyflie_app]") {
  quadsmc_state_f state{};
  state.quaternion[0] = 1.0f;
  state.position[2] = 1.0f;
  long combinations = 0;
  for (int code = 0; code < 4 * 4 * 4 * 4 * 4 * 4 * 4; ++code) {
    int mode[7], rest = code;  // x, y, z, roll, pitch, yaw, quat; 3 is no stab_mode_t
    for (int& m : mode) {
      m = rest % 4;
      rest /= 4;
    }
    for (const float thrust : {0.0f, 40000.0f}) {
      for (const int flying : {0, 1}) {
        cf_setpoint_view v = position_setpoint(0.5f, 0.5f, 1.5f, 30.0f);
        v.velocity[0] = 0.1f;
        v.thrust = thrust;
        v.mode_x = mode[0], v.mode_y = mode[1], v.mode_z = mode[2], v.mode_roll = mode[3], v.mode_pitch = mode[4],
        v.mode_yaw = mode[5], v.mode_quat = mode[6];
        v.quaternion_xyzw[3] = 1.0f;
        cf_setpoint_memory memory{};
        memory.flying = flying;
        memory.position[2] = 1.0f;
        quadsmc_setpoint_f out{};
        const int result = cf_setpoint_to_quadsmc(&v, &state, kControlDt, &memory, &out);
        const bool z_flown = mode[2] == CF_MODE_ABS || mode[2] == CF_MODE_VELOCITY;
        const bool xy_flown = (mode[0] == 1 || mode[0] == 2) && (mode[1] == 1 || mode[1] == 2);
        const bool stop = mode[2] == CF_MODE_DISABLE && thrust < 1.0f;
        INFO("modes x y z roll pitch yaw quat " << mode[0] << mode[1] << mode[2] << mode[3] << mode[4] << mode[5]
                                                << mode[6] << ", thrust " << thrust << ", flying " << flying);
        REQUIRE(result == ((stop || (!z_flown && !flying)) ? CF_SETPOINT_OFF : CF_SETPOINT_FLY));
        // what is refused, and why
        bool unknown = false;
        for (const int m : mode) unknown = unknown || m == 3;
        REQUIRE(((memory.refused & CF_REFUSED_MODE) != 0) == unknown);
        REQUIRE(((memory.refused & CF_REFUSED_ATTITUDE) != 0) ==
                (!xy_flown && (mode[3] == CF_MODE_ABS || mode[4] == CF_MODE_ABS || mode[6] == CF_MODE_ABS)));
        REQUIRE(((memory.refused & CF_REFUSED_ATTITUDE_RATE) != 0) ==
                (!xy_flown && (mode[3] == CF_MODE_VELOCITY || mode[4] == CF_MODE_VELOCITY)));
        REQUIRE(((memory.refused & CF_REFUSED_MANUAL_THRUST) != 0) == (mode[2] == CF_MODE_DISABLE && thrust > 1.0f));
        if (result == CF_SETPOINT_FLY) {
          // an axis not flown is held where it was
          if (mode[0] != CF_MODE_ABS && mode[0] != CF_MODE_VELOCITY) REQUIRE(same(out.position[0], memory.position[0]));
          if (!z_flown) REQUIRE(same(out.position[2], 1.0f));
          for (int i = 0; i < 3; ++i) REQUIRE(std::isfinite(out.position[i]));
        }
        ++combinations;
      }
    }
  }
  CHECK(combinations == 65536);
}

TEST_CASE("The firmware's setpoint sequences fly, refusals held and reported once", "[crazyflie_app]") {
  Harness h(storage_a);
  // the high-level commander's hold, then the MotionCommander forward at 0.3 m/s for 2 s
  CHECK(h.fly(position_setpoint(0.0f, 0.0f, 1.0f), 2.0, Vector3<double>(0.0, 0.0, 1.0)) < 1e-3);
  h.fly(hover_setpoint(0.3f, 0.0f, 1.0f, 0.0f), 2.0, Vector3<double>(0.0, 0.0, 1.0));
  h.fly(hover_setpoint(0.0f, 0.0f, 1.0f, 0.0f), 2.0, Vector3<double>(0.0, 0.0, 1.0));
  const Vector3<double> here = h.position_W();
  CHECK(here[0] == Approx(0.6).margin(0.02));
  CHECK(h.app.refused == 0u);
  h.new_refusals = 0;

  // the generic commander's zDistance packet: z abs, roll and pitch angles: x, y held
  cf_setpoint_view z_distance{};
  z_distance.position[2] = 1.0f;
  z_distance.mode_z = CF_MODE_ABS;
  z_distance.mode_roll = z_distance.mode_pitch = CF_MODE_ABS;
  z_distance.mode_yaw = CF_MODE_VELOCITY;
  z_distance.thrust = 0.0f;
  CHECK(h.fly(z_distance, 1.0, here) < 0.01);
  CHECK(h.new_refusals == CF_REFUSED_ATTITUDE);
  CHECK(h.app.refused_ticks == 500u);

  // a gamepad's manual attitude mode (z disabled, thrust, roll and pitch abs, yaw rate): hovered over
  h.new_refusals = 0;
  cf_setpoint_view manual = z_distance;
  manual.mode_z = CF_MODE_DISABLE;
  manual.thrust = 40000.0f;
  CHECK(h.fly(manual, 1.0, here) < 0.01);
  CHECK(h.new_refusals == CF_REFUSED_MANUAL_THRUST);  // ATTITUDE was already reported
  CHECK(h.app.refused == (CF_REFUSED_ATTITUDE | CF_REFUSED_MANUAL_THRUST));

  // attitude rates (the firmware's rate mode)
  h.new_refusals = 0;
  cf_setpoint_view rates = manual;
  rates.mode_roll = rates.mode_pitch = CF_MODE_VELOCITY;
  CHECK(h.fly(rates, 0.5, here) < 0.01);
  CHECK(h.new_refusals == CF_REFUSED_ATTITUDE_RATE);

  // the null setpoint (the firmware's stop): motors off
  h.step(cf_setpoint_view{});
  CHECK(same(h.wrench.thrust_N, 0.0f));
  CHECK(h.app.refused == 0u);
}
