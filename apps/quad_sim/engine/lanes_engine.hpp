// The batch engine: flights flown in packets of W (the SIMD register's lanes), their plants, rotors
// and RK4 integrated together by a kernel (lanes/), their controllers, references and observers
// run flight by flight. Each flight's result is bit for bit what run_simulation gives it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/lanes/kernel.hpp"
#include "scenario/options.hpp"
#include "flight/simulation.hpp"

namespace quadsmc::sim {

/// An engine's kernels for flights in double and in float; none for the scalar engine.
struct EngineKernels {
  const lanes::Kernel<double>* in_double = nullptr;
  const lanes::Kernel<float>* in_float = nullptr;
  /// Flights per packet in `p` (1: one by one).
  int width(Precision p) const {
    if (p == Precision::single_precision) return in_float ? in_float->width : 1;
    return in_double ? in_double->width : 1;
  }
};

/// The kernels of an engine on this processor. Throws UsageError naming --engine when the
/// processor or the build has not got them.
EngineKernels engine_kernels(Engine engine);

/// "avx2 lanes, 4 flights per packet" (the width for flights of `precision`) or "scalar".
std::string engine_name(const EngineKernels& kernels, Precision precision);

/// Outcome of one flight of a packet: its result, or the UsageError that refused its scenario.
struct PacketFlight {
  RunResult result;
  bool refused = false;
  std::string error;
};

/// Flies up to a kernel's width of flights together; those that cannot share the packet (another
/// precision, step, duration, control rate or plant structure than the first) and all of them
/// when the engine has no kernel fly one by one. `lanes_flown` counts the flights that flew in
/// lanes.
std::vector<PacketFlight> fly_packet(const EngineKernels& kernels, const std::vector<Scenario>& flights,
                                     std::int64_t& lanes_flown);

}  // namespace quadsmc::sim
