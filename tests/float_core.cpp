// Compiled with -Wdouble-promotion -Wconversion -Werror (tests/CMakeLists.txt): every member
// of the firmware-facing core instantiated for Scalar = float must stay in float.
#include <utility>

#include <quadsmc/firmware.hpp>

template class quadsmc::SlidingModeController<float>;
template class quadsmc::GeometricController<float>;
template class quadsmc::PidController<float>;
template struct quadsmc::AttitudeTrig<float>;

namespace quadsmc_float_core {
using namespace quadsmc;
float touch_everything(const BodyState<float>& s, const Setpoint<float>& sp) {
  const VehicleParams<float> v = presets::paper<float>();
  SlidingModeController<float> ctl(v, presets::paper_config<float>(AttitudeExtraction::rigid_body));
  const ControlOutput<float> o = ctl.update(s, sp, 1e-3f);
  const MixerOutput<float> m = mix(v, o.thrust, o.torque);
  const auto a = AttitudeTrig<float>::from(s[StateIndex::theta], s[StateIndex::phi]);
  const Matrix3<float> r = rotation_matrix(s[StateIndex::psi], a);
  const OutputBounds<float> bounds = OutputBounds<float>::from(v, ctl.config().limits);
  const ConvertedState<float> from_ned =
      from_estimator(to_estimator(s, FrameConvention::ned_frd), FrameConvention::ned_frd);
  return m.wrench.thrust + r.sum() + wrap_pi(o.theta_ref) + float(bounds.violations(o)) + from_ned.state.sum() +
         switching(SwitchingFunction::tanh, o.surface[0], 0.1f) + steady_state_voltage(v.rotor, 200.0f) +
         rotor_acceleration(v.rotor, 200.0f, 7.0f) + (validate(v) == nullptr ? 0.0f : 1.0f);
}
float touch_geometric(const BodyState<float>& s, const Setpoint<float>& sp) {
  const VehicleParams<float> v = presets::crazyflie<float>();
  DesignSpec<float> spec;
  GeometricConfig<float> c = design_geometric(v, spec);
  c.jerk_feedforward = true;
  GeometricController<float> ctl(v, c);
  const ControlOutput<float> o = ctl.update(s, sp, 2e-3f);
  return o.thrust + o.torque.sum() + o.theta_ref + o.phi_ref;
}
float touch_pid(const BodyState<float>& s, const Setpoint<float>& sp) {
  const VehicleParams<float> v = presets::hummingbird<float>();
  DesignSpec<float> spec;
  PidConfig<float> c = design_pid(v, spec);
  c.gains.rate_d = Vector3<float>(0.1f, 0.1f, 0.0f);
  c.gains.rate_i = Vector3<float>(1.0f, 1.0f, 1.0f);
  PidController<float> ctl(v, c);
  const ControlOutput<float> o = ctl.update(s, sp, 2e-3f);
  return o.thrust + o.torque.sum() + o.theta_ref + o.phi_ref;
}
}  // namespace quadsmc_float_core

// The update never throws: a firmware built with exceptions on can call it from an interrupt.
namespace quadsmc_float_core {
template <class Scalar>
constexpr bool update_is_noexcept() {
  using namespace quadsmc;
  return noexcept(std::declval<SlidingModeController<Scalar>&>().update(
      std::declval<ControlOutput<Scalar>&>(), std::declval<const BodyState<Scalar>&>(),
      std::declval<const Setpoint<Scalar>&>(), Scalar(0),
      nullptr))&& noexcept(std::declval<SlidingModeController<Scalar>&>()
                               .update(std::declval<const BodyState<Scalar>&>(),
                                       std::declval<const Setpoint<Scalar>&>(), Scalar(0), nullptr));
}
static_assert(update_is_noexcept<float>() && update_is_noexcept<double>(), "SlidingModeController::update is noexcept");
static_assert(noexcept(std::declval<quadsmc::GeometricController<float>&>().update(
                  std::declval<quadsmc::ControlOutput<float>&>(), std::declval<const quadsmc::BodyState<float>&>(),
                  std::declval<const quadsmc::Setpoint<float>&>(), 0.0f, nullptr)),
              "GeometricController::update is noexcept");
}  // namespace quadsmc_float_core
