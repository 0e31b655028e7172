#include "simulation.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "noise.hpp"
#include "waypoints.hpp"

namespace quadsmc::sim {

namespace {

// Aborts the flight: the Euler-angle plant is not valid near gimbal lock, and a vehicle this
// far from its reference is lost.
constexpr double kAbortTilt = 1.4;          // rad, |theta| or |phi|
constexpr double kAbortDistance = 1000.0;   // m from the reference

struct ScenarioReference {
  TrajectoryKind kind;
  Reference<double> analytic;
  WaypointPath waypoints;
  Setpoint<double> operator()(double t) const {
    if (kind != TrajectoryKind::waypoints) return analytic(t);
    Setpoint<double> s = waypoints(t);
    evaluate_yaw(analytic.yaw, t, s);
    return s;
  }
};

ScenarioReference make_reference(const SimOptions& o) {
  ScenarioReference r{o.trajectory, {}, WaypointPath(o.waypoints, o.segment_time)};
  r.analytic.path = o.path;
  r.analytic.yaw = o.yaw;
  switch (o.trajectory) {
    case TrajectoryKind::hover: r.analytic.path.kind = PathKind::hover; break;
    case TrajectoryKind::step: r.analytic.path.kind = PathKind::step; break;
    case TrajectoryKind::circle: r.analytic.path.kind = PathKind::circle; break;
    case TrajectoryKind::helix: r.analytic.path.kind = PathKind::helix; break;
    case TrajectoryKind::figure8: r.analytic.path.kind = PathKind::figure8; break;
    case TrajectoryKind::waypoints: break;
  }
  return r;
}

VehicleParams<double> plant_vehicle(const SimOptions& o) {
  VehicleParams<double> v = o.vehicle;
  v.mass *= 1 + o.mass_error;
  v.inertia *= 1 + o.inertia_error;
  return v;
}

class RowWriter {
 public:
  explicit RowWriter(std::FILE* f) : file_(f) { line_.reserve(1024); }
  void add(double v) {
    char buffer[32];
    const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round-trip form
    if (!line_.empty()) line_ += ',';
    line_.append(buffer, ec == std::errc() ? ptr : buffer);
  }
  void add_integer(std::uint32_t v) {
    if (!line_.empty()) line_ += ',';
    line_ += std::to_string(v);
  }
  void end() {
    line_ += '\n';
    std::fwrite(line_.data(), 1, line_.size(), file_);
    line_.clear();
  }

 private:
  std::FILE* file_;
  std::string line_;
};

}  // namespace

Setpoint<double> reference_at(const SimOptions& o, double t) { return make_reference(o)(t); }

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns = {
      "t",       "x",     "y",     "z",     "vx",    "vy",      "vz",      "psi",     "theta",     "phi",
      "psi_dot", "theta_dot", "phi_dot", "x_ref", "y_ref", "z_ref", "psi_ref", "theta_ref", "phi_ref", "u",
      "tau_x",   "tau_y", "tau_z", "w1",    "w2",    "w3",      "w4",      "V1",      "V2",        "V3",
      "V4",      "S_x",   "S_y",   "S_z",   "S_psi", "S_theta", "S_phi",   "status"};
  return columns;
}

void check_scenario(const SimOptions& o) {
  if (const char* e = validate(o.vehicle)) throw UsageError(std::string("vehicle parameters: ") + e);
  if (const char* e = validate(plant_vehicle(o))) {
    throw UsageError(std::string("--mass-error/--inertia-error: the plant's vehicle is not physical: ") + e);
  }
  if (const char* e = validate(o.controller)) throw UsageError(std::string("controller parameters: ") + e);
  const double control_period = 1.0 / o.control_rate;
  LoopConfig<double> loop;
  const LoopConfigError e = make_loop_config(0.0, o.dt, control_period, o.duration, loop);
  switch (e) {
    case LoopConfigError::none: break;
    case LoopConfigError::control_period_too_short:
    case LoopConfigError::control_period_not_multiple:
      throw UsageError("--control-rate: the physics rate 1/dt = " + format_number(1.0 / o.dt) +
                       " Hz must be a whole multiple of the control rate " + format_number(o.control_rate) +
                       " Hz (valid: 1/dt divided by 1, 2, 3, ...)");
    case LoopConfigError::duration_not_multiple:
      throw UsageError("--duration: " + format_number(o.duration) + " s is not a whole number of --dt steps of " +
                       format_number(o.dt) + " s");
    default:
      throw UsageError(std::string("--duration/--dt: ") + describe(e));
  }
  if (o.plot_dir.size() && (o.no_output || default_output_path(o) == "-")) {
    throw UsageError("--plot: needs a CSV file (not --out - nor --no-output)");
  }
  if (o.plot_dir.size() && o.batch_flights > 0) throw UsageError("--plot: not with --batch (plot one flight)");
}

