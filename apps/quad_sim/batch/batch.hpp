// Monte-Carlo batches: N independent flights of one scenario with seeded draws of mass and
// inertia error, wind and noise seed, on all cores. Each flight's draws depend on the base
// seed and its index only, and the results reach the caller in flight order, so they are the
// same whatever the thread count.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>

#include "engine/lanes_engine.hpp"
#include "flight/simulation.hpp"

namespace quadsmc::sim {

struct BatchSpec {
  Scenario base;                              // base.seed is the batch seed
  BatchDraws draws;                           // how many flights, and the spread of their draws around the base
  unsigned threads = 0;                       // 0: every core
  EngineKernels kernels;                      // engine_kernels(--engine); none: one by one
  const std::atomic<bool>* cancel = nullptr;  // when set and true: no further packet is flown
};

/// The batch the options describe (--batch, --threads, --mc-*, --engine). Throws UsageError for
/// an --engine this processor lacks.
BatchSpec batch_spec(const SimOptions& options);

struct FlightOutcome {
  std::int64_t index = 0;
  std::uint64_t seed = 0;  // the flight's noise seed
  double mass_error = 0, inertia_error = 0;
  Vec3 wind = Vec3::Zero();
  RunResult result;
};

/// The scenario of flight `index` of the batch: pure function of (spec, index).
Scenario batch_flight_scenario(const BatchSpec& spec, std::int64_t index, FlightOutcome& draws);

/// Flies flights first..spec.draws.flights-1, in packets of the kernel's width, and hands each outcome
/// to `finished` in flight order, as soon as it and every flight before it are done (one call at
/// a time, from the workers). Returns how many flew in lanes. Once *spec.cancel is true the
/// packets not yet started are skipped: the flights handed on are still 0, 1, ... in order.
std::int64_t run_batch(const BatchSpec& spec, std::int64_t first,
                       const std::function<void(const FlightOutcome&)>& finished);

}  // namespace quadsmc::sim
