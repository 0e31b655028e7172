// What a scenario and a run need beyond each option's own range, checked before anything flies
// or is written: a physical vehicle and plant, whole step counts, rates RK4 can follow, the
// budgets, and the output the run's settings need.
#pragma once
#include "scenario/options.hpp"

namespace quadsmc::sim {

/// The vehicle the plant flies: the scenario's vehicle with its mass, inertia and rotor-drag errors.
VehicleParams<double> plant_vehicle(const Scenario& o);
/// The geometric controller's configuration: its gains with the scenario's controller limits.
GeometricConfig<double> geometric_config(const Scenario& o);
/// The PID's configuration: its gains with the scenario's controller limits.
PidConfig<double> pid_config(const Scenario& o);

/// Checks everything one flight needs beyond single-option ranges (vehicle validity, rates,
/// whole step counts) and returns its loop. Throws UsageError naming the option.
LoopConfig<double> check_scenario(const Scenario& o);

/// What quad_sim warns about before it flies a valid scenario; nullptr where all is well.
struct ScenarioWarnings {
  const char* vehicle = nullptr;  // quadsmc::warning() of the controller's vehicle
  const char* gains = nullptr;    // check_design() of a preset's or designed gains (the paper's are the paper's)
};
ScenarioWarnings scenario_warnings(const Scenario& o);

/// check_scenario, then what the run adds: the step and output budgets (a batch's over all its
/// flights), and the output --plot and --resume need. Throws UsageError naming the option.
void check_run(const SimOptions& o);

}  // namespace quadsmc::sim
