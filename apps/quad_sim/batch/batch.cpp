#include "batch/batch.hpp"

#include <algorithm>
#include <atomic>
#include <vector>

#include "engine/ordered_pool.hpp"

namespace quadsmc::sim {

Scenario batch_flight_scenario(const BatchSpec& spec, std::int64_t index, FlightOutcome& draws) {
  Random draw(splitmix64(spec.base.seed, std::uint64_t(index)));
  Scenario o = spec.base;
  draws.index = index;
  draws.mass_error = spec.base.mass_error + spec.draws.mass_error_sigma * draw.normal();
  draws.inertia_error = spec.base.inertia_error + spec.draws.inertia_error_sigma * draw.normal();
  draws.wind = spec.base.wind_force;
  draws.wind[0] += spec.draws.wind_sigma * draw.normal();
  draws.wind[1] += spec.draws.wind_sigma * draw.normal();
  // keep the draws physical: a plant with no mass or inertia is not a flight
  draws.mass_error = std::max(draws.mass_error, -0.5);
  draws.inertia_error = std::max(draws.inertia_error, -0.5);
  draws.seed = splitmix64(spec.base.seed ^ 0x5bd1e995ULL, std::uint64_t(index));
  o.mass_error = draws.mass_error;
  o.inertia_error = draws.inertia_error;
  o.wind_force = draws.wind;
  o.seed = draws.seed;
  return o;
}

BatchSpec batch_spec(const SimOptions& options) {
  BatchSpec spec;
  spec.base = options.scenario;
  spec.draws = options.batch;
  spec.threads = static_cast<unsigned>(options.run.threads);
  spec.kernels = engine_kernels(options.run.engine);
  return spec;
}

std::int64_t run_batch(const BatchSpec& spec, std::int64_t first,
                       const std::function<void(const FlightOutcome&)>& finished) {
  std::atomic<std::int64_t> in_lanes{0};
  ordered_parallel_for_blocks(
      first, spec.draws.flights, spec.kernels.width(spec.base.precision), spec.threads,
      [&](std::int64_t begin, std::int64_t end) {
        std::vector<FlightOutcome> out;
        if (spec.cancel != nullptr && spec.cancel->load()) return out;
        std::vector<Scenario> scenarios;
        for (std::int64_t i = begin; i < end; ++i) {
          out.emplace_back();
          scenarios.push_back(batch_flight_scenario(spec, i, out.back()));
        }
        std::int64_t flown_in_lanes = 0;
        const std::vector<PacketFlight> flown = fly_packet(spec.kernels, scenarios, flown_in_lanes);
        in_lanes += flown_in_lanes;
        for (std::size_t i = 0; i < out.size(); ++i) {
          out[i].result = flown[i].result;
          if (flown[i].refused) {  // a draw that made the plant non-physical
            out[i].result.diverged = true;
            out[i].result.failure = flown[i].error;
          }
        }
        return out;
      },
      [&](std::vector<FlightOutcome>&& out) {
        for (const FlightOutcome& f : out) finished(f);
      });
  return in_lanes;
}

}  // namespace quadsmc::sim
