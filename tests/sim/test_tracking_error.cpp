// quadsmc/sim/tracking_error.hpp: the error figures quad_sim reports, against closed forms.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <quadsmc/quadsmc.hpp>

using namespace quadsmc;

namespace {

// Feeds `steps` ticks at dt 0.01 s of a state `offset` from a hovering setpoint at the origin,
// with yaw reference `yaw_ref` and yaw `yaw`, roll `roll` and pitch `pitch`.
template <class Scalar>
TrackingError<Scalar> track(int steps, double from_time, const Vector3<double>& offset, double yaw_ref = 0,
                            double yaw = 0, double roll = 0, double pitch = 0) {
  TrackingError<Scalar> error(from_time);
  PlantState<Scalar> x = PlantState<Scalar>::Zero();
  x[StateIndex::x] = Scalar(offset.x());
  x[StateIndex::y] = Scalar(offset.y());
  x[StateIndex::z] = Scalar(offset.z());
  x[StateIndex::psi] = Scalar(yaw);
  x[StateIndex::phi] = Scalar(roll);
  x[StateIndex::theta] = Scalar(pitch);
  Setpoint<Scalar> sp;
  sp.yaw = Scalar(yaw_ref);
  const ControlOutput<Scalar> control{};
  const ActuatorCommand<Scalar> command{};
  for (int k = 0; k < steps; ++k) {
    const Tick<Scalar> tick{k, Scalar(k * 0.01), true, x, sp, control, command};
    error(tick);
  }
  return error;
}

}  // namespace

TEST_CASE("The tracking error samples every step from its start time on", "[tracking-error]") {
  const TrackingError<double> e = track<double>(1001, 5.0, Vector3<double>(0.3, 0.4, 0));  // t = 0 to 10 s
  CHECK(e.samples() == 501);                                                               // t = 5.00, 5.01, ..., 10.00
  CHECK(e.rms_position() == Approx(0.5).epsilon(1e-12));                                   // a 3-4-5 offset
  CHECK(e.max_position() == Approx(0.5).epsilon(1e-12));
  const TrackingError<double> none = track<double>(100, 5.0, Vector3<double>(1, 0, 0));  // ends at 0.99 s
  CHECK(none.samples() == 0);
  CHECK(none.rms_position() == Approx(0).margin(0));
}

TEST_CASE("The yaw error wraps and the tilt is acos(cos(theta) cos(phi))", "[tracking-error]") {
  const double pi_ = pi<double>();
  // 0.1 rad either side of +-pi is 0.2 rad of error, not 2 pi - 0.2
  const TrackingError<double> wrapped = track<double>(10, 0.0, Vector3<double>::Zero(), pi_ - 0.1, -pi_ + 0.1);
  CHECK(wrapped.rms_yaw() == Approx(0.2).epsilon(1e-9));
  CHECK(wrapped.max_yaw() == Approx(0.2).epsilon(1e-9));
  const TrackingError<double> tilted = track<double>(10, 0.0, Vector3<double>::Zero(), 0, 0, 0.3, 0.4);
  CHECK(tilted.max_tilt() == Approx(std::acos(std::cos(0.3) * std::cos(0.4))).epsilon(1e-12));
}

TEST_CASE("A float flight's error is summed in double, and a non-finite state is left out", "[tracking-error]") {
  const TrackingError<float> e = track<float>(11, 0.0, Vector3<double>(0.1, 0, 0));
  CHECK(e.samples() == 11);
  CHECK(e.rms_position() == Approx(double(0.1f)).epsilon(1e-12));  // the float offset, exactly
  const TrackingError<double> nan =
      track<double>(10, 0.0, Vector3<double>(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  CHECK(nan.samples() == 0);
}
