// Fuzz target: the TOML parameter-file reader (toml++, our key table and its type rules).
// Property: whatever a file sets, the parameters quad_sim then records (its provenance, TOML)
// read back through the same rules to the same parameters.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenario/options.hpp"
#include "flight/simulation.hpp"

namespace {
std::string as_toml(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  quadsmc::sim::SimOptions o = quadsmc::sim::parse_options({});
  try {
    quadsmc::sim::apply_config_text(o, text, "fuzz.toml");
  } catch (const quadsmc::sim::UsageError&) {
    return 0;
  }
  const std::vector<std::string> recorded = quadsmc::sim::describe_options(o);
  quadsmc::sim::SimOptions again = quadsmc::sim::parse_options({});
  try {
    quadsmc::sim::apply_config_text(again, as_toml(recorded), "recorded.toml");
  } catch (const quadsmc::sim::UsageError&) {
    std::abort();  // quad_sim recorded parameters its own reader refuses
  }
  if (quadsmc::sim::describe_options(again) != recorded) std::abort();
  try {
    quadsmc::sim::check_run(o);
  } catch (const quadsmc::sim::UsageError&) {
  }
  return 0;
}
