// The batch engine: flights flown in packets of W (the SIMD register's lanes), their plants, rotors
// and RK4 integrated together by a kernel (lanes/), their controllers, references and observers
// run flight by flight. Each flight's result is bit for bit what run_simulation gives it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lanes/kernel.hpp"
#include "options.hpp"
#include "simulation.hpp"

namespace quadsmc::sim {

/// The kernel of an engine on this processor, nullptr for scalar. Throws UsageError naming
/// --engine when the processor or the build has not got it.
const lanes::Kernel<double>* engine_kernel(Engine engine);

/// "avx2 lanes, 4 flights per packet" or "scalar".
std::string engine_name(const lanes::Kernel<double>* kernel);

/// Outcome of one flight of a packet: its result, or the UsageError that refused its scenario.
struct PacketFlight {
  RunResult result;
  bool refused = false;
  std::string error;
};

/// Flies up to kernel.width flights together; those that cannot share the packet (another step,
/// duration, control rate or plant structure than the first) and all of them when `kernel` is
/// null fly one by one. `lanes_flown` counts the flights that flew in lanes.
std::vector<PacketFlight> fly_packet(const lanes::Kernel<double>* kernel, const std::vector<SimOptions>& flights,
                                     std::int64_t& lanes_flown);

}  // namespace quadsmc::sim