RunResult run_simulation(const SimOptions& o, std::FILE* csv) {
  check_scenario(o);
  LoopConfig<double> loop;
  make_loop_config(0.0, o.dt, 1.0 / o.control_rate, o.duration, loop);
  const double control_period = o.dt * double(loop.control_every);

  PlantConfig<double> plant;
  plant.vehicle = plant_vehicle(o);
  plant.model = o.plant;
  plant.rotors = o.rotors;
  plant.aerodynamic_friction = o.aerodynamic_friction;
  plant.gyroscopic = o.gyroscopic;
  plant.wind_force = o.wind_force;
  plant.disturbance_torque = o.disturbance_torque;
  SlidingModeController<double> controller(o.vehicle, o.controller);
  const ScenarioReference reference = make_reference(o);

  PlantState<double> x0 = hover_state(plant.vehicle, o.initial_position);
  x0[StateIndex::x_dot] = o.initial_velocity[0];
  x0[StateIndex::y_dot] = o.initial_velocity[1];
  x0[StateIndex::z_dot] = o.initial_velocity[2];
  x0[StateIndex::psi] = o.initial_attitude[0];
  x0[StateIndex::theta] = o.initial_attitude[1];
  x0[StateIndex::phi] = o.initial_attitude[2];

  GaussianNoise noise(o.seed);
  const bool noisy = o.noise_attitude > 0 || o.noise_rates > 0 || o.noise_position > 0 || o.noise_velocity > 0;
  const auto measure = [&](const PlantState<double>& x) {
    BodyState<double> m = x.head<StateIndex::body_size>();
    if (!noisy) return m;
    // draw all twelve every time, in state order, so each channel's noise depends on the seed only
    for (int i = 0; i < StateIndex::body_size; ++i) {
      const bool angle = i >= StateIndex::psi;
      const bool rate = (i % 2) == 1;
      const double sigma = angle ? (rate ? o.noise_rates : o.noise_attitude) : (rate ? o.noise_velocity : o.noise_position);
      m[i] += sigma * noise.next();
    }
    return m;
  };

  RunResult result;
  Summary& sum = result.summary;
  double sum_position = 0, sum_yaw = 0, sum_thrust = 0, sum_torque = 0, previous_thrust = 0;
  std::int64_t statistic_count = 0, saturated_steps = 0, limited_steps = 0;
  std::uint32_t last_status = 0;
  RowWriter writer(csv);

  const auto control = [&](std::int64_t, double t, const PlantState<double>& x) {
    ControlSample<double> s;
    s.setpoint = reference(t);
    const Vector4<double> rotor_speed = x.segment<4>(StateIndex::rotor_speed_0);
    const bool feedback = o.rotor_feedback && o.rotors == RotorModel::dc_motor;
    s.control = controller.update(measure(x), s.setpoint, control_period, feedback ? &rotor_speed : nullptr);
    s.command.rotor_speed = s.control.rotor_speed;
    s.command.voltage = s.control.voltage;
    const std::uint32_t status = s.control.status;
    if (status & status_fallback_mask) ++sum.fallback_updates;
    last_status = status;
    return s;
  };
  const Plant<double> model(plant);
  const auto derivative = [&](double, const PlantState<double>& x, const ControlSample<double>& s) {
    return model.derivative(x, s.command);
  };
  const auto observe = [&](std::int64_t k, double t, const PlantState<double>& x, const ControlSample<double>& s) {
    // at a control tick the held setpoint is reference(t) already
    const Setpoint<double> sp = k % loop.control_every == 0 ? s.setpoint : reference(t);
    const Vector4<double> speed = acting_rotor_speed(plant, x, s.command);
    const RotorWrench<double> wrench = rotor_wrench(plant.vehicle, speed);
    const bool finite = all_finite(x);
    const double distance = (sp.position - position(x)).norm();
    // statistics over every physics step
    if (finite) {
      if (t >= o.settle_time) {
        const double yaw_error = std::abs(wrap_pi(sp.yaw - x[StateIndex::psi]));
        sum_position += distance * distance;
        sum_yaw += yaw_error * yaw_error;
        sum.max_position = std::max(sum.max_position, distance);
        sum.max_yaw = std::max(sum.max_yaw, yaw_error);
        ++statistic_count;
      }
      sum_thrust += wrench.thrust;
      sum_torque += wrench.torque.squaredNorm();
      if (k > 0) sum.thrust_variation_rate += std::abs(wrench.thrust - previous_thrust);
      previous_thrust = wrench.thrust;
      if (k < loop.steps) {
        if (last_status & (status_thrust_saturated | status_roll_pitch_saturated | status_yaw_saturated)) {
          ++saturated_steps;
        }
        if (last_status & (status_tilt_limited | status_vertical_accel_limited)) ++limited_steps;
      }
    }
    if (csv != nullptr && (k % o.log_every == 0 || !finite)) {
      for (double v : {t, x[StateIndex::x], x[StateIndex::y], x[StateIndex::z], x[StateIndex::x_dot],
                       x[StateIndex::y_dot], x[StateIndex::z_dot], x[StateIndex::psi], x[StateIndex::theta],
                       x[StateIndex::phi], x[StateIndex::psi_dot], x[StateIndex::theta_dot], x[StateIndex::phi_dot],
                       sp.position[0], sp.position[1], sp.position[2], sp.yaw, s.control.theta_ref, s.control.phi_ref,
                       wrench.thrust, wrench.torque[0], wrench.torque[1], wrench.torque[2]}) {
        writer.add(v);
      }
      for (int i = 0; i < 4; ++i) writer.add(speed[i]);
      for (int i = 0; i < 4; ++i) writer.add(s.command.voltage[i]);
      for (int i = 0; i < 6; ++i) writer.add(s.control.surface[i]);
      writer.add_integer(s.control.status);
      writer.end();
      ++sum.rows;
    }
    // divergence
    std::string why;
    if (!finite) {
      why = "the state is no longer finite";
    } else if (std::abs(x[StateIndex::theta]) > kAbortTilt || std::abs(x[StateIndex::phi]) > kAbortTilt) {
      why = "tilt beyond " + format_number(kAbortTilt) + " rad (pitch " + format_number(x[StateIndex::theta]) +
            ", roll " + format_number(x[StateIndex::phi]) + " rad)";
    } else if (distance > kAbortDistance) {
      why = "more than " + format_number(kAbortDistance) + " m from the reference";
    }
    if (!why.empty()) {
      result.diverged = true;
      result.failure = why;
      result.failure_time = t;
      return false;
    }
    return true;
  };
  const auto r = run_fixed_step(loop, x0, control, derivative, observe,
                                [](const PlantState<double>& x) { return project_plant_state(x); });
  sum.steps = r.steps_done;
  sum.saturation_time = double(saturated_steps) * o.dt;
  sum.tilt_limit_time = double(limited_steps) * o.dt;
  const double samples = double(r.steps_done + 1);
  sum.error_samples = statistic_count;
  sum.rms_position = statistic_count ? std::sqrt(sum_position / double(statistic_count)) : 0.0;
  sum.rms_yaw = statistic_count ? std::sqrt(sum_yaw / double(statistic_count)) : 0.0;
  sum.mean_thrust = sum_thrust / samples;
  sum.rms_torque = std::sqrt(sum_torque / samples);
  const double flown = double(r.steps_done) * o.dt;
  sum.thrust_variation_rate = flown > 0 ? sum.thrust_variation_rate / flown : 0.0;
  return result;
}

