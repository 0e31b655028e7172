// Fuzz target: trajectory options. Whatever options parse, the reference they describe is
// finite over the whole flight (the controller is never handed a NaN setpoint by the sim).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenario/options.hpp"
#include "flight/simulation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const char* const names[] = {"--traj",          "--radius",        "--rate",      "--climb-rate",
                                      "--center",        "--step-offset",   "--step-time", "--waypoints",
                                      "--segment-time",  "--yaw",           "--yaw0",      "--yaw-rate",
                                      "--yaw-amplitude", "--yaw-frequency", "--duration"};
  // input: (name index byte, value bytes up to NUL)*
  std::vector<std::string> args;
  std::size_t i = 0;
  while (i < size) {
    const std::size_t name = data[i++] % (sizeof names / sizeof names[0]);
    std::string value;
    while (i < size && data[i] != 0) value += static_cast<char>(data[i++]);
    ++i;
    args.push_back(names[name]);
    args.push_back(value);
  }
  quadsmc::sim::SimOptions o;
  try {
    o = quadsmc::sim::parse_options(args);
  } catch (const quadsmc::sim::UsageError&) {
    return 0;
  }
  for (int k = 0; k <= 64; ++k) {
    const double t = o.scenario.duration * k / 64.0;
    const quadsmc::Setpoint<double> s = quadsmc::sim::reference_at(o.scenario, t);
    const bool finite = quadsmc::all_finite(s.position) && quadsmc::all_finite(s.velocity) &&
                        quadsmc::all_finite(s.acceleration) && std::isfinite(s.yaw) && std::isfinite(s.yaw_rate) &&
                        std::isfinite(s.yaw_accel);
    if (!finite) std::abort();
  }
  return 0;
}
