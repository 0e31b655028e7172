// A batch's CSV: one row per flight, written in flight order as flights finish, and the
// summary of the rows. A killed batch's rows are read back to resume it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "batch/batch.hpp"

namespace quadsmc::sim {

/// The columns of a batch's CSV, the one schema of its writer and of --resume's reader.
namespace batch_column {
enum : std::size_t {
  flight,
  seed,
  mass_error,
  inertia_error,
  wind_x,
  wind_y,  // which flight, and its draws
  rms_position,
  max_position,
  rms_yaw,
  max_yaw,
  saturation_time,
  steps,
  diverged,
  failure_time,
  count
};
/// Each column's name, in order.
extern const char* const names[count];
}  // namespace batch_column

/// The column line of a batch's CSV.
std::string batch_columns();

/// One flight's row, newline included.
std::string batch_row(const FlightOutcome& f);

/// The figures of the flights' rows, summed in flight order.
struct BatchSummary {
  std::int64_t flights = 0, diverged = 0, steps = 0;
  std::int64_t measured = 0;          // flights that reached --settle-time: they have an error figure
  double sum_rms = 0, worst_rms = 0;  // over the flights that did not diverge (m)

  void add(double rms_position, std::int64_t flight_steps, bool flight_diverged, const Scenario& o);
  std::string text(const Scenario& o) const;
};

/// What a killed batch left: the flights it finished, and their summary.
struct ResumedBatch {
  std::int64_t next_flight = 0;
  BatchSummary summary;
};

/// Reads the temporary `file` of a killed batch `spec`, checks that its parameters are those of
/// `header` (the command line may differ, e.g. in --threads), keeps its header and complete rows
/// (flights 0, 1, ... in order, each one the batch could have written), cuts a row the kill left
/// half-written, and leaves the file positioned for appending. Throws UsageError naming --resume.
ResumedBatch resume_batch(std::FILE* file, const std::string& path, const std::vector<std::string>& header,
                          const BatchSpec& spec);

}  // namespace quadsmc::sim
