#include "flight/simulation.hpp"

#include <cmath>
#include <sstream>

#include "flight/flight.hpp"

namespace quadsmc::sim {

Setpoint<double> reference_at(const Scenario& o, double t) { return make_reference(o)(t); }

const std::vector<std::string>& csv_columns() { return csv_column_names(); }

RunResult run_simulation(const Scenario& o, std::FILE* csv, std::int64_t log_every) {
  if (o.precision == Precision::single_precision) return Flight<float>(o, csv, log_every).fly();
  return Flight<double>(o, csv, log_every).fly();
}

std::vector<std::string> provenance_header(const SimOptions& o, const std::string& command_line) {
  std::vector<std::string> lines;
  lines.push_back("# quad_sim " QUADSMC_VERSION_STRING
                  ": sliding-mode control of a quadrotor (Zeghlache), quadsmc library");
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

std::string summary_text(const Scenario& o, const RunResult& r) {
  const Summary& s = r.summary;
  std::ostringstream t;
  const auto n = [](double v) { return format_number(std::round(v * 1e9) / 1e9); };
  t << "quad_sim: " << trajectory_name(o.trajectory) << ", " << (o.plant == PlantModel::paper ? "paper" : "rigid")
    << " plant, "
    << (o.rotors == RotorModel::ideal      ? "ideal"
        : o.rotors == RotorModel::dc_motor ? "dc"
                                           : "first-order")
    << " rotors, " << o.vehicle_preset << " vehicle"
    << (o.controller_kind == ControllerKind::geometric ? ", geometric controller"
        : o.controller_kind == ControllerKind::pid     ? ", PID controller"
                                                       : "")
    << (o.design_gains ? ", designed gains" : "") << (o.precision == Precision::single_precision ? ", in float" : "")
    << ", " << n(double(s.steps) * o.dt) << " s flown at dt " << n(o.dt) << " s, control " << n(o.control_rate)
    << " Hz\n";
  if (s.error_samples > 0) {
    t << "  position error (t >= " << n(o.settle_time) << " s): RMS " << n(s.rms_position) << " m, max "
      << n(s.max_position) << " m\n";
    t << "  yaw error (t >= " << n(o.settle_time) << " s): RMS " << n(s.rms_yaw) << " rad, max " << n(s.max_yaw)
      << " rad\n";
  } else {  // a 0 here would read as perfect tracking
    t << "  position and yaw error: none measured, the flight ends before --settle-time " << n(o.settle_time) << " s\n";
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
  check_run(o);
  for (const std::string& line : provenance_header(o, command_line)) std::fprintf(csv, "%s\n", line.c_str());
  const auto& columns = csv_columns();
  for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(csv, "%s%s", i ? "," : "", columns[i].c_str());
  std::fputc('\n', csv);
  const RunResult result = run_simulation(o.scenario, csv, o.run.log_every);
  if (result.diverged) {
    std::fprintf(csv, "# FAILED at t = %s s: %s\n", format_number(result.failure_time).c_str(), result.failure.c_str());
  } else {
    std::fprintf(csv, "# complete: %lld rows\n", static_cast<long long>(result.summary.rows));
  }
  return result;
}

}  // namespace quadsmc::sim
