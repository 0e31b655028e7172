// Fuzz target: the campaign file reader (quad_sim campaign FILE), which takes files from anywhere.
// Property: any text is a campaign or a UsageError naming what is wrong; nothing else escapes, and
// an accepted campaign has a grid and a flight count within the program's bounds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "campaign/campaign.hpp"
#include "scenario/options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const quadsmc::sim::Campaign c = quadsmc::sim::parse_campaign(text, "fuzz.toml");
    if (c.flights_per_point < 1 || c.points() < 1 || c.flights() < c.points() || c.flights() > std::int64_t(1e12)) {
      std::abort();
    }
  } catch (const quadsmc::sim::UsageError&) {
  }
  return 0;
}
