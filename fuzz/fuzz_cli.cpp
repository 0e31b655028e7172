// Fuzz target: quad_sim's command-line parser and scenario checks. Arguments are the input
// split at NUL bytes. Any input must give options or a UsageError: no crash, no UB, no hang.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/options.hpp"
#include "flight/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.emplace_back();
    } else {
      args.back() += static_cast<char>(data[i]);
    }
  }
  for (std::string& a : args) {
    if (a.rfind("--config", 0) == 0) a = "--help";  // no file access from the fuzzer
  }
  try {
    quadsmc::sim::SimOptions o = quadsmc::sim::parse_options(args);
    quadsmc::sim::check_run(o);
    (void)quadsmc::sim::describe_options(o);
  } catch (const quadsmc::sim::UsageError&) {
  }
  return 0;
}