std::vector<std::string> provenance_header(const SimOptions& o, const std::string& command_line) {
  std::vector<std::string> lines;
  lines.push_back("# quad_sim " QUADSMC_VERSION_STRING ": sliding-mode control of a quadrotor (Zeghlache), quadsmc library");
  lines.push_back("# command: " + command_line);
  lines.push_back("# parameters follow as TOML: strip the leading '# ' from the lines between BEGIN and END");
  lines.push_back("# and pass the result to --config to fly this run again");
  lines.push_back("# BEGIN parameters");
  for (const std::string& l : describe_options(o)) lines.push_back("# " + l);
  lines.push_back("# END parameters");
  lines.push_back("# units: SI and radians. u, tau_*, w* are what the rotors produce at t; V* the held voltage");
  lines.push_back("# command; S_* and theta_ref, phi_ref from the last control update; status: ControlStatus bits");
  return lines;
}

std::string summary_text(const SimOptions& o, const RunResult& r) {
  const Summary& s = r.summary;
  std::ostringstream t;
  const auto n = [](double v) { return format_number(std::round(v * 1e9) / 1e9); };
  t << "quad_sim: " << trajectory_name(o.trajectory) << ", " << (o.plant == PlantModel::paper ? "paper" : "rigid")
    << " plant, " << (o.rotors == RotorModel::ideal ? "ideal" : "dc") << " rotors, " << n(double(s.steps) * o.dt)
    << " s flown at dt " << n(o.dt) << " s, control " << n(o.control_rate) << " Hz\n";
  if (s.error_samples > 0) {
    t << "  position error (t >= " << n(o.settle_time) << " s): RMS " << n(s.rms_position) << " m, max "
      << n(s.max_position) << " m\n";
    t << "  yaw error (t >= " << n(o.settle_time) << " s): RMS " << n(s.rms_yaw) << " rad, max " << n(s.max_yaw)
      << " rad\n";
  } else {  // a 0 here would read as perfect tracking
    t << "  position and yaw error: none measured, the flight ends before --settle-time " << n(o.settle_time)
      << " s\n";
  }
  t << "  control effort: mean thrust " << n(s.mean_thrust) << " N, RMS torque " << n(s.rms_torque) << " N m\n";
  t << "  chattering: total variation of u " << n(s.thrust_variation_rate) << " N/s\n";
  t << "  saturation: mixer " << n(s.saturation_time) << " s, tilt or U_z limit " << n(s.tilt_limit_time)
    << " s, safe-output updates " << s.fallback_updates << "\n";
  if (r.diverged) t << "  DIVERGED at t = " << n(r.failure_time) << " s: " << r.failure << "\n";
  return t.str();
}

}  // namespace quadsmc::sim
