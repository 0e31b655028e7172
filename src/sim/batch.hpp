// Monte-Carlo batches: N independent flights of one scenario with seeded draws of mass and
// inertia error, wind and noise seed, on all cores. Each flight's draws depend on the base
// seed and its index only, so the results are the same whatever the thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "simulation.hpp"

namespace quadsmc::sim {

struct BatchSpec {
  SimOptions base;                  // the scenario; base.seed is the batch seed
  std::int64_t flights = 1;
  unsigned threads = 0;             // 0: every core
  double mass_error_sigma = 0;      // standard deviation of the relative mass error
  double inertia_error_sigma = 0;   // ... of the relative inertia error
  double wind_sigma = 0;            // ... of each horizontal wind force component (N)
};

struct FlightOutcome {
  std::int64_t index = 0;
  std::uint64_t seed = 0;           // the flight's noise seed
  double mass_error = 0, inertia_error = 0;
  Vec3 wind = Vec3::Zero();
  RunResult result;
};

/// The options of flight `index` of the batch: pure function of (spec, index).
SimOptions batch_flight_options(const BatchSpec& spec, std::int64_t index, FlightOutcome& draws);

/// Flies every flight; `progress(done)` is called from the workers (keep it cheap and thread-safe).
std::vector<FlightOutcome> run_batch(const BatchSpec& spec, const std::function<void(std::int64_t)>& progress = {});

}  // namespace quadsmc::sim
