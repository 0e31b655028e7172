// quad_sim: flies the paper's quadrotor under sliding-mode control and writes the trajectory.
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "../src/sim/batch.hpp"
#include "../src/sim/options.hpp"
#include "../src/sim/plot.hpp"
#include "../src/sim/simulation.hpp"

namespace {

using namespace quadsmc::sim;

constexpr int kExitDone = 0, kExitError = 1, kExitUsage = 2, kExitDiverged = 3;

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=.,/:+;") ==
                        std::string::npos && s.find(';') == std::string::npos) {
    return s;
  }
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// "dir/name.csv" -> "dir/name.FAILED.csv"; other names get ".FAILED" appended.
std::string failed_name(const std::string& path) {
  const std::string ext = ".csv";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return path.substr(0, path.size() - ext.size()) + ".FAILED.csv";
  }
  return path + ".FAILED";
}

// Where a run's CSV goes: a temporary next to PATH, renamed only once complete, so a failed
// run leaves no file that looks complete (the destructor removes an uncommitted temporary);
// or standard output for "-".
class CsvOutput {
 public:
  CsvOutput() = default;
  CsvOutput(const CsvOutput&) = delete;
  CsvOutput& operator=(const CsvOutput&) = delete;
  ~CsvOutput() {
    if (file_ != nullptr && file_ != stdout) {
      std::fclose(file_);
      std::remove(temporary_.c_str());
    }
  }

  /// False, with a message naming --out, when the file cannot be created.
  bool open(const std::string& path) {
    if (path == "-") {
      file_ = stdout;
      return true;
    }
    temporary_ = path + ".partial-" + std::to_string(::getpid());
    file_ = std::fopen(temporary_.c_str(), "w");
    if (file_ == nullptr) std::fprintf(stderr, "quad_sim: --out: cannot write %s: %s\n", path.c_str(), std::strerror(errno));
    return file_ != nullptr;
  }
  std::FILE* file() const { return file_; }
  bool to_stdout() const { return file_ == stdout; }

  /// Flushes and moves the file to `final_path`; false, with a message, when anything failed.
  bool commit(const std::string& final_path) {
    const bool write_error = std::ferror(file_) != 0 || std::fflush(file_) != 0;
    if (file_ == stdout) {
      file_ = nullptr;
      return !write_error;
    }
    const bool close_error = std::fclose(file_) != 0;
    file_ = nullptr;
    const char* failure = nullptr;
    if (write_error || close_error) {
      failure = "writing";
    } else if (std::rename(temporary_.c_str(), final_path.c_str()) != 0) {
      failure = "renaming";
    }
    if (failure == nullptr) return true;
    std::fprintf(stderr, "quad_sim: --out: %s %s failed: %s\n", failure, final_path.c_str(), std::strerror(errno));
    std::remove(temporary_.c_str());
    return false;
  }

 private:
  std::string temporary_;
  std::FILE* file_ = nullptr;
};

// Batch mode: one summary row per flight, then the aggregate and the throughput on stderr.
int run_batch_mode(const SimOptions& options, const std::string& command_line) {
  BatchSpec spec;
  spec.base = options;
  spec.flights = options.batch_flights;
  spec.threads = static_cast<unsigned>(options.threads);
  spec.mass_error_sigma = options.mc_mass_error;
  spec.inertia_error_sigma = options.mc_inertia_error;
  spec.wind_sigma = options.mc_wind;
  const std::string path = default_output_path(options);
  CsvOutput output;
  if (!options.no_output && !output.open(path)) return kExitUsage;
  std::FILE* const csv = output.file();
  const bool show = options.progress || ::isatty(2);
  const std::int64_t step = std::max<std::int64_t>(1, spec.flights / 100);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<FlightOutcome> outcomes = run_batch(spec, [&](std::int64_t done) {
    if (show && (done % step == 0 || done == spec.flights)) {
      std::fprintf(stderr, "\r  batch: %" PRId64 " / %" PRId64 " flights", done, spec.flights);
    }
  });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show) std::fputc('\n', stderr);
  std::int64_t diverged = 0, steps = 0, error_samples = 0;
  double worst = 0, sum = 0;
  for (const FlightOutcome& f : outcomes) {
    steps += f.result.summary.steps;
    error_samples += f.result.summary.error_samples;
    if (f.result.diverged) {
      ++diverged;
    } else {
      worst = std::max(worst, f.result.summary.rms_position);
      sum += f.result.summary.rms_position;
    }
  }
  if (csv != nullptr) {
    for (const std::string& line : provenance_header(options, command_line)) std::fprintf(csv, "%s\n", line.c_str());
    std::fputs("flight,seed,mass_error,inertia_error,wind_x,wind_y,rms_position,max_position,rms_yaw,max_yaw,"
               "saturation_time,steps,diverged,failure_time\n", csv);
    for (const FlightOutcome& f : outcomes) {
      const Summary& m = f.result.summary;
      std::fprintf(csv, "%" PRId64 ",%" PRIu64, f.index, f.seed);
      for (double v : {f.mass_error, f.inertia_error, f.wind[0], f.wind[1], m.rms_position, m.max_position, m.rms_yaw,
                       m.max_yaw, m.saturation_time}) {
        std::fprintf(csv, ",%s", format_number(v).c_str());
      }
      std::fprintf(csv, ",%" PRId64 ",%d,%s\n", m.steps, f.result.diverged ? 1 : 0,
                   format_number(f.result.diverged ? f.result.failure_time : 0.0).c_str());
    }
    std::fprintf(csv, "# complete: %" PRId64 " rows\n", spec.flights);
    if (!output.commit(path)) return kExitError;
  }
  const std::int64_t kept = spec.flights - diverged;
  if (error_samples > 0) {
    std::fprintf(stderr, "quad_sim: batch of %" PRId64 " flights: %" PRId64 " diverged; RMS position error (t >= %s s) mean %s m, worst %s m\n",
                 spec.flights, diverged, format_number(options.settle_time).c_str(),
                 format_number(kept ? sum / double(kept) : 0.0).c_str(), format_number(worst).c_str());
  } else {  // a 0 here would read as perfect tracking
    std::fprintf(stderr, "quad_sim: batch of %" PRId64 " flights: %" PRId64 " diverged; position error: none measured, "
                 "the flights end before --settle-time %s s\n",
                 spec.flights, diverged, format_number(options.settle_time).c_str());
  }
  std::fprintf(stderr, "  %" PRId64 " flight-steps in %.3f s: %.4g flight-steps/s\n", steps, seconds,
               seconds > 0 ? double(steps) / seconds : 0.0);
  if (csv != nullptr && path != "-") std::fprintf(stderr, "  wrote %s\n", path.c_str());
  return kExitDone;
}

