// One quad_sim flight: builds the plant and controller from SimOptions, flies them on the
// fixed-step loop with noise, disturbances and mismatch, streams CSV rows, and sums up.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "options.hpp"

namespace quadsmc::sim {

struct Summary {
  double rms_position = 0, max_position = 0;  // m, over t >= settle_time
  double rms_yaw = 0, max_yaw = 0;            // rad, over t >= settle_time
  double mean_thrust = 0;                     // N
  double rms_torque = 0;                      // N m, |tau_b|
  double thrust_variation_rate = 0;           // N/s: total variation of u over the flight, per second
  double saturation_time = 0;                 // s with the mixer saturated
  double tilt_limit_time = 0;                 // s with the desired tilt or U_z limited
  std::int64_t fallback_updates = 0;          // controller updates that gave the safe output
  std::int64_t steps = 0;                     // physics steps flown
  std::int64_t error_samples = 0;             // steps at t >= settle_time behind the error figures
  std::int64_t rows = 0;                      // CSV rows written
};

struct RunResult {
  Summary summary;
  bool diverged = false;
  double failure_time = 0;  // s
  std::string failure;      // why it stopped
};

/// The scenario's reference (path and yaw) at time t.
Setpoint<double> reference_at(const SimOptions& o, double t);

/// The CSV column names, in order.
const std::vector<std::string>& csv_columns();

/// Checks everything the flight needs beyond single-option ranges (vehicle validity,
/// rates, whole step counts). Throws UsageError.
void check_scenario(const SimOptions& o);

/// Flies the scenario. Rows (and nothing else) go to `csv` when it is not null; the caller
/// writes the header. Throws UsageError for an invalid scenario.
RunResult run_simulation(const SimOptions& o, std::FILE* csv);

/// "# ..." provenance lines: version, command line, every parameter (as TOML), columns.
std::vector<std::string> provenance_header(const SimOptions& o, const std::string& command_line);

std::string summary_text(const SimOptions& o, const RunResult& r);

}  // namespace quadsmc::sim
