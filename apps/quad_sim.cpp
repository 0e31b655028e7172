// quad_sim: flies a quadrotor under sliding-mode control and writes the trajectory.
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "../src/sim/batch.hpp"
#include "../src/sim/campaign.hpp"
#include "../src/sim/batch_output.hpp"
#include "../src/sim/options.hpp"
#include "../src/sim/output_file.hpp"
#include "../src/sim/plot.hpp"
#include "../src/sim/simulation.hpp"

namespace {


using namespace quadsmc::sim;

// The single-run figures' titles name the vehicle, the path, the plant and the control rate;
// the rotor panel shows voltages only where the rotors are DC motors.
RunFigureLabels figure_labels(const SimOptions& o) {
  const std::string& preset = o.vehicle_preset;
  const std::string vehicle = preset == "crazyflie"     ? "Crazyflie 2.x"
                              : preset == "hummingbird" ? "0.68 kg X (Hummingbird)"
                                                        : "paper vehicle";
  const std::string plant = o.plant == quadsmc::PlantModel::paper ? "paper model" : "rigid body";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g Hz", o.control_rate);
  RunFigureLabels labels;
  labels.title = vehicle + ", " + trajectory_name(o.trajectory) + ", " + plant + ", " + rate;
  labels.voltages = o.rotors == quadsmc::RotorModel::dc_motor;
  labels.rotor_speed_max = o.vehicle.rotor.speed_max;
  labels.thrust_coeff = o.vehicle.rotor.thrust_coeff;
  return labels;
}

constexpr int kExitDone = 0, kExitError = 1, kExitUsage = 2, kExitDiverged = 3;

// "dir/name.csv" -> "dir/name.FAILED.csv"; other names get ".FAILED" appended.
std::string failed_name(const std::string& path) {
  const std::string ext = ".csv";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return path.substr(0, path.size() - ext.size()) + ".FAILED.csv";
  }
  return path + ".FAILED";
}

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
  if (!options.no_output) {
    output.open(default_output_path(options), "--out", options.resume);
    output.keep_when_failed();  // its finished flights resume
    if (options.resume) {
      resumed = resume_batch(output.file(), output.written_path(), header, options);
    } else {
      write_lines(output.file(), header);
      std::fputs(batch_columns(), output.file());
    }
    // a batch's temporary is kept on a signal: it holds finished flights to resume from
    if (output.is_replaced_atomically()) remove_on_signal(output.written_path(), true);
  }
  std::FILE* const csv = output.file();
  const bool show = options.progress || ::isatty(2);
  const std::int64_t step = std::max<std::int64_t>(1, spec.flights / 100);
  BatchSummary summary = resumed.summary;
  std::int64_t flown_steps = 0;
  auto last_flush = std::chrono::steady_clock::now();
  const auto start = last_flush;
  // a write error (a full disk) stops the batch: caught on whichever worker wrote, raised once
  // the workers have stopped; the flights written so far stay for --resume
  std::atomic<bool> stop{false};
  std::exception_ptr write_error;
  spec.cancel = &stop;
  const std::int64_t in_lanes = run_batch(spec, resumed.next_flight, [&](const FlightOutcome& f) {
    if (write_error) return;
    summary.add(f.result.summary.rms_position, f.result.summary.steps, f.result.diverged, options);
    flown_steps += f.result.summary.steps;
    if (csv != nullptr) {
      try {
        output.write(batch_row(f));
        const auto now = std::chrono::steady_clock::now();
        if (now - last_flush > std::chrono::milliseconds(500)) {  // a kill loses at most half a second of flights
          output.flush();
          last_flush = now;
        }
      } catch (const OutputError&) {
        write_error = std::current_exception();
        stop = true;
        return;
      }
    }
    if (show && (summary.flights % step == 0 || summary.flights == spec.flights)) {
      std::fprintf(stderr, "\r  batch: %" PRId64 " / %" PRId64 " flights", summary.flights, spec.flights);
    }
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show) std::fputc('\n', stderr);
  if (write_error) std::rethrow_exception(write_error);
  if (csv != nullptr) {
    std::fprintf(csv, "# complete: %" PRId64 " rows\n", spec.flights);
    output.commit(output.target());
  }
  std::fputs(summary.text(options).c_str(), stderr);
  if (resumed.next_flight > 0) {
    std::fprintf(stderr, "  resumed: %" PRId64 " flights were kept, %" PRId64 " flown now\n", resumed.next_flight,
                 spec.flights - resumed.next_flight);
  }
  std::fprintf(stderr, "  %" PRId64 " flight-steps in %.3f s: %.4g flight-steps/s\n", flown_steps, seconds,
               seconds > 0 ? double(flown_steps) / seconds : 0.0);
  std::fprintf(stderr, "  engine: %s (%" PRId64 " of %" PRId64 " flights flown in lanes)\n",
               engine_name(spec.kernels, options.precision).c_str(), in_lanes, spec.flights - resumed.next_flight);
  if (csv != nullptr && !output.to_stdout()) std::fprintf(stderr, "  wrote %s\n", output.target().c_str());
  return kExitDone;
}

