// The packet plant behind a kernel: the plant of plant.hpp, RK4 and the projection instantiated on
// packs of W flights (pack.hpp). Included once per instruction set, by kernel_<isa>.cpp only.
#pragma once

#include <new>

#include <quadsmc/model/plant.hpp>
#include <quadsmc/sim/rk4.hpp>

#include "engine/lanes/kernel.hpp"
#include "engine/lanes/pack.hpp"

namespace quadsmc::lanes {

template <class T, int W, class Isa>
struct PacketPlantOf {
  using P = Pack<T, W, Isa>;
  PlantConfig<P> config;
  quadsmc::detail::BodyConstants<P> constants;
  bool aerodynamics_active;

  PacketPlantOf(const PlantStructure& structure, const T* const* lane_values)
      : aerodynamics_active(structure.aerodynamics_active) {
    int n = 0;
    for_each_value(config, constants, [&](P& value) {
      for (int lane = 0; lane < W; ++lane) value.set(lane, lane_values[lane][n]);
      ++n;
    });
    apply_structure(structure, config, constants);
  }

  // flatten: the plant's templates, inlined into one body per packet step (not in instrumented
  // builds, where it takes the compiler minutes)
#if defined(__GNUC__) && !defined(QUADSMC_INSTRUMENTED)
  __attribute__((flatten))
#endif
  void
  step(T* const* state, const T* const* rotor_speed, const T* const* voltage, T dt) const {
    PlantState<P> x;
    ActuatorCommand<P> command;
    for (int i = 0; i < StateIndex::plant_size; ++i) {
      for (int lane = 0; lane < W; ++lane) x[i].set(lane, state[lane][i]);
    }
    for (int i = 0; i < 4; ++i) {
      for (int lane = 0; lane < W; ++lane) {
        command.rotor_speed[i].set(lane, rotor_speed[lane][i]);
        command.voltage[i].set(lane, voltage[lane][i]);
      }
    }
    // the loop's step (sim/loop.hpp): x = project(rk4_step(f(., ., hold), t, x, dt))
    const auto f = [&](const P&, const PlantState<P>& y) {
      return quadsmc::detail::plant_derivative(config, constants, y, command, aerodynamics_active);
    };
    const PlantState<P> next = project_plant_state(rk4_step(f, P(0), x, P(dt)));
    for (int i = 0; i < StateIndex::plant_size; ++i) {
      for (int lane = 0; lane < W; ++lane) state[lane][i] = next[i][lane];
    }
  }
};

template <class T, int W, class Isa>
Kernel<T> make_kernel(const char* isa) {
  using Plant = PacketPlantOf<T, W, Isa>;
  Kernel<T> k;
  k.isa = isa;
  k.width = W;
  k.create = [](const PlantStructure& s, const T* const* values) -> void* { return new Plant(s, values); };
  k.destroy = [](void* p) { delete static_cast<Plant*>(p); };
  k.step = [](const void* p, T* const* state, const T* const* rotor_speed, const T* const* voltage, T dt) {
    static_cast<const Plant*>(p)->step(state, rotor_speed, voltage, dt);
  };
  return k;
}

}  // namespace quadsmc::lanes