int run(const std::vector<std::string>& args) {
  SimOptions options;
  try {
    options = parse_options(args);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "quad_sim: %s\n", e.what());
    return kExitUsage;
  }
  if (options.help) {
    std::fputs(help_text().c_str(), stdout);
    return kExitDone;
  }
  if (options.version) {
    std::printf("quad_sim %s (quadsmc %s)\n", QUADSMC_VERSION_STRING, QUADSMC_VERSION_STRING);
    return kExitDone;
  }
  try {
    check_scenario(options);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "quad_sim: %s\n", e.what());
    return kExitUsage;
  }

  std::string command_line = "quad_sim";
  for (const std::string& a : args) command_line += " " + shell_quote(a);
  if (options.batch_flights > 0) return run_batch_mode(options, command_line);
  const std::string path = default_output_path(options);
  CsvOutput output;
  if (!options.no_output && !output.open(path)) return kExitUsage;
  std::FILE* const csv = output.file();
  RunResult result;
  if (csv != nullptr) {
    for (const std::string& line : provenance_header(options, command_line)) std::fprintf(csv, "%s\n", line.c_str());
    const auto& columns = csv_columns();
    for (std::size_t i = 0; i < columns.size(); ++i) std::fprintf(csv, "%s%s", i ? "," : "", columns[i].c_str());
    std::fputc('\n', csv);
  }
  try {
    result = run_simulation(options, csv);
  } catch (const UsageError& e) {  // the destructor of output removes the temporary
    std::fprintf(stderr, "quad_sim: %s\n", e.what());
    return kExitUsage;
  }
  const std::string summary = summary_text(options, result);
  std::fputs(summary.c_str(), stderr);
  if (csv != nullptr) {
    // The last line says the file is complete (or not): a reader can check it.
    if (result.diverged) {
      std::fprintf(csv, "# FAILED at t = %s s: %s\n", format_number(result.failure_time).c_str(), result.failure.c_str());
    } else {
      std::fprintf(csv, "# complete: %lld rows\n", static_cast<long long>(result.summary.rows));
    }
    const bool to_stdout = output.to_stdout();
    const std::string final_path = result.diverged && !to_stdout ? failed_name(path) : path;
    if (!output.commit(final_path)) return kExitError;
    if (!to_stdout) {
      std::fprintf(stderr, "  %s %s (%lld rows)\n", result.diverged ? "rows up to the failure kept in" : "wrote",
                   final_path.c_str(), static_cast<long long>(result.summary.rows));
    }
  }
  if (result.diverged) {
    std::fprintf(stderr, "quad_sim: the flight diverged at t = %s s: %s\n", format_number(result.failure_time).c_str(),
                 result.failure.c_str());
    return kExitDiverged;
  }
  if (!options.plot_dir.empty()) {
    try {
      for (const std::string& png : render_plots(path, options.plot_dir)) std::fprintf(stderr, "  plotted %s\n", png.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "quad_sim: %s\n", e.what());
      return kExitError;
    }
  }
  return kExitDone;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quad_sim: internal error: %s\n", e.what());
    return kExitError;
  }
}
