#include "batch/batch_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <stdexcept>
#include <sstream>

#include "io/output_file.hpp"
#include "scenario/option_table.hpp"

namespace quadsmc::sim {

namespace batch_column {
const char* const names[count] = {"flight",          "seed",         "mass_error",   "inertia_error", "wind_x",
                                  "wind_y",          "rms_position", "max_position", "rms_yaw",       "max_yaw",
                                  "saturation_time", "steps",        "diverged",     "failure_time"};
}  // namespace batch_column

std::string batch_columns() {
  std::string line;
  for (const char* name : batch_column::names) line += (line.empty() ? "" : ",") + std::string(name);
  return line + "\n";
}

std::string batch_row(const FlightOutcome& f) {
  const Summary& m = f.result.summary;
  std::string row = std::to_string(f.index) + "," + std::to_string(f.seed);
  for (double v : {f.mass_error, f.inertia_error, f.wind[0], f.wind[1], m.rms_position, m.max_position, m.rms_yaw,
                   m.max_yaw, m.saturation_time}) {
    row += "," + format_number(v);
  }
  row += "," + std::to_string(m.steps) + "," + (f.result.diverged ? "1" : "0") + "," +
         format_number(f.result.diverged ? f.result.failure_time : 0.0) + "\n";
  return row;
}

void BatchSummary::add(double rms_position, std::int64_t flight_steps, bool flight_diverged, const Scenario& o) {
  ++flights;
  steps += flight_steps;
  // the error figures start at --settle-time: t = k dt for k = 0..steps
  if (double(flight_steps) * o.dt >= o.settle_time) ++measured;
  if (flight_diverged) {
    ++diverged;
  } else {
    worst_rms = std::max(worst_rms, rms_position);
    sum_rms += rms_position;
  }
}

std::string BatchSummary::text(const Scenario& o) const {
  std::ostringstream t;
  t << "quad_sim: batch of " << flights << " flights: " << diverged << " diverged; ";
  const std::int64_t kept = flights - diverged;
  if (measured > 0) {
    t << "RMS position error (t >= " << format_number(o.settle_time) << " s) mean "
      << format_number(kept ? sum_rms / double(kept) : 0.0) << " m, worst " << format_number(worst_rms) << " m\n";
  } else {  // a 0 here would read as perfect tracking
    t << "position error: none measured, the flights end before --settle-time " << format_number(o.settle_time)
      << " s\n";
  }
  return t.str();
}

namespace {

// Checks that `f` is the row flight `index` of this batch could have: its draws are recomputed
// (they depend on the batch and the index only) and must match to the character, and its outcome
// fields must be in range and in quad_sim's form. Returns the first column that is not, or -1.
int check_flight_row(const std::vector<std::string>& f, const BatchSpec& spec, std::int64_t index, FlightOutcome& out) {
  const Scenario& o = spec.base;
  namespace c = batch_column;
  if (f.size() != c::count) return f.size() < c::count ? int(f.size()) : int(c::count - 1);
  std::int64_t flight = -1;
  if (!written_whole(f[c::flight], index, index, flight)) return c::flight;
  FlightOutcome draws;
  batch_flight_scenario(spec, index, draws);
  if (f[c::seed] != std::to_string(draws.seed)) return c::seed;
  const std::pair<std::size_t, double> drawn[] = {{c::mass_error, draws.mass_error},
                                                  {c::inertia_error, draws.inertia_error},
                                                  {c::wind_x, draws.wind[0]},
                                                  {c::wind_y, draws.wind[1]}};
  for (const auto& [column, value] : drawn) {
    if (f[column] != format_number(value)) return int(column);
  }
  out = draws;
  Summary& m = out.result.summary;
  const std::pair<std::size_t, double*> figures[] = {{c::rms_position, &m.rms_position},
                                                     {c::max_position, &m.max_position},
                                                     {c::rms_yaw, &m.rms_yaw},
                                                     {c::max_yaw, &m.max_yaw},
                                                     {c::saturation_time, &m.saturation_time}};
  for (const auto& [column, value] : figures) {
    if (!written_number(f[column], 0.0, column == c::saturation_time ? o.duration : 1e300, *value)) return int(column);
  }
  const std::int64_t flight_steps = std::llround(o.duration / o.dt);
  if (!written_whole(f[c::steps], 0, flight_steps, m.steps)) return c::steps;
  if (f[c::diverged] != "0" && f[c::diverged] != "1") return c::diverged;
  out.result.diverged = f[c::diverged] == "1";
  double failure_time = 0;
  if (!written_number(f[c::failure_time], 0.0, out.result.diverged ? o.duration : 0.0, failure_time))
    return c::failure_time;
  out.result.failure_time = failure_time;
  return -1;
}

}  // namespace

ResumedBatch resume_batch(std::FILE* file, const std::string& path, const std::vector<std::string>& header,
                          const BatchSpec& spec) {
  std::rewind(file);
  std::string content;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) content.append(buffer, n);
  if (std::ferror(file)) throw UsageError("--resume: cannot read " + path);
  std::string whole_header;
  for (const std::string& line : header) whole_header += line + "\n";
  ResumedBatch resumed;
  if (rewrite_cut_header(file, path, content, whole_header + batch_columns(), "# command: ")) return resumed;
  // the parameters must be this command's (the command line may differ: --threads, --resume)
  std::string parameters;
  bool inside = false;
  for (const std::string& line : header) {
    if (line == "# BEGIN parameters") inside = true;
    if (inside) parameters += line + "\n";
    if (line == "# END parameters") inside = false;
  }
  const std::size_t begin = content.find("\n# BEGIN parameters\n");
  const std::size_t columns = content.find(std::string("\n") + batch_columns());
  if (begin == std::string::npos || columns == std::string::npos || columns < begin ||
      content.compare(begin + 1, parameters.size(), parameters) != 0) {
    throw UsageError("--resume: " + path +
                     " is not a batch of these parameters (its header differs); "
                     "remove it to start again");
  }
  const std::string expected = content.substr(0, columns + 1 + std::string(batch_columns()).size());
  // every row kept must be one this batch could have written: the file is untrusted input
  const std::int64_t flights = spec.draws.flights;
  std::size_t at = expected.size(), kept = at;
  std::int64_t line = std::count(content.begin(), content.begin() + std::ptrdiff_t(at), '\n') + 1;
  for (std::size_t end; (end = content.find('\n', at)) != std::string::npos; at = end + 1, ++line) {
    const std::string row = content.substr(at, end - at);
    if (resumed.next_flight >= flights) {
      throw UsageError("--resume: " + path + ":" + std::to_string(line) + ": a row beyond the batch's " +
                       std::to_string(flights) + " flights; remove the file to start again");
    }
    FlightOutcome flight;
    const int bad = check_flight_row(split_fields(row), spec, resumed.next_flight, flight);
    if (bad >= 0) {
      throw UsageError("--resume: " + path + ":" + std::to_string(line) + ": field " + batch_column::names[bad] +
                       " of " + echo(row) + " is not what flight " + std::to_string(resumed.next_flight) +
                       " of this batch can have; remove the file to start again");
    }
    resumed.summary.add(flight.result.summary.rms_position, flight.result.summary.steps, flight.result.diverged,
                        spec.base);
    ++resumed.next_flight;
    kept = end + 1;
  }
  // a row cut by the kill is dropped: that flight is flown again
  if (std::fflush(file) != 0 || ::ftruncate(::fileno(file), static_cast<off_t>(kept)) != 0) {
    throw UsageError("--resume: cannot truncate " + path);
  }
  std::fseek(file, 0, SEEK_END);
  return resumed;
}

}  // namespace quadsmc::sim
