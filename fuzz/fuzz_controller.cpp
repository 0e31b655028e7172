// Fuzz target: the controllers fed arbitrary bit patterns as state, setpoint, gains, limits,
// dt and measured rotor speeds, float and double: the sliding-mode controller with either law,
// the geometric controller and the PID. Either the configuration is refused (and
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

// Up to four updates of `ctl` on inputs read from `in`: a refused configuration gives the zero
// output; otherwise every output is finite and within `bounds`, and a bad state is named.
template <class Controller>
void fly(Controller& ctl, quadsmc::OutputBounds<typename Controller::Scalar> bounds,
         Reader<typename Controller::Scalar>& in, bool measured) {
  using namespace quadsmc;
  using Scalar = typename Controller::Scalar;
  for (int update = 0; update < 4 && in.at < in.size; ++update) {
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
    const ControlOutput<Scalar> o = ctl.update(s, sp, dt, measured ? &w : nullptr);
    if (ctl.config_error() != nullptr) {
      if (!(o.status & status_config_invalid) || !o.voltage.isZero()) std::abort();
      continue;
    }
    if (bounds.violations(o) != 0) std::abort();
    if (!all_finite(s) && !(o.status & status_state_nonfinite)) std::abort();  // the status names the fault
  }
}

// The baselines (mode's switching field 3): the geometric controller (mode & 8) or the PID, with
// arbitrary gains and limits when mode & 1, and the jerk feed-forward or rate D when mode & 16.
template <class Scalar>
void check_baseline(Reader<Scalar>& in, std::uint8_t mode) {
  using namespace quadsmc;
  const VehicleParams<Scalar> v = presets::crazyflie<Scalar>();
  DesignSpec<Scalar> spec;
  SmcLimits<Scalar> limits;
  if (mode & 1) {
    limits.max_tilt = in.next();
    limits.min_vertical_accel = in.next();
  }
  const OutputBounds<Scalar> bounds = OutputBounds<Scalar>::from(v, limits);
  if (mode & 8) {
    GeometricConfig<Scalar> c = design_geometric(v, spec);
    c.limits = limits;
    c.jerk_feedforward = (mode & 16) != 0;
    if (mode & 1) {
      for (Vector3<Scalar>* g : {&c.gains.position, &c.gains.velocity, &c.gains.attitude, &c.gains.rate}) {
        for (int i = 0; i < 3; ++i) (*g)[i] = in.next();
      }
    }
    GeometricController<Scalar> ctl(v, c);
    fly(ctl, bounds, in, (mode & 32) != 0);
  } else {
    PidConfig<Scalar> c = design_pid(v, spec);
    c.limits = limits;
    if (mode & 16) c.gains.rate_d = Vector3<Scalar>(Scalar(0.02), Scalar(0.02), Scalar(0.01));
    if (mode & 1) {
      for (Vector3<Scalar>* g : {&c.gains.position_p, &c.gains.velocity_p, &c.gains.velocity_i, &c.gains.attitude_p,
                                 &c.gains.attitude_i, &c.gains.rate_p, &c.gains.rate_i, &c.gains.rate_d}) {
        for (int i = 0; i < 3; ++i) (*g)[i] = in.next();
      }
      c.gains.max_speed_offset = in.next();
      c.gains.max_velocity_integral = in.next();
    }
    PidController<Scalar> ctl(v, c);
    fly(ctl, bounds, in, (mode & 32) != 0);
  }
}

template <class Scalar>
void check(const std::uint8_t* data, std::size_t size) {
  using namespace quadsmc;
  Reader<Scalar> in{data, size};
  const VehicleParams<Scalar> v = presets::paper<Scalar>();
  SmcConfig<Scalar> c = presets::paper_config<Scalar>();
  const std::uint8_t mode = size > 0 ? data[0] : 0;
  in.at = 1;
  if (((mode >> 1) & 3) == 3) return check_baseline(in, mode);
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
  c.gains.switching = static_cast<SwitchingFunction>((mode >> 1) & 3);  // 0, 1, 2: 3 flies a baseline
  c.extraction = (mode & 8) ? AttitudeExtraction::rigid_body : AttitudeExtraction::paper_model;
  c.angle_derivatives = (mode & 16) ? DesiredAngleDerivatives::zero : DesiredAngleDerivatives::command_filter;
  SlidingModeController<Scalar> ctl(v, c);
  fly(ctl, OutputBounds<Scalar>::from(v, c.limits), in, (mode & 32) != 0);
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
