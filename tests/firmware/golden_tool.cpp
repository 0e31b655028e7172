// Host side of the firmware check.
//   quadsmc_fw_golden generate DIR TICKS CONTROLLER   records TICKS consecutive controller updates
//       of a closed-loop circle (float controller, as in quad_sim --traj circle) into
//       DIR/golden_inputs.inc (what the firmware replays) and DIR/golden_expected.txt (host outputs)
//   quadsmc_fw_golden compare EXPECTED ACTUAL LIMIT CONTROLLER   compares the firmware's outputs
//       (LIMIT: of full scale)
// CONTROLLER is what firmware/controller_tu.cpp flies: sliding_mode (the paper's vehicle and
// gains, 1 kHz), super_twisting, geometric or pid (the Crazyflie and the law's or baseline's
// designed gains, 500 Hz).
//   quadsmc_fw_golden count TRACE BEGIN END UPDATE_BEGIN UPDATE_END TICKS   instructions per update from a QEMU exec trace
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <quadsmc/c/quadsmc.h>
#include <quadsmc/quadsmc.hpp>

#include "../../firmware/fw_io.hpp"

using namespace quadsmc;

namespace {

std::uint32_t bits_of(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}
float float_of(std::uint32_t b) {
  float v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

std::string output_line(int k, const ControlOutput<float>& o) {
  char buf[32];
  std::string line = "OUT " + std::to_string(k);
  const float values[] = {o.thrust,         o.torque[0],      o.torque[1],      o.torque[2],
                          o.rotor_speed[0], o.rotor_speed[1], o.rotor_speed[2], o.rotor_speed[3],
                          o.voltage[0],     o.voltage[1],     o.voltage[2],     o.voltage[3]};
  for (float v : values) {
    std::snprintf(buf, sizeof buf, " %08x", static_cast<unsigned>(bits_of(v)));
    line += buf;
  }
  return line + " " + std::to_string(o.status);
}

// Writes each update's inputs as the firmware's FwInput (exact hexadecimal float literals: the
// estimator's form of the state, as a flight stack has it) and the host's output through the same
// C API: the controller of the closed loop, seen by the firmware's replay.
struct RecordingController {
  using Scalar = float;
  quadsmc_controller_f& controller;
  std::ofstream& inputs;
  std::ofstream& expected;
  int updates = 0;

  void update(ControlOutput<float>& out, const BodyState<float>& state, const Setpoint<float>& sp, float dt,
              const Vector4<float>* rotor_speed) {
    const EstimatorState<float> e = to_estimator(state, FrameConvention::enu_flu);
    FwInput in{};
    const AttitudeQuaternion<float>& q = e.q_WB;
    const float quaternion[4] = {q.w, q.x, q.y, q.z};
    for (int i = 0; i < 3; ++i) {
      in.position[i] = e.position_W[i];
      in.velocity[i] = e.velocity_W[i];
      in.body_rate[i] = e.rate_B[i];
      in.sp_position[i] = sp.position[i];
      in.sp_velocity[i] = sp.velocity[i];
      in.sp_acceleration[i] = sp.acceleration[i];
    }
    for (int i = 0; i < 4; ++i) {
      in.quaternion[i] = quaternion[i];
      in.rotor_speed[i] = (*rotor_speed)[i];
    }
    in.yaw = sp.yaw;
    in.yaw_rate = sp.yaw_rate;
    in.yaw_accel = sp.yaw_accel;
    in.dt = dt;
    const float* fields = &in.position[0];
    static_assert(sizeof(FwInput) == kFwInputWords * sizeof(float), "FwInput is a flat list of floats");
    inputs << "{";
    for (int i = 0; i < kFwInputWords; ++i) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%af%s", double(fields[i]), i + 1 < kFwInputWords ? "," : "");
      inputs << buf;
    }
    inputs << "},\n";
    // the host runs what the firmware runs: the C API on the recorded input
    quadsmc_state_f c_state{};
    quadsmc_setpoint_f c_setpoint{};
    std::memcpy(c_state.position, in.position, sizeof in.position);
    std::memcpy(c_state.velocity, in.velocity, sizeof in.velocity);
    std::memcpy(c_state.quaternion, in.quaternion, sizeof in.quaternion);
    std::memcpy(c_state.body_rate, in.body_rate, sizeof in.body_rate);
    std::memcpy(c_state.rotor_speed, in.rotor_speed, sizeof in.rotor_speed);
    c_state.rotor_speed_valid = 1;
    std::memcpy(c_setpoint.position, in.sp_position, sizeof in.sp_position);
    std::memcpy(c_setpoint.velocity, in.sp_velocity, sizeof in.sp_velocity);
    std::memcpy(c_setpoint.acceleration, in.sp_acceleration, sizeof in.sp_acceleration);
    c_setpoint.yaw = in.yaw;
    c_setpoint.yaw_rate = in.yaw_rate;
    c_setpoint.yaw_accel = in.yaw_accel;
    quadsmc_output_f c_out;
    quadsmc_update_f(&controller, &c_state, &c_setpoint, in.dt, &c_out);
    out.clear();
    out.thrust = c_out.thrust;
    for (int i = 0; i < 4; ++i) {
      out.rotor_speed[i] = c_out.rotor_speed[i];
      out.voltage[i] = c_out.voltage[i];
    }
    out.torque = Vector3<float>(c_out.torque[0], c_out.torque[1], c_out.torque[2]);
    out.status = c_out.status;
    expected << output_line(updates++, out) << "\n";
  }
};

// The firmware's controller (firmware/controller_tu.cpp), its vehicle and its period.
struct Flown {
  quadsmc_preset preset;
  double period;  // s
};
bool flown_of(const std::string& controller, Flown& f) {
  if (controller == "sliding_mode") {
    f = {QUADSMC_PRESET_PAPER, 1e-3};
  } else if (controller == "geometric" || controller == "pid" || controller == "super_twisting") {
    f = {QUADSMC_PRESET_CRAZYFLIE, 2e-3};
  } else {
    std::fprintf(stderr,
                 "quadsmc_fw_golden: CONTROLLER must be sliding_mode, super_twisting, geometric or pid, not '%s'\n",
                 controller.c_str());
    return false;
  }
  return true;
}

// The controller as the firmware builds it, through the C API: the paper's preset, or the
// Crazyflie with the baseline's design for 500 Hz and the default budget.
bool init_controller(const std::string& controller, quadsmc_controller_f& storage) {
  quadsmc_vehicle_f c_vehicle;
  Flown f{};
  if (!flown_of(controller, f) || quadsmc_vehicle_preset_f(&c_vehicle, f.preset) != QUADSMC_OK) return false;
  if (controller == "geometric") {
    quadsmc_geometric_config_f c;
    return quadsmc_geometric_config_design_f(&c, &c_vehicle, 500.0f, 0.5f, 0.3f, 2.0f, nullptr) == QUADSMC_OK &&
           quadsmc_init_geometric_f(&storage, &c_vehicle, &c, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK;
  }
  if (controller == "super_twisting") {
    quadsmc_config_f c;
    return quadsmc_config_design_law_f(&c, &c_vehicle, 500.0f, 0.5f, 0.3f, 2.0f, QUADSMC_ALGORITHM_SUPER_TWISTING,
                                       nullptr) == QUADSMC_OK &&
           quadsmc_init_f(&storage, &c_vehicle, &c, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK;
  }
  if (controller == "pid") {
    quadsmc_pid_config_f c;
    return quadsmc_pid_config_design_f(&c, &c_vehicle, 500.0f, 0.5f, 0.3f, 2.0f, nullptr) == QUADSMC_OK &&
           quadsmc_init_pid_f(&storage, &c_vehicle, &c, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK;
  }
  quadsmc_config_f c;
  return quadsmc_config_preset_f(&c, QUADSMC_PRESET_PAPER, 1000.0f) == QUADSMC_OK &&
         quadsmc_init_f(&storage, &c_vehicle, &c, QUADSMC_FRAME_ENU_FLU, nullptr) == QUADSMC_OK;
}

VehicleParams<double> vehicle_of(quadsmc_preset preset) {
  return preset == QUADSMC_PRESET_CRAZYFLIE ? presets::crazyflie<double>() : presets::paper<double>();
}

int generate(const std::string& dir, int ticks, const std::string& controller_name) {
  Flown flown{};
  if (!flown_of(controller_name, flown)) return 2;
  const VehicleParams<double> vehicle = vehicle_of(flown.preset);
  PlantConfig<double> config;
  config.vehicle = vehicle;
  config.model = PlantModel::rigid_body;  // the C API's paper preset: the rigid-body tilt
  Plant<double> plant(config);
  static quadsmc_controller_f controller;
  if (!init_controller(controller_name, controller)) {
    std::fprintf(stderr, "quadsmc_fw_golden: the C API refused the %s controller\n", controller_name.c_str());
    return 1;
  }
  const Reference<double> reference;  // quad_sim's default circle: radius 1 m, 0.5 rad/s, centre (0, 0, 1)
  ClosedLoopSpec<double> spec;
  make_loop_config(0.0, 1e-3, flown.period, double(ticks - 1) * flown.period, spec.loop);
  spec.initial_state = hover_state(vehicle, Vector3<double>::Zero());
  std::ofstream inc(dir + "/golden_inputs.inc"), expected(dir + "/golden_expected.txt");
  if (!inc || !expected) {
    std::fprintf(stderr, "quadsmc_fw_golden: cannot write into %s\n", dir.c_str());
    return 1;
  }
  inc << "// generated by quadsmc_fw_golden generate: do not edit\n";
  RecordingController recorder{controller, inc, expected};
  simulate_closed_loop(spec, plant, recorder, reference, PerfectMeasurement<double>{});
  std::printf("recorded %d %s controller updates of the closed-loop circle\n", recorder.updates,
              controller_name.c_str());
  return 0;
}

std::vector<std::vector<std::string>> out_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("OUT ", 0) != 0) continue;
    std::istringstream ss(line);
    std::vector<std::string> cells;
    std::string c;
    while (ss >> c) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// Differences are measured against each channel's full scale (what the rotors can give):
// a float's rounding near zero is no measure of agreement, its share of full scale is.
int compare(const std::string& expected_path, const std::string& actual_path, double limit,
            const std::string& controller_name) {
  Flown flown{};
  if (!flown_of(controller_name, flown)) return 2;
  const auto expected = out_lines(expected_path), actual = out_lines(actual_path);
  if (expected.empty() || expected.size() != actual.size()) {
    std::printf("FAIL: %zu expected output lines, %zu from the target\n", expected.size(), actual.size());
    return 1;
  }
  const VehicleParams<double> v = vehicle_of(flown.preset);
  const double force_max = max_rotor_force(v.rotor), speed_max = max_rotor_speed(v.rotor);
  const double full_scale[12] = {4 * force_max,
                                 v.arm_length * force_max,
                                 v.arm_length * force_max,
                                 2 * v.rotor.drag_coeff / v.rotor.thrust_coeff * force_max,
                                 speed_max,
                                 speed_max,
                                 speed_max,
                                 speed_max,
                                 v.rotor.voltage_max,
                                 v.rotor.voltage_max,
                                 v.rotor.voltage_max,
                                 v.rotor.voltage_max};
  const char* names[] = {"thrust", "tau_x", "tau_y", "tau_z", "w1", "w2", "w3", "w4", "V1", "V2", "V3", "V4"};
  double worst[12] = {};
  long identical = 0, values = 0, status_differs = 0;
  for (std::size_t r = 0; r < expected.size(); ++r) {
    for (int f = 0; f < 12; ++f) {
      const std::size_t cell = std::size_t(2 + f);
      const float a = float_of(std::uint32_t(std::strtoul(expected[r][cell].c_str(), nullptr, 16)));
      const float b = float_of(std::uint32_t(std::strtoul(actual[r][cell].c_str(), nullptr, 16)));
      const double difference = std::fabs(double(a) - double(b));
      // a channel without a full scale (no voltages without DC motors) must agree exactly
      worst[f] = std::max(worst[f], full_scale[f] > 0 ? difference / full_scale[f] : difference > 0 ? 1.0 : 0.0);
      identical += bits_of(a) == bits_of(b);
      ++values;
    }
    if (expected[r][14] != actual[r][14]) ++status_differs;
  }
  double overall = 0;
  std::printf("target against host, %zu consecutive updates (difference / full scale):\n", expected.size());
  for (int f = 0; f < 12; ++f) {
    // in float ulps of the full scale, for a feel of the size
    const double ulps = full_scale[f] > 0 ? worst[f] * full_scale[f] /
                                                (double(std::nextafter(float(full_scale[f]), 1e30f)) - full_scale[f])
                                          : 0.0;
    std::printf("  %-6s %.3g (%.0f ulp of full scale %.4g)\n", names[f], worst[f], ulps, full_scale[f]);
    overall = std::max(overall, worst[f]);
  }
  std::printf(
      "  %ld of %ld values bit-identical; status differs in %ld updates; worst %.3g of full scale (limit %.3g)\n",
      identical, values, status_differs, overall, limit);
  return overall <= limit && status_differs == 0 ? 0 : 1;
}

// Instructions from the outer markers (the whole loop over the ticks, the example's copying
// included) and inside the inner ones (the controller's update alone), per tick.
int count(const std::string& trace_path, const std::uint32_t markers[4], long ticks) {
  // QEMU -d exec,nochain -singlestep: one "Trace ...: 0x... [xxxxxxxx/ADDR/...]" line per instruction
  const std::uint32_t outer_begin = markers[0], outer_end = markers[1], inner_begin = markers[2],
                      inner_end = markers[3];
  std::ifstream in(trace_path);
  std::string line;
  bool outer = false, inner = false, done = false;
  long executed = 0, in_update = 0, updates = 0;
  while (!done && std::getline(in, line)) {
    const auto open = line.find('[');
    if (line.rfind("Trace", 0) != 0 || open == std::string::npos) continue;
    const auto slash = line.find('/', open);
    if (slash == std::string::npos) continue;
    const std::uint32_t pc = std::uint32_t(std::strtoul(line.c_str() + slash + 1, nullptr, 16));
    if (!outer && pc == outer_begin) outer = true;
    if (!outer) continue;
    ++executed;
    if (pc == inner_begin) {
      inner = true;
      ++updates;
    } else if (pc == inner_end) {
      inner = false;
    } else if (inner) {
      ++in_update;
    }
    done = pc == outer_end;
  }
  if (!done || ticks <= 0 || updates != ticks) {
    std::printf("FAIL: markers not found in the trace (%ld updates seen, %ld expected)\n", updates, ticks);
    return 1;
  }
  std::printf("INSTRUCTIONS_PER_UPDATE %ld\nINSTRUCTIONS_PER_TICK_WITH_WRAPPER %ld\n", in_update / ticks,
              executed / ticks);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "generate" && argc == 5) return generate(argv[2], std::atoi(argv[3]), argv[4]);
  if (mode == "compare" && argc == 6) return compare(argv[2], argv[3], std::atof(argv[4]), argv[5]);
  if (mode == "count" && argc == 8) {
    std::uint32_t markers[4];
    for (int i = 0; i < 4; ++i) markers[i] = std::uint32_t(std::strtoul(argv[3 + i], nullptr, 16));
    return count(argv[2], markers, std::atol(argv[7]));
  }
  std::fprintf(
      stderr,
      "usage: quadsmc_fw_golden generate DIR TICKS CONTROLLER | compare EXPECTED ACTUAL LIMIT CONTROLLER | count "
      "TRACE BEGIN END UPDATE_BEGIN UPDATE_END TICKS\n"
      "  CONTROLLER: sliding_mode, super_twisting, geometric or pid\n");
  return 2;
}
