#include "batch.hpp"

#include <algorithm>

#include "ordered_pool.hpp"

namespace quadsmc::sim {

SimOptions batch_flight_options(const BatchSpec& spec, std::int64_t index, FlightOutcome& draws) {
  Random draw(splitmix64(spec.base.seed, std::uint64_t(index)));
  SimOptions o = spec.base;
  draws.index = index;
  draws.mass_error = spec.base.mass_error + spec.mass_error_sigma * draw.normal();
  draws.inertia_error = spec.base.inertia_error + spec.inertia_error_sigma * draw.normal();
  draws.wind = spec.base.wind_force;
  draws.wind[0] += spec.wind_sigma * draw.normal();
  draws.wind[1] += spec.wind_sigma * draw.normal();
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

void run_batch(const BatchSpec& spec, std::int64_t first, const std::function<void(const FlightOutcome&)>& finished) {
  ordered_parallel_for(
      first, spec.flights, spec.threads,
      [&](std::int64_t i) {
        FlightOutcome out;
        const SimOptions o = batch_flight_options(spec, i, out);
        try {
          out.result = run_simulation(o, nullptr);
        } catch (const UsageError& e) {  // a draw that made the plant non-physical
          out.result.diverged = true;
          out.result.failure = e.what();
        }
        return out;
      },
      [&](FlightOutcome&& out) { finished(out); });
}

}  // namespace quadsmc::sim
