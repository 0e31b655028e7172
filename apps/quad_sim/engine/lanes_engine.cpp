#include "engine/lanes_engine.hpp"

#include <algorithm>
#include <memory>

#include "flight/flight.hpp"

namespace quadsmc::sim {

EngineKernels engine_kernels(Engine engine) {
  const bool avx2 = lanes::avx2_kernel_double() != nullptr && lanes::processor_has_avx2();
  switch (engine) {
    case Engine::scalar: return {};
    case Engine::sse2: return {lanes::sse2_kernel_double(), lanes::sse2_kernel_float()};
    case Engine::avx2:
      if (lanes::avx2_kernel_double() == nullptr) {
        throw UsageError(
            "--engine avx2: this quad_sim was built without the AVX2 kernels (valid here: auto, scalar, sse2)");
      }
      if (!avx2) throw UsageError("--engine avx2: this processor has no AVX2 (valid here: auto, scalar, sse2)");
      return {lanes::avx2_kernel_double(), lanes::avx2_kernel_float()};
    case Engine::automatic: break;
  }
  return avx2 ? engine_kernels(Engine::avx2) : engine_kernels(Engine::sse2);
}

std::string engine_name(const EngineKernels& kernels, Precision precision) {
  if (kernels.in_double == nullptr) return "scalar";
  return std::string(kernels.in_double->isa) + " lanes, " + std::to_string(kernels.width(precision)) +
         " flights per packet";
}

namespace {

template <class Scalar>
struct Lane {
  std::unique_ptr<Flight<Scalar>> flight;
  lanes::PlantStructure structure;  // its plant's code paths
  std::vector<Scalar> values;       // its plant's numbers, in for_each_value's order
  PlantState<Scalar> state;
  typename Flight<Scalar>::Steps::Hold hold;
  LoopResult<PlantState<Scalar>> end;
  bool flying = true;
};

template <class Scalar>
bool same_loop(const LoopConfig<Scalar>& a, const LoopConfig<Scalar>& b) {
  return exactly(a.t0, b.t0) && exactly(a.dt, b.dt) && a.steps == b.steps && a.control_every == b.control_every;
}

// Sets a lane's flight up, with its plant's structure and numbers.
template <class Scalar>
void set_up(Lane<Scalar>& lane, const Scenario& o) {
  lane.flight = std::make_unique<Flight<Scalar>>(o, nullptr);
  PlantConfig<Scalar> config = lane.flight->plant().config();
  detail::BodyConstants<Scalar> constants = detail::BodyConstants<Scalar>::from(config.vehicle);
  lanes::for_each_value(config, constants, [&](Scalar& v) { lane.values.push_back(v); });
  lane.structure = lanes::plant_structure(config, constants);
}

// run_fixed_step (sim/loop.hpp) for every lane at once: the same control ticks, observers and
// stops, each lane's RK4 step taken by the kernel.
template <class Scalar>
void fly_lanes(const lanes::Kernel<Scalar>& kernel, const std::vector<Lane<Scalar>*>& lanes) {
  using L = Lane<Scalar>;
  const int width = kernel.width;
  const int count = static_cast<int>(lanes.size());
  std::vector<const Scalar*> value_of(static_cast<std::size_t>(width));
  for (int i = 0; i < width; ++i) {  // lanes past the flights are copies of the first
    value_of[std::size_t(i)] = lanes[static_cast<std::size_t>(i < count ? i : 0)]->values.data();
  }
  const lanes::PacketPlant<Scalar> plant(kernel, lanes[0]->structure, value_of.data());

  const LoopConfig<Scalar>& loop = lanes[0]->flight->spec().loop;
  for (L* lane : lanes) {
    lane->state = lane->flight->spec().initial_state;
    lane->end = {lane->state, 0, false};
    lane->hold = lane->flight->steps().control(0, loop.t0, lane->state);
  }
  // a lane without a flying flight integrates a copy of one that flies: finite, and discarded
  std::vector<PlantState<Scalar>> spare_state(static_cast<std::size_t>(width));
  std::vector<ActuatorCommand<Scalar>> spare_command(static_cast<std::size_t>(width));
  std::vector<Scalar*> state(static_cast<std::size_t>(width));
  std::vector<const Scalar*> rotor_speed(static_cast<std::size_t>(width)), voltage(static_cast<std::size_t>(width));
  for (std::int64_t k = 0; k <= loop.steps; ++k) {
    const Scalar t = loop.t0 + Scalar(k) * loop.dt;
    L* donor = nullptr;
    for (L* lane : lanes) {
      if (!lane->flying) continue;
      typename Flight<Scalar>::Steps& steps = lane->flight->steps();
      if (k > 0 && k % loop.control_every == 0) lane->hold = steps.control(k, t, lane->state);
      if (!steps.observe(k, t, lane->state, lane->hold)) {
        lane->flying = false;
        lane->end.stopped = true;
        continue;
      }
      if (donor == nullptr) donor = lane;
    }
    if (k == loop.steps || donor == nullptr) break;
    for (int i = 0; i < width; ++i) {
      L* lane = i < count ? lanes[std::size_t(i)] : nullptr;
      if (lane == nullptr || !lane->flying) {
        spare_state[std::size_t(i)] = donor->state;
        spare_command[std::size_t(i)] = donor->hold.command;
      }
      const bool own = lane != nullptr && lane->flying;
      state[std::size_t(i)] = own ? lane->state.data() : spare_state[std::size_t(i)].data();
      const ActuatorCommand<Scalar>& command = own ? lane->hold.command : spare_command[std::size_t(i)];
      rotor_speed[std::size_t(i)] = command.rotor_speed.data();
      voltage[std::size_t(i)] = command.voltage.data();
    }
    plant.step(state.data(), rotor_speed.data(), voltage.data(), loop.dt);
    for (L* lane : lanes) {
      if (lane->flying) lane->end.steps_done = k + 1;
    }
  }
  for (L* lane : lanes) lane->end.final_state = lane->state;
}

// The flights of `flights` in `Scalar` (the others are left to the other precision).
template <class Scalar>
void fly_in(const lanes::Kernel<Scalar>* kernel, const std::vector<Scenario>& flights, Precision precision,
            std::vector<PacketFlight>& out, std::int64_t& lanes_flown) {
  std::vector<Lane<Scalar>> lanes(flights.size());
  for (std::size_t i = 0; i < flights.size(); ++i) {
    if (flights[i].precision != precision) continue;
    try {
      set_up(lanes[i], flights[i]);
    } catch (const UsageError& e) {  // a draw that made the plant non-physical
      out[i].refused = true;
      out[i].error = e.what();
    }
  }
  // packets of up to the kernel's width, each of flights that share the first one's structure and
  // loop; a flight that would fly alone flies in scalar
  std::vector<bool> placed(flights.size(), false);
  for (std::size_t leader = 0; leader < flights.size(); ++leader) {
    if (!lanes[leader].flight || placed[leader]) continue;
    std::vector<Lane<Scalar>*> packet;
    for (std::size_t i = leader; i < flights.size() && kernel != nullptr && int(packet.size()) < kernel->width; ++i) {
      Lane<Scalar>& lane = lanes[i];
      if (!lane.flight || placed[i] || lane.structure != lanes[leader].structure ||
          !same_loop(lane.flight->spec().loop, lanes[leader].flight->spec().loop)) {
        continue;
      }
      packet.push_back(&lane);
    }
    if (packet.size() >= 2) {
      fly_lanes(*kernel, packet);
      lanes_flown += static_cast<std::int64_t>(packet.size());
      for (Lane<Scalar>* lane : packet) {
        const std::size_t i = std::size_t(lane - lanes.data());
        placed[i] = true;
        out[i].result = lane->flight->result(lane->end);
      }
    } else {
      placed[leader] = true;
      out[leader].result = lanes[leader].flight->fly();
    }
  }
}

}  // namespace

std::vector<PacketFlight> fly_packet(const EngineKernels& kernels, const std::vector<Scenario>& flights,
                                     std::int64_t& lanes_flown) {
  std::vector<PacketFlight> out(flights.size());
  fly_in(kernels.in_double, flights, Precision::double_precision, out, lanes_flown);
  fly_in(kernels.in_float, flights, Precision::single_precision, out, lanes_flown);
  return out;
}

}  // namespace quadsmc::sim
