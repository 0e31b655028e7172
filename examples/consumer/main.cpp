// Flies the paper's vehicle to a hover setpoint for 5 s and exits 0 when it got there.
#include <cstdio>

#include <quadsmc/quadsmc.hpp>

int main() {
  using namespace quadsmc;
  PlantConfig<double> plant;
  plant.vehicle = presets::paper<double>();
  SlidingModeController<double> controller(plant.vehicle, presets::paper_config<double>());
  Reference<double> reference;
  reference.path.kind = PathKind::hover;
  LoopConfig<double> loop;
  if (make_loop_config(0.0, 1e-3, 1e-3, 5.0, loop) != LoopConfigError::none) return 1;
  const auto result = simulate_closed_loop(plant, controller, reference, loop,
                                           hover_state(plant.vehicle, Vector3<double>::Zero()),
                                           PerfectMeasurement<double>{},
                                           [](std::int64_t, double, const PlantState<double>&,
                                              const ControlSample<double>&) { return true; });
  const double error = (reference(5.0).position - position(result.final_state)).norm();
  std::printf("quadsmc %s: position error after 5 s: %.3g m\n", QUADSMC_VERSION_STRING, error);
  return error < 0.01 ? 0 : 1;
}
