// quad_sim from Python: one flight, a batch or a campaign shard, through the same code as the
// program (apps/quad_sim), so the CSV is the same bytes. Batches and campaigns fly on every core with
// the GIL released; the calling thread wakes every 0.1 s to report progress and to see Ctrl-C,
// which stops the flights not yet started and raises KeyboardInterrupt.
#include <stdio.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "convert.hpp"

#include "batch/batch.hpp"
#include "batch/batch_output.hpp"
#include "campaign/campaign.hpp"
#include "engine/ordered_pool.hpp"
#include "flight/simulation.hpp"

namespace quadsmc::python {

namespace {

using namespace quadsmc::sim;

// Options that say where quad_sim writes or how it shows progress: the caller of the binding
// gets the data and saves it where it wants.
void refuse_program_options(const std::vector<std::string>& args, const char* function) {
  for (const std::string& a : args) {
    for (const char* name : {"--out", "--plot", "--animate", "--animate-speed", "--no-output", "--resume", "--help",
                             "--version", "--progress"}) {
      const std::string n(name);
      if (a == n || a.rfind(n + "=", 0) == 0) {
        throw nb::value_error((std::string(function) + ": " + n.substr(2) +
                               " is quad_sim's, not an option here (the result's save() writes the CSV)")
                                  .c_str());
      }
    }
  }
}

SimOptions parse(const std::vector<std::string>& args, const char* function) {
  refuse_program_options(args, function);
  try {
    SimOptions o = parse_options(args);
    check_run(o);
    return o;
  } catch (const UsageError& e) {
    throw nb::value_error(e.what());
  }
}

// The warnings quad_sim prints before it flies, as Python warnings.
void warn_like_quad_sim(const SimOptions& o) {
  const ScenarioWarnings w = scenario_warnings(o.scenario);
  if (w.vehicle) warn(std::string("vehicle: ") + w.vehicle);
  if (w.gains) warn(std::string("gains: ") + w.gains + " (design_gains designs them from the vehicle)");
}

std::string header_text(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

nb::dict summary_dict(const Summary& s) {
  nb::dict d;
  d["rms_position"] = s.rms_position;
  d["max_position"] = s.max_position;
  d["rms_yaw"] = s.rms_yaw;
  d["max_yaw"] = s.max_yaw;
  d["mean_thrust"] = s.mean_thrust;
  d["rms_torque"] = s.rms_torque;
  d["thrust_variation_rate"] = s.thrust_variation_rate;
  d["saturation_time"] = s.saturation_time;
  d["tilt_limit_time"] = s.tilt_limit_time;
  d["max_tilt"] = s.max_tilt;
  d["fallback_updates"] = s.fallback_updates;
  d["steps"] = s.steps;
  d["rows"] = s.rows;
  return d;
}

nb::dict fly(const std::vector<std::string>& args) {
  const SimOptions o = parse(args, "fly");
  if (o.batch.flights > 0) throw nb::value_error("fly: batch is set: call batch() for a batch of flights");
  warn_like_quad_sim(o);
  char* buffer = nullptr;
  size_t size = 0;
  FILE* csv = open_memstream(&buffer, &size);
  if (csv == nullptr) throw std::bad_alloc();
  RunResult result;
  std::string error;
  {
    nb::gil_scoped_release release;
    try {
      result = write_flight_csv(o, recorded_command(args), csv);
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::fclose(csv);
  }
  nb::bytes text(buffer, size);
  std::free(buffer);
  if (!error.empty()) throw nb::value_error(error.c_str());
  nb::dict d;
  d["csv"] = text;
  d["summary"] = summary_dict(result.summary);
  d["diverged"] = result.diverged;
  d["failure_time"] = result.failure_time;
  d["failure"] = result.failure;
  d["settle_time"] = o.scenario.settle_time;
  return d;
}

// Runs `work` on its own thread with the GIL released; wakes every 0.1 s to call
// progress(done(), total) and to check for Ctrl-C (then sets `cancel`, waits, and raises).
template <class Work, class Done>
void run_interruptible(Work&& work, Done&& done, std::int64_t total, nb::handle progress, std::atomic<bool>& cancel) {
  std::mutex m;
  std::condition_variable finished_cv;
  bool finished = false;
  std::exception_ptr failure;
  bool interrupted = false;
  std::thread runner;
  {
    nb::gil_scoped_release release;
    runner = std::thread([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(m);
      finished = true;
      finished_cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(m);
    while (!finished) {
      finished_cv.wait_for(lock, std::chrono::milliseconds(100));
      if (finished) break;
      lock.unlock();
      {
        nb::gil_scoped_acquire acquire;
        if (!interrupted && PyErr_CheckSignals() != 0) {
          interrupted = true;
          cancel = true;
        }
        if (!interrupted && !progress.is_none()) {
          try {
            progress(done(), total);
          } catch (...) {
            interrupted = true;
            cancel = true;
            failure = std::current_exception();
          }
        }
      }
      lock.lock();
    }
  }
  runner.join();
  if (failure) std::rethrow_exception(failure);
  if (interrupted) throw nb::python_error();  // the KeyboardInterrupt PyErr_CheckSignals set
  if (!progress.is_none()) progress(done(), total);
}

nb::dict batch(const std::vector<std::string>& args, nb::handle progress) {
  const SimOptions o = parse(args, "batch");
  if (o.batch.flights <= 0) throw nb::value_error("batch: batch must be > 0 flights");
  warn_like_quad_sim(o);
  BatchSpec spec;
  try {
    spec = batch_spec(o);
  } catch (const UsageError& e) {
    throw nb::value_error(e.what());
  }
  std::atomic<bool> cancel{false};
  spec.cancel = &cancel;
  std::string text = header_text(provenance_header(o, recorded_command(args))) + batch_columns();
  std::atomic<std::int64_t> done{0};
  std::int64_t steps = 0, in_lanes = 0;
  const auto start = std::chrono::steady_clock::now();
  run_interruptible(
      [&] {
        in_lanes = run_batch(spec, 0, [&](const FlightOutcome& f) {
          text += batch_row(f);
          steps += f.result.summary.steps;
          ++done;
        });
      },
      [&] { return done.load(); }, spec.draws.flights, progress, cancel);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  text += "# complete: " + std::to_string(spec.draws.flights) + " rows\n";
  nb::dict d;
  d["csv"] = nb::bytes(text.data(), text.size());
  d["flights"] = spec.draws.flights;
  d["flight_steps"] = steps;
  d["seconds"] = seconds;
  d["in_lanes"] = in_lanes;
  d["engine"] = engine_name(spec.kernels, spec.base.precision);
  return d;
}

nb::dict campaign(const std::string& file, std::int64_t shard, std::int64_t shards, std::int64_t threads,
                  const std::string& engine, nb::handle progress) {
  Campaign c;
  EngineKernels kernels;
  try {
    c = read_campaign(file);
    kernels = engine_kernels(parse_options({"--engine", engine}).run.engine);
  } catch (const UsageError& e) {
    throw nb::value_error(e.what());
  }
  if (!(shards >= 1 && shard >= 0 && shard < shards)) {
    throw nb::value_error(("campaign: shard must be in [0, shards - 1] with shards >= 1, got " + std::to_string(shard) +
                           " of " + std::to_string(shards))
                              .c_str());
  }
  if (threads < 0) throw nb::value_error("campaign: threads must be >= 0 (0: every core)");
  const std::int64_t begin = shard_begin(c.flights(), shard, shards), end = shard_begin(c.flights(), shard + 1, shards);
  std::vector<std::string> header = campaign_header(c);
  header.push_back("# shard " + std::to_string(shard) + "/" + std::to_string(shards) + ": flights " +
                   std::to_string(begin) + " to " + std::to_string(end - 1));
  header.push_back("# file: " + file);
  std::string text = header_text(header) + campaign_columns(c);
  std::atomic<bool> cancel{false};
  std::atomic<std::int64_t> done{0};
  run_interruptible(
      [&] {
        ordered_parallel_for_blocks(
            begin, end, kernels.width(c.base.scenario.precision), unsigned(threads),
            [&](std::int64_t first, std::int64_t last) {
              std::vector<CampaignFlight> packet;
              if (cancel) return packet;
              for (std::int64_t j = first; j < last; ++j) packet.push_back(campaign_flight(c, j));
              fly_campaign_packet(c, packet, kernels);
              return packet;
            },
            [&](std::vector<CampaignFlight>&& packet) {
              for (const CampaignFlight& f : packet) {
                text += campaign_row(f);
                ++done;
              }
            });
      },
      [&] { return done.load(); }, end - begin, progress, cancel);
  text += "# complete: " + std::to_string(end - begin) + " rows\n";
  nb::dict d;
  d["csv"] = nb::bytes(text.data(), text.size());
  d["flights"] = end - begin;
  return d;
}

}  // namespace

void bind_sim(nb::module_& m) {
  m.def("_fly", &fly, nb::arg("args"));
  m.def("_batch", &batch, nb::arg("args"), nb::arg("progress") = nb::none());
  m.def("_campaign", &campaign, nb::arg("file"), nb::arg("shard") = 0, nb::arg("shards") = 1, nb::arg("threads") = 0,
        nb::arg("engine") = "auto", nb::arg("progress") = nb::none());
  m.def("_quad_sim_help", &help_text);
}

}  // namespace quadsmc::python
