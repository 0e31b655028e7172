// One quad_sim flight: builds the plant and controller from its Scenario, flies them on the
// library's closed loop with noise, disturbances and mismatch, and sums up.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "flight/result.hpp"
#include "scenario/checks.hpp"

namespace quadsmc::sim {

/// The scenario's reference (path and yaw) at time t.
Setpoint<double> reference_at(const Scenario& o, double t);

/// The CSV column names, in order.
const std::vector<std::string>& csv_columns();

/// Flies the scenario. Rows (and nothing else), one every `log_every` physics steps, go to `csv`
/// when it is not null; the caller writes the header. Throws UsageError for an invalid scenario.
RunResult run_simulation(const Scenario& o, std::FILE* csv, std::int64_t log_every = 1);

/// "# ..." provenance lines: version, command line, every parameter (as TOML), columns.
std::vector<std::string> provenance_header(const SimOptions& o, const std::string& command_line);

/// What quad_sim prints after a flight: the scenario in one line, then its figures.
std::string summary_text(const Scenario& o, const RunResult& r);

/// "quad_sim ARGS" as the provenance records a command line, each argument quoted for a POSIX
/// shell where it needs it; --resume is left out (it says how a batch ran, not what it flew).
std::string recorded_command(const std::vector<std::string>& args);

/// One flight's whole CSV, as quad_sim writes it: the provenance, the column line, the rows,
/// and a last line that says the file is complete or where the flight failed. Throws
/// UsageError for an invalid scenario or run (check_run), before anything is written.
RunResult write_flight_csv(const SimOptions& o, const std::string& command_line, std::FILE* csv);

}  // namespace quadsmc::sim
