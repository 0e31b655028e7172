#include "lanes_engine.hpp"

#include <memory>

#include "flight.hpp"

namespace quadsmc::sim {

const lanes::Kernel<double>* engine_kernel(Engine engine) {
  switch (engine) {
    case Engine::scalar: return nullptr;
    case Engine::sse2: return lanes::sse2_kernel_double();
    case Engine::avx2:
      if (lanes::avx2_kernel_double() == nullptr) {
        throw UsageError("--engine avx2: this quad_sim was built without the AVX2 kernels (valid here: auto, scalar, sse2)");
      }
      if (!lanes::processor_has_avx2()) {
        throw UsageError("--engine avx2: this processor has no AVX2 (valid here: auto, scalar, sse2)");
      }
      return lanes::avx2_kernel_double();
    case Engine::automatic: break;
  }
  return lanes::processor_has_avx2() && lanes::avx2_kernel_double() ? lanes::avx2_kernel_double()
                                                                     : lanes::sse2_kernel_double();
}

std::string engine_name(const lanes::Kernel<double>* kernel) {
  if (kernel == nullptr) return "scalar";
  return std::string(kernel->isa) + " lanes, " + std::to_string(kernel->width) + " flights per packet";
}

namespace {

struct Lane {
  std::unique_ptr<Flight> flight;
  PlantState<double> state;
  Flight::Steps::Hold hold;
  LoopResult<PlantState<double>> end;
  bool flying = true;
};

bool same_loop(const LoopConfig<double>& a, const LoopConfig<double>& b) {
  return exactly(a.t0, b.t0) && exactly(a.dt, b.dt) && a.steps == b.steps && a.control_every == b.control_every;
}

lanes::PlantStructure structure_of(const Flight& f, std::vector<double>* values) {
  PlantConfig<double> config = f.plant().config();
  detail::BodyConstants<double> constants = detail::BodyConstants<double>::from(config.vehicle);
  if (values != nullptr) lanes::for_each_value(config, constants, [&](double& v) { values->push_back(v); });
  return lanes::plant_structure(config, constants);
}

// run_fixed_step (sim/loop.hpp) for every lane at once: the same control ticks, observers and
// stops, each lane's RK4 step taken by the kernel.
void fly_lanes(const lanes::Kernel<double>& kernel, const std::vector<Lane*>& lanes) {
  const int width = kernel.width;
  const int count = static_cast<int>(lanes.size());
  std::vector<std::vector<double>> values(static_cast<std::size_t>(width));
  std::vector<const double*> value_of(static_cast<std::size_t>(width));
  lanes::PlantStructure structure;
  for (int i = 0; i < width; ++i) {  // lanes past the flights are copies of the first
    structure = structure_of(*lanes[static_cast<std::size_t>(i < count ? i : 0)]->flight, &values[std::size_t(i)]);
    value_of[std::size_t(i)] = values[std::size_t(i)].data();
  }
  const lanes::PacketPlant<double> plant(kernel, structure, value_of.data());

  const LoopConfig<double>& loop = lanes[0]->flight->spec().loop;
  for (Lane* lane : lanes) {
    lane->state = lane->flight->spec().initial_state;
    lane->end = {lane->state, 0, false};
    lane->hold = lane->flight->steps().control(0, loop.t0, lane->state);
  }
  // a lane without a flying flight integrates a copy of one that flies: finite, and discarded
  std::vector<PlantState<double>> spare_state(static_cast<std::size_t>(width));
  std::vector<ActuatorCommand<double>> spare_command(static_cast<std::size_t>(width));
  std::vector<double*> state(static_cast<std::size_t>(width));
  std::vector<const double*> rotor_speed(static_cast<std::size_t>(width)), voltage(static_cast<std::size_t>(width));
  for (std::int64_t k = 0; k <= loop.steps; ++k) {
    const double t = loop.t0 + double(k) * loop.dt;
    Lane* donor = nullptr;
    for (Lane* lane : lanes) {
      if (!lane->flying) continue;
      Flight::Steps& steps = lane->flight->steps();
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
      Lane* lane = i < count ? lanes[std::size_t(i)] : nullptr;
      if (lane == nullptr || !lane->flying) {
        spare_state[std::size_t(i)] = donor->state;
        spare_command[std::size_t(i)] = donor->hold.command;
      }
      const bool own = lane != nullptr && lane->flying;
      state[std::size_t(i)] = own ? lane->state.data() : spare_state[std::size_t(i)].data();
      const ActuatorCommand<double>& command = own ? lane->hold.command : spare_command[std::size_t(i)];
      rotor_speed[std::size_t(i)] = command.rotor_speed.data();
      voltage[std::size_t(i)] = command.voltage.data();
    }
    plant.step(state.data(), rotor_speed.data(), voltage.data(), loop.dt);
    for (Lane* lane : lanes) {
      if (lane->flying) lane->end.steps_done = k + 1;
    }
  }
  for (Lane* lane : lanes) lane->end.final_state = lane->state;
}

}  // namespace

std::vector<PacketFlight> fly_packet(const lanes::Kernel<double>* kernel, const std::vector<SimOptions>& flights,
                                     std::int64_t& lanes_flown) {
  std::vector<PacketFlight> out(flights.size());
  std::vector<Lane> lanes(flights.size());
  for (std::size_t i = 0; i < flights.size(); ++i) {
    try {
      lanes[i].flight = std::make_unique<Flight>(flights[i], nullptr);
    } catch (const UsageError& e) {  // a draw that made the plant non-physical
      out[i].refused = true;
      out[i].error = e.what();
    }
  }
  std::vector<Lane*> packet;
  if (kernel != nullptr) {
    lanes::PlantStructure first;
    for (Lane& lane : lanes) {
      if (!lane.flight || static_cast<int>(packet.size()) == kernel->width) continue;
      const lanes::PlantStructure s = structure_of(*lane.flight, nullptr);
      if (packet.empty()) first = s;
      if (!packet.empty() && (s != first || !same_loop(lane.flight->spec().loop, packet[0]->flight->spec().loop))) continue;
      packet.push_back(&lane);
    }
    if (packet.size() < 2) packet.clear();  // one flight alone flies faster in scalar
  }
  if (!packet.empty()) {
    fly_lanes(*kernel, packet);
    lanes_flown += static_cast<std::int64_t>(packet.size());
  }
  for (std::size_t i = 0; i < flights.size(); ++i) {
    Lane& lane = lanes[i];
    if (!lane.flight) continue;
    const bool in_packet = std::find(packet.begin(), packet.end(), &lane) != packet.end();
    out[i].result = in_packet ? lane.flight->result(lane.end) : lane.flight->fly();
  }
  return out;
}

}  // namespace quadsmc::sim
