// The batch engine's kernels: one RK4 step of the plant for W flights at once, built for one
// instruction set each (kernel_sse2.cpp, kernel_avx2.cpp) and chosen at run time from what the
// processor has. Only plain data crosses this interface, so that no code built for a wider
// instruction set is shared with the rest of the program.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "engine/lanes/plant_fields.hpp"

namespace quadsmc::lanes {

template <class Scalar>
struct Kernel {
  const char* isa;  // "sse2", "avx2"
  int width;        // flights per packet: the register's lanes of Scalar
  /// A packet plant from W flights' values (each for_each_value's order) and their structure.
  void* (*create)(const PlantStructure& structure, const Scalar* const* lane_values);
  void (*destroy)(void* plant);
  /// One RK4 step of dt for every lane, then the projection (rotor speeds >= 0), in place:
  /// state[i] points to lane i's 16 plant-state values, rotor_speed[i] and voltage[i] to its held
  /// command's 4 rotor speeds and 4 voltages.
  void (*step)(const void* plant, Scalar* const* state, const Scalar* const* rotor_speed, const Scalar* const* voltage,
               Scalar dt);
};

/// The kernels built into this program, widest last; nullptr where not built.
const Kernel<double>* sse2_kernel_double();
const Kernel<float>* sse2_kernel_float();
const Kernel<double>* avx2_kernel_double();
const Kernel<float>* avx2_kernel_float();

/// Whether this processor runs the AVX2 kernels.
bool processor_has_avx2();

/// A packet plant, released with its kernel.
template <class Scalar>
class PacketPlant {
 public:
  PacketPlant(const Kernel<Scalar>& kernel, const PlantStructure& structure, const Scalar* const* lane_values)
      : kernel_(&kernel), plant_(kernel.create(structure, lane_values)) {}
  ~PacketPlant() { kernel_->destroy(plant_); }
  PacketPlant(const PacketPlant&) = delete;
  PacketPlant& operator=(const PacketPlant&) = delete;
  void step(Scalar* const* state, const Scalar* const* rotor_speed, const Scalar* const* voltage, Scalar dt) const {
    kernel_->step(plant_, state, rotor_speed, voltage, dt);
  }

 private:
  const Kernel<Scalar>* kernel_;
  void* plant_;
};

}  // namespace quadsmc::lanes
