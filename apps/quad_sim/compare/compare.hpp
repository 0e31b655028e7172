// quad_sim compare: the chosen controllers flown through one suite of scenarios on each chosen
// vehicle, with their gains designed from it, and a report that sets them side by side
// (docs/quad_sim.md, "Comparing controllers"). Every controller meets the same draws: a flight's
// random inputs depend on the seed, the vehicle, the scenario and the flight's number only, so
// the report is the same bytes on every thread count.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/options.hpp"

namespace quadsmc::sim {

/// What to compare.
struct CompareSpec {
  std::vector<std::string> controllers;  // compare_controller_names(), in the order given
  std::vector<std::string> vehicles;     // crazyflie, hummingbird, paper
  std::vector<std::string> scenarios;    // compare_scenario_names(), in the order given
  std::int64_t flights = 20;             // per scenario with random inputs; the others fly once
  std::uint64_t seed = 1;
  double control_rate = 500;  // Hz
  unsigned threads = 0;       // 0: every core
  double animate_speed = 0;   // > 0: the circle of every controller as one GIF per vehicle, at this speed
};

/// The controllers and the scenarios compare knows, in the default order.
const std::vector<std::string>& compare_controller_names();
const std::vector<std::string>& compare_scenario_names();
/// One line per scenario: its name and what it flies, for --help and the report.
std::string compare_scenario_descriptions();

/// Checks the names and numbers of `spec`; throws UsageError naming the option and what it takes.
void check_compare_spec(const CompareSpec& spec);

/// The scenario of flight `flight` of `scenario` on `vehicle` with `controller` (a UsageError for
/// what quad_sim refuses, such as a control rate that does not divide the physics rate).
Scenario compare_scenario(const CompareSpec& spec, const std::string& vehicle, const std::string& controller,
                          const std::string& scenario, std::int64_t flight);

/// One flight's figures.
struct CompareFlight {
  double rms = 0, max_error = 0;  // m, over t >= the scenario's settle time
  double overshoot = 0;           // m past the setpoint along its displacement (the step)
  double settle = 0;              // s after the step until the error stays within 5 cm
  double chattering = 0;          // N/s: total variation of the rotors' thrust per second
  double effort = 0;              // N m: RMS torque of the rotors
  double saturation = 0;          // s with the mixer saturated
  bool lost = false;              // diverged or left the controller's tracking envelope
};

/// One vehicle, scenario and controller, and its flights.
struct CompareGroup {
  std::string vehicle, scenario, controller;
  std::vector<CompareFlight> flights;
};

/// Flies every group (vehicles, then scenarios, then controllers, in the spec's order).
std::vector<CompareGroup> run_compare(const CompareSpec& spec);

/// The report's tables: compare.csv (one row per group), flights.csv (one row per flight) and
/// compare.md (per vehicle, the scenarios against the controllers).
std::string compare_csv(const std::vector<CompareGroup>& groups);
std::string compare_flights_csv(const std::vector<CompareGroup>& groups);
std::string compare_markdown(const CompareSpec& spec, const std::vector<CompareGroup>& groups);

/// Writes the tables and the figures into `dir` (created if needed): per vehicle, the median RMS
/// error of each scenario as grouped bars, the circle flown by every controller overlaid, and
/// with `animate_speed` the same flights as one animated GIF.
/// Returns the figures' paths; throws OutputError.
std::vector<std::string> write_compare_report(const CompareSpec& spec, const std::vector<CompareGroup>& groups,
                                              const std::string& dir);

}  // namespace quadsmc::sim
