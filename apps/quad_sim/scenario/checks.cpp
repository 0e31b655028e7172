#include "scenario/checks.hpp"

#include <cmath>
#include <string>

namespace quadsmc::sim {

VehicleParams<double> plant_vehicle(const Scenario& o) {
  VehicleParams<double> v = o.vehicle;
  v.mass *= 1 + o.mass_error;
  v.inertia *= 1 + o.inertia_error;
  v.rotor.rotor_drag_coeff *= 1 + o.rotor_drag_error;
  for (int i = 0; i < 4; ++i) v.airframe.thrust_scale[i] *= 1 - o.rotor_thrust_loss[i];
  return v;
}

GeometricConfig<double> geometric_config(const Scenario& o) {
  GeometricConfig<double> c = o.geometric;
  c.limits = o.controller.limits;
  return c;
}

PidConfig<double> pid_config(const Scenario& o) { return {o.pid, o.controller.limits}; }

namespace {
// The widest rows: every number in its longest shortest-round-trip form (24 characters).
constexpr double kFlightRowBytes = 37 * 25 + 11;
constexpr double kBatchRowBytes = 12 * 25 + 2 * 21;
constexpr double kHeaderBytes = 16384;

void check_budgets(const SimOptions& o, const LoopConfig<double>& loop) {
  const std::int64_t batch = o.batch.flights;
  const double flights = batch > 0 ? double(batch) : 1.0;
  const double steps = double(loop.steps) * flights;
  if (steps > double(o.run.max_steps)) {
    throw UsageError("--max-steps: the run needs " + format_number(steps) + " physics steps (--duration " +
                     format_number(o.scenario.duration) + " s at --dt " + format_number(o.scenario.dt) + " s" +
                     (batch > 0 ? ", times --batch " + std::to_string(batch) : std::string()) +
                     "), more than --max-steps " + std::to_string(o.run.max_steps) + "; raise --max-steps to fly it");
  }
  if (o.run.no_output) return;
  const double rows = batch > 0 ? flights : double(loop.steps / o.run.log_every + 2);
  const double bytes = kHeaderBytes + rows * (batch > 0 ? kBatchRowBytes : kFlightRowBytes);
  if (bytes > double(o.run.max_output)) {
    throw UsageError("--max-output: the CSV could reach " + format_number(std::ceil(bytes)) + " bytes (" +
                     format_number(rows) + " rows), more than --max-output " + std::to_string(o.run.max_output) +
                     "; raise --max-output, write fewer rows with --log-every, or use --no-output");
  }
}
}  // namespace

LoopConfig<double> check_scenario(const Scenario& o) {
  if (const char* e = validate(o.vehicle)) throw UsageError(std::string("vehicle parameters: ") + e);
  if (const char* e = validate(plant_vehicle(o))) {
    throw UsageError(std::string("--mass-error/--inertia-error: the plant's vehicle is not physical: ") + e);
  }
  if (const char* e = validate(o.controller)) throw UsageError(std::string("controller parameters: ") + e);
  if (o.controller_kind != ControllerKind::sliding_mode && o.plant == PlantModel::paper) {
    throw UsageError(std::string("--controller ") +
                     (o.controller_kind == ControllerKind::geometric ? "geometric" : "pid") +
                     ": the baselines compute a rigid body's torques, not the paper model's eq. (1), whose tilt signs "
                     "differ: fly them with --plant rigid");
  }
  if (o.controller_kind == ControllerKind::geometric) {
    if (const char* e = validate(geometric_config(o))) throw UsageError(std::string("--controller geometric: ") + e);
  }
  if (o.controller_kind == ControllerKind::pid) {
    if (const char* e = validate(pid_config(o))) throw UsageError(std::string("--controller pid: ") + e);
  }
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
    default: throw UsageError(std::string("--duration/--dt: ") + describe(e));
  }
  return loop;
}

ScenarioWarnings scenario_warnings(const Scenario& o) {
  ScenarioWarnings w;
  w.vehicle = warning(o.vehicle);
  if (o.controller_kind == ControllerKind::sliding_mode && (o.vehicle_preset != "paper" || o.design_gains)) {
    DesignSpec<double> spec;
    spec.control_rate = o.control_rate;
    spec.budget = o.budget;
    spec.algorithm = o.controller.gains.algorithm;
    w.gains = check_design(o.vehicle, o.controller, spec);
  }
  return w;
}

void check_run(const SimOptions& o) {
  check_budgets(o, check_scenario(o.scenario));
  const RunSettings& run = o.run;
  const bool to_file = !run.no_output && default_output_path(o) != "-";
  if (run.plot_dir.size() && !to_file) throw UsageError("--plot: needs a CSV file (not --out - nor --no-output)");
  if (run.plot_dir.size() && o.batch.flights > 0) throw UsageError("--plot: not with --batch (plot one flight)");
  if (run.animate_gif.size() && !to_file) throw UsageError("--animate: needs a CSV file (not --out - nor --no-output)");
  if (run.animate_gif.size() && o.batch.flights > 0) throw UsageError("--animate: not with --batch (one flight)");
  if (run.animate_gif.size() && run.animate_gif == default_output_path(o))
    throw UsageError("--animate: " + run.animate_gif + " is the CSV file (--out): name another file");
  if (run.resume && o.batch.flights == 0)
    throw UsageError("--resume: only a --batch can be resumed (a flight is flown again)");
  if (run.resume && !to_file) throw UsageError("--resume: needs the batch's CSV file (not --out - nor --no-output)");
}

}  // namespace quadsmc::sim
