// Fuzz target: the TOML parameter-file reader (toml++ and our key table).
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/options.hpp"
#include "sim/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  quadsmc::sim::SimOptions o = quadsmc::sim::parse_options({});
  try {
    quadsmc::sim::apply_config_text(o, text, "fuzz.toml");
    quadsmc::sim::check_scenario(o);
  } catch (const quadsmc::sim::UsageError&) {
  }
  return 0;
}
