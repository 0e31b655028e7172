// Fuzz target: the controller fed arbitrary bit patterns as state, setpoint, gains, limits,
// dt and measured rotor speeds, float and double, with either law. Either the configuration is refused (and
// the output is zero voltages) or every output is finite and inside its bounds, every update.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include <quadsmc/firmware.hpp>

namespace {

template <class Scalar>
struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  Scalar next() {
    Scalar v = Scalar(0);
    if (at + sizeof v <= size) std::memcpy(&v, data + at, sizeof v);
    at += sizeof v;
    return v;
  }
};

template <class Scalar>
void check(const std::uint8_t* data, std::size_t size) {
  using namespace quadsmc;
  Reader<Scalar> in{data, size};
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  SmcConfig<Scalar> c = presets::paper_config<Scalar>();
  const std::uint8_t mode = size > 0 ? data[0] : 0;
  in.at = 1;
  if (mode & 1) {  // arbitrary gains and limits too
    for (int i = 0; i < 6; ++i) c.gains.lambda[i] = in.next();
    for (int i = 0; i < 6; ++i) c.gains.k[i] = in.next();
    for (int i = 0; i < 6; ++i) c.gains.boundary_layer[i] = in.next();
    for (int i = 0; i < 6; ++i) c.gains.integral_gain[i] = in.next();
    c.limits.max_tilt = in.next();
    c.limits.min_vertical_accel = in.next();
    c.gains.command_filter_frequency = in.next();
  }
  if (mode & 128) {  // super-twisting, with arbitrary k1, k2 after the rest when the gains are
    c.gains.algorithm = SlidingAlgorithm::super_twisting;
    c.gains.integral_gain.setZero();
    for (int i = 0; i < 6; ++i) c.gains.twisting_root_gain[i] = (mode & 1) ? in.next() : Scalar(3);
    for (int i = 0; i < 6; ++i) c.gains.twisting_sign_gain[i] = (mode & 1) ? in.next() : Scalar(5);
  }
  c.gains.switching = static_cast<SwitchingFunction>((mode >> 1) % 3);
  c.extraction = (mode & 8) ? AttitudeExtraction::rigid_body : AttitudeExtraction::paper_model;
  c.angle_derivatives = (mode & 16) ? DesiredAngleDerivatives::zero : DesiredAngleDerivatives::command_filter;
  SlidingModeController<Scalar> ctl(v, c);
  const OutputBounds<Scalar> bounds = OutputBounds<Scalar>::from(v, c.limits);
  for (int update = 0; update < 4 && in.at < size; ++update) {
    BodyState<Scalar> s;
    for (int i = 0; i < 12; ++i) s[i] = in.next();
    Setpoint<Scalar> sp;
    for (int i = 0; i < 3; ++i) sp.position[i] = in.next();
    for (int i = 0; i < 3; ++i) sp.velocity[i] = in.next();
    for (int i = 0; i < 3; ++i) sp.acceleration[i] = in.next();
    sp.yaw = in.next();
    sp.yaw_rate = in.next();
    sp.yaw_accel = in.next();
    const Scalar dt = in.next();
    Vector4<Scalar> w;
    for (int i = 0; i < 4; ++i) w[i] = in.next();
    const ControlOutput<Scalar> o = ctl.update(s, sp, dt, (mode & 32) ? &w : nullptr);
    if (ctl.config_error() != nullptr) {
      if (!(o.status & status_config_invalid) || !o.voltage.isZero()) std::abort();
      continue;
    }
    if (bounds.violations(o) != 0) std::abort();
    if (!all_finite(s) && !(o.status & status_state_nonfinite)) std::abort();  // the status names the fault
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 0 && (data[0] & 64)) {
    check<double>(data, size);
  } else {
    check<float>(data, size);
  }
  return 0;
}
