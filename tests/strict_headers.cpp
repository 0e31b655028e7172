// Every quadsmc header, for float and double, under the strict warning list with -Werror.
#include <quadsmc/quadsmc.hpp>

namespace quadsmc_strict {
using namespace quadsmc;
template <class Scalar>
Scalar fly_one_second() {
  PlantConfig<Scalar> plant;
  plant.vehicle = presets::paper<Scalar>();
  plant.model = PlantModel::rigid_body;
  SlidingModeController<Scalar> ctl(plant.vehicle, presets::paper_config<Scalar>(AttitudeExtraction::rigid_body));
  Reference<Scalar> ref;
  ref.yaw.kind = YawKind::sinusoid;
  LoopConfig<Scalar> loop;
  if (make_loop_config(Scalar(0), Scalar(0.001), Scalar(0.002), Scalar(1), loop) != LoopConfigError::none) {
    return Scalar(-1);
  }
  const auto r = simulate_closed_loop(plant, ctl, ref, loop, hover_state(plant.vehicle, Vector3<Scalar>::Zero()),
                                      PerfectMeasurement<Scalar>{},
                                      [](std::int64_t, Scalar, const PlantState<Scalar>&,
                                         const ControlSample<Scalar>&) { return true; });
  return r.final_state.sum();
}
template float fly_one_second<float>();
template double fly_one_second<double>();
}  // namespace quadsmc_strict
template class quadsmc::SlidingModeController<double>;