int run_flight(const SimOptions& options, const std::string& command_line) {
  OutputFile output;
  if (!options.no_output) output.open(default_output_path(options), "--out");
  std::FILE* const csv = output.file();
  RunResult result;
  if (csv != nullptr) {
    result = write_flight_csv(options, command_line, csv);
  } else {
    result = run_simulation(options, nullptr);
  }
  std::fputs(summary_text(options, result).c_str(), stderr);
  if (csv != nullptr) {
    const bool replaced = output.is_replaced_atomically();
    const std::string final_path = result.diverged && replaced ? failed_name(output.target()) : output.target();
    output.commit(final_path);
    if (!output.to_stdout()) {
      std::fprintf(stderr, "  %s %s (%lld rows)\n", result.diverged ? "rows up to the failure kept in" : "wrote",
                   final_path.c_str(), static_cast<long long>(result.summary.rows));
    }
  }
  if (result.diverged) {
    const bool lost = result.failure.rfind("tracking lost", 0) == 0;
    std::fprintf(stderr, lost ? "quad_sim: tracking lost at t = %s s: %s\n" : "quad_sim: the flight diverged at t = %s s: %s\n",
                 format_number(result.failure_time).c_str(), lost ? result.failure.c_str() + 15 : result.failure.c_str());
    return kExitDiverged;
  }
  if (!options.plot_dir.empty()) {
    try {
      for (const std::string& png : render_plots(output.target(), options.plot_dir, figure_labels(options))) {
        std::fprintf(stderr, "  plotted %s\n", png.c_str());
      }
    } catch (const std::runtime_error& e) {
      std::fprintf(stderr, "quad_sim: %s\n", e.what());
      return kExitError;
    }
  }
  return kExitDone;
}

int run(const std::vector<std::string>& args) {
  remove_on_signal("", false);  // a signal before any output exists: 128 + its number, nothing to remove
  SimOptions options;
  try {
    options = parse_options(args);
    if (options.help || options.version) {
      if (options.help) std::fputs(help_text().c_str(), stdout);
      if (options.version) std::printf("quad_sim %s (quadsmc %s)\n", QUADSMC_VERSION_STRING, QUADSMC_VERSION_STRING);
      if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return kExitDone;
      std::fprintf(stderr, "quad_sim: writing standard output failed: %s\n", std::strerror(errno));
      return kExitError;
    }
    check_scenario(options);
    if (const char* w = quadsmc::warning(options.vehicle)) std::fprintf(stderr, "quad_sim: warning: vehicle: %s\n", w);
    if (options.vehicle_preset != "paper" || options.design_gains) {  // the paper's gains are the paper's
      quadsmc::DesignSpec<double> spec;
      spec.control_rate = options.control_rate;
      spec.budget = options.budget;
      if (const char* w = quadsmc::check_design(options.vehicle, options.controller, spec)) {
        std::fprintf(stderr, "quad_sim: warning: gains: %s (--design-gains designs them from the vehicle)\n", w);
      }
    }
    const std::string command_line = recorded_command(args);
    return options.batch_flights > 0 ? run_batch_mode(options, command_line) : run_flight(options, command_line);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "quad_sim: %s\n", e.what());
    return kExitUsage;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "quad_sim: %s\n", e.what());
    return kExitError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    // the campaign subcommands; everything else is one flight or a batch
    if (!args.empty() && args[0] == "campaign") return quadsmc::sim::campaign_main({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "merge") return quadsmc::sim::merge_main({args.begin() + 1, args.end()});
    return run(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quad_sim: internal error: %s\n", e.what());
    return kExitError;
  }
}
