// Flies the paper's vehicle to a hover setpoint for 5 s and exits 0 when it got there.
#include <cstdio>

#include <quadsmc/quadsmc.hpp>

int main() {
  using namespace quadsmc;
  PlantConfig<double> config;
  config.vehicle = presets::paper<double>();
  Plant<double> plant(config);
  SlidingModeController<double> controller(config.vehicle, presets::paper_config<double>());
  Reference<double> reference;
  reference.path.kind = PathKind::hover;
  ClosedLoopSpec<double> spec;
  if (make_loop_config(0.0, 1e-3, 1e-3, 5.0, spec.loop) != LoopConfigError::none) return 1;
  spec.initial_state = hover_state(config.vehicle, Vector3<double>::Zero());
  const auto result = simulate_closed_loop(spec, plant, controller, reference, PerfectMeasurement<double>{});
  const double error = (reference(5.0).position - position(result.final_state)).norm();
  std::printf("quadsmc %s: position error after 5 s: %.3g m\n", QUADSMC_VERSION_STRING, error);
  return error < 0.01 ? 0 : 1;
}
