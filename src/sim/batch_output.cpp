#include "batch_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cinttypes>
#include <sstream>

namespace quadsmc::sim {

const char* batch_columns() {
  return "flight,seed,mass_error,inertia_error,wind_x,wind_y,rms_position,max_position,rms_yaw,max_yaw,"
         "saturation_time,steps,diverged,failure_time\n";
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

void BatchSummary::add(double rms_position, std::int64_t flight_steps, bool flight_diverged, const SimOptions& o) {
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

std::string BatchSummary::text(const SimOptions& o) const {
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

// The comma-separated fields of a row.
std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> out;
  std::string field;
  for (char c : row) {
    if (c == ',') {
      out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

template <class Int>
bool to_integer(const std::string& text, Int& value) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

ResumedBatch resume_batch(std::FILE* file, const std::string& path, const std::vector<std::string>& header,
                          const SimOptions& o) {
  std::rewind(file);
  std::string content;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, file)) > 0;) content.append(buffer, n);
  if (std::ferror(file)) throw UsageError("--resume: cannot read " + path);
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
    throw UsageError("--resume: " + path + " is not a batch of these parameters (its header differs); "
                     "remove it to start again");
  }
  const std::string expected = content.substr(0, columns + 1 + std::string(batch_columns()).size());
  ResumedBatch resumed;
  std::size_t at = expected.size(), kept = at;
  for (std::size_t end; (end = content.find('\n', at)) != std::string::npos; at = end + 1) {
    const std::vector<std::string> f = fields(content.substr(at, end - at));
    std::int64_t index = -1, steps = 0;
    if (f.size() != 14 || !to_integer(f[0], index) || index != resumed.next_flight || !to_integer(f[11], steps) ||
        (f[12] != "0" && f[12] != "1")) {
      throw UsageError("--resume: " + path + ": row " + std::to_string(resumed.next_flight) +
                       " is not a flight row; remove the file to start again");
    }
    resumed.summary.add(parse_number(f[6]), steps, f[12] == "1", o);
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
