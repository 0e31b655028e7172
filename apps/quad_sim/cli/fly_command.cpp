// quad_sim [OPTIONS]: one flight written as a CSV (and its figures), or a batch of flights as
// one row each, resumable.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "batch/batch.hpp"
#include "batch/batch_output.hpp"
#include "cli/commands.hpp"
#include "cli/flight_output.hpp"
#include "cli/row_stream.hpp"
#include "cli/run_command.hpp"
#include "flight/simulation.hpp"
#include "io/output_file.hpp"
#include "scenario/options.hpp"

namespace quadsmc::sim {

namespace {

void write_lines(std::FILE* f, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) std::fprintf(f, "%s\n", line.c_str());
}

// Batch mode: one row per flight, written in flight order as flights finish (a killed batch
// keeps them, and --resume completes it), then the summary and the throughput on stderr.
int run_batch_mode(const SimOptions& options, const std::string& command_line) {
  BatchSpec spec = batch_spec(options);  // before any file is opened: an --engine it lacks is refused
  const std::vector<std::string> header = provenance_header(options, command_line);
  OutputFile output;
  ResumedBatch resumed;
  if (!options.run.no_output) {
    output.open(default_output_path(options), "--out", options.run.resume);
    output.keep_when_failed();  // its finished flights resume
    if (options.run.resume) {
      resumed = resume_batch(output.file(), output.written_path(), header, spec);
    } else {
      write_lines(output.file(), header);
      std::fputs(batch_columns().c_str(), output.file());
    }
    // a batch's temporary is kept on a signal: it holds finished flights to resume from
    if (output.is_replaced_atomically()) remove_on_signal(output.written_path(), true);
  }
  const bool writes_csv = output.file() != nullptr;
  RowStream rows(output, options.run.progress || ::isatty(2));
  BatchSummary summary = resumed.summary;
  std::int64_t flown_steps = 0;
  spec.cancel = rows.cancel();
  const std::int64_t in_lanes = run_batch(spec, resumed.next_flight, [&](const FlightOutcome& f) {
    if (!rows.write(batch_row(f))) return;
    summary.add(f.result.summary.rms_position, f.result.summary.steps, f.result.diverged, spec.base);
    flown_steps += f.result.summary.steps;
    rows.progress(summary.flights == spec.draws.flights, [&] {
      return "batch: " + std::to_string(summary.flights) + " / " + std::to_string(spec.draws.flights) + " flights";
    });
  });
  const double seconds = rows.seconds();
  rows.finish(spec.draws.flights);
  std::fputs(summary.text(spec.base).c_str(), stderr);
  if (resumed.next_flight > 0) {
    std::fprintf(stderr, "  resumed: %" PRId64 " flights were kept, %" PRId64 " flown now\n", resumed.next_flight,
                 spec.draws.flights - resumed.next_flight);
  }
  std::fprintf(stderr, "  %" PRId64 " flight-steps in %.3f s: %.4g flight-steps/s\n", flown_steps, seconds,
               seconds > 0 ? double(flown_steps) / seconds : 0.0);
  std::fprintf(stderr, "  engine: %s (%" PRId64 " of %" PRId64 " flights flown in lanes)\n",
               engine_name(spec.kernels, spec.base.precision).c_str(), in_lanes,
               spec.draws.flights - resumed.next_flight);
  if (writes_csv) std::fprintf(stderr, "  wrote %s\n", output.target().c_str());
  return kExitDone;
}

}  // namespace

int fly_command(const std::vector<std::string>& args) {
  remove_on_signal("", false);  // a signal before any output exists: 128 + its number, nothing to remove
  return run_command("quad_sim", [&] {
    const SimOptions options = parse_options(args);
    if (options.run.help || options.run.version) {
      const std::string version = "quad_sim " QUADSMC_VERSION_STRING " (quadsmc " QUADSMC_VERSION_STRING ")\n";
      return write_to_stdout("quad_sim", (options.run.help ? help_text() : "") + (options.run.version ? version : ""));
    }
    check_run(options);
    const ScenarioWarnings w = scenario_warnings(options.scenario);
    if (w.vehicle) std::fprintf(stderr, "quad_sim: warning: vehicle: %s\n", w.vehicle);
    if (w.gains)
      std::fprintf(stderr, "quad_sim: warning: gains: %s (--design-gains designs them from the vehicle)\n", w.gains);
    const std::string command_line = recorded_command(args);
    return options.batch.flights > 0 ? run_batch_mode(options, command_line)
                                     : write_flight(options, command_line, "quad_sim");
  });
}

}  // namespace quadsmc::sim
