// Every quadsmc header, for float and double, under the strict warning list with -Werror.
#include <quadsmc/quadsmc.hpp>

namespace quadsmc_strict {
using namespace quadsmc;
template <class Scalar>
Scalar fly_one_second() {
  PlantConfig<Scalar> config;
  config.vehicle = presets::paper<Scalar>();
  config.model = PlantModel::rigid_body;
  Plant<Scalar> plant(config);
  SlidingModeController<Scalar> ctl(config.vehicle, presets::paper_config<Scalar>(extraction_for(config.model)));
  Reference<Scalar> ref;
  ref.yaw.kind = YawKind::sinusoid;
  ClosedLoopSpec<Scalar> spec;
  if (make_loop_config(Scalar(0), Scalar(0.001), Scalar(0.002), Scalar(1), spec.loop) != LoopConfigError::none) {
    return Scalar(-1);
  }
  spec.initial_state = hover_state(config.vehicle, Vector3<Scalar>::Zero());
  const auto r = simulate_closed_loop(spec, plant, ctl, ref, PerfectMeasurement<Scalar>{},
                                      [](const Tick<Scalar>& tick) { return all_finite(tick.state); });
  const Matrix3<Scalar> c =
      coriolis_matrix(AttitudeTrig<Scalar>::from(Scalar(0.1), Scalar(0.2)), config.vehicle.inertia,
                      Vector3<Scalar>(Scalar(0.3), Scalar(0.1), Scalar(-0.2)));
  return r.final_state.sum() + c.sum();
}
template float fly_one_second<float>();
template double fly_one_second<double>();
}  // namespace quadsmc_strict
template class quadsmc::SlidingModeController<double>;
