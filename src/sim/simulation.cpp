#include "simulation.hpp"

#include <cmath>
#include <sstream>

#include "flight.hpp"

namespace quadsmc::sim {

VehicleParams<double> plant_vehicle(const SimOptions& o) {
  VehicleParams<double> v = o.vehicle;
  v.mass *= 1 + o.mass_error;
  v.inertia *= 1 + o.inertia_error;
  v.rotor.rotor_drag_coeff *= 1 + o.rotor_drag_error;
  return v;
}

Setpoint<double> reference_at(const SimOptions& o, double t) { return make_reference(o)(t); }

const std::vector<std::string>& csv_columns() { return csv_column_names(); }

namespace {
// The widest rows: every number in its longest shortest-round-trip form (24 characters).
constexpr double kFlightRowBytes = 37 * 25 + 11;
constexpr double kBatchRowBytes = 12 * 25 + 2 * 21;
constexpr double kHeaderBytes = 16384;

void check_budgets(const SimOptions& o, const LoopConfig<double>& loop) {
  const double flights = o.batch_flights > 0 ? double(o.batch_flights) : 1.0;
  const double steps = double(loop.steps) * flights;
  if (steps > double(o.max_steps)) {
    throw UsageError("--max-steps: the run needs " + format_number(steps) + " physics steps (--duration " +
                     format_number(o.duration) + " s at --dt " + format_number(o.dt) + " s" +
                     (o.batch_flights > 0 ? ", times --batch " + std::to_string(o.batch_flights) : std::string()) +
                     "), more than --max-steps " + std::to_string(o.max_steps) + "; raise --max-steps to fly it");
  }
  if (o.no_output) return;
  const double rows = o.batch_flights > 0 ? flights : double(loop.steps / o.log_every + 2);
  const double bytes = kHeaderBytes + rows * (o.batch_flights > 0 ? kBatchRowBytes : kFlightRowBytes);
  if (bytes > double(o.max_output)) {
    throw UsageError("--max-output: the CSV could reach " + format_number(std::ceil(bytes)) + " bytes (" +
                     format_number(rows) + " rows), more than --max-output " + std::to_string(o.max_output) +
                     "; raise --max-output, write fewer rows with --log-every, or use --no-output");
  }
}
}  // namespace

void check_scenario(const SimOptions& o) {
  if (const char* e = validate(o.vehicle)) throw UsageError(std::string("vehicle parameters: ") + e);
  if (const char* e = validate(plant_vehicle(o))) {
    throw UsageError(std::string("--mass-error/--inertia-error: the plant's vehicle is not physical: ") + e);
  }
  if (const char* e = validate(o.controller)) throw UsageError(std::string("controller parameters: ") + e);
  {
    PlantConfig<double> plant;
    plant.vehicle = o.vehicle;
    plant.rotors = o.rotors;
    if (const char* e = validate(plant)) throw UsageError(std::string("--rotors: ") + e);
  }
  // RK4 follows a first-order lag w' = (w_c - w) / tau closely only for dt <= tau / 2 (its
  // stability ends at dt = 2.8 tau)
  const double tau = plant_vehicle(o).rotor.time_constant;
  if (o.rotors == RotorModel::first_order && !(o.dt <= 0.5 * tau)) {
    throw UsageError("--dt: " + format_number(o.dt) + " s is above half the motor time constant " + format_number(tau) +
                     " s, which RK4 cannot follow: --dt at most " + format_number(0.5 * tau) +
                     " s, or --motor-time-constant at least " + format_number(2.0 * o.dt) + " s");
  }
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
  check_budgets(o, loop);
  if (o.plot_dir.size() && (o.no_output || default_output_path(o) == "-")) {
    throw UsageError("--plot: needs a CSV file (not --out - nor --no-output)");
  }
  if (o.plot_dir.size() && o.batch_flights > 0) throw UsageError("--plot: not with --batch (plot one flight)");
  if (o.resume && o.batch_flights == 0) throw UsageError("--resume: only a --batch can be resumed (a flight is flown again)");
  if (o.resume && (o.no_output || default_output_path(o) == "-")) {
    throw UsageError("--resume: needs the batch's CSV file (not --out - nor --no-output)");
  }
}

RunResult run_simulation(const SimOptions& o, std::FILE* csv) {
  if (o.precision == Precision::single_precision) return Flight<float>(o, csv).fly();
  return Flight<double>(o, csv).fly();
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
    << " plant, "
    << (o.rotors == RotorModel::ideal ? "ideal" : o.rotors == RotorModel::dc_motor ? "dc" : "first-order") << " rotors, "
    << o.vehicle_preset << " vehicle" << (o.design_gains ? ", designed gains" : "")
    << (o.precision == Precision::single_precision ? ", in float" : "") << ", " << n(double(s.steps) * o.dt)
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

namespace {
std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=.,/:+") ==
                        std::string::npos) {
    return s;
  }
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::string recorded_command(const std::vector<std::string>& args) {
  std::string line = "quad_sim";
  for (const std::string& a : args) {
    if (a != "--resume" && a.rfind("--resume=", 0) != 0) line += " " + shell_quote(a);
  }
  return line;
}

RunResult write_flight_csv(const SimOptions& o, const std::string& command_line, std::FILE* csv) {
  check_scenario(o);
  for (const std::string& line : provenance_header(o, command_line)) std::fprintf(csv, "%s\n", line.c_str());
  const auto& columns = csv_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(csv, "%s%s", i ? "," : "", columns[i].c_str());
  std::fputc('\n', csv);
  const RunResult result = run_simulation(o, csv);
  if (result.diverged) {
    std::fprintf(csv, "# FAILED at t = %s s: %s\n", format_number(result.failure_time).c_str(), result.failure.c_str());
  } else {
    std::fprintf(csv, "# complete: %lld rows\n", static_cast<long long>(result.summary.rows));
  }
  return result;
}

}  // namespace quadsmc::sim
