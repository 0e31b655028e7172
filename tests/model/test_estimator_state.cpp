// The estimator's state (quaternion, body rates, ENU/FLU or NED/FRD) to the controller's and
// back: round trips, known attitudes in both conventions, q and -q, the singular attitude and
// invalid quaternions.
#include <catch2/catch.hpp>

#include <cmath>

#include "support.hpp"

using namespace quadsmc;
using quadsmc_test::Rng;

namespace {

constexpr FrameConvention kConventions[] = {FrameConvention::enu_flu, FrameConvention::ned_frd};

template <class Scalar>
AttitudeQuaternion<Scalar> negated(const AttitudeQuaternion<Scalar>& q) {
  return {-q.w, -q.x, -q.y, -q.z};
}

// The quaternion of a rotation by `angle` about a unit axis.
AttitudeQuaternion<double> about(const Vector3<double>& axis, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), s * axis[0], s * axis[1], s * axis[2]};
}

}  // namespace

TEMPLATE_TEST_CASE("A controller state survives the round trip through either convention", "[estimator]", float,
                   double) {
  using Scalar = TestType;
  Rng rng(41);
  const Scalar tolerance = std::is_same<Scalar, float>::value ? Scalar(2e-4) : Scalar(1e-11);
  for (FrameConvention c : kConventions) {
    for (int i = 0; i < 500; ++i) {
      BodyState<Scalar> s = quadsmc_test::random_body_state<Scalar>(rng);
      s[StateIndex::psi] = wrap_pi(s[StateIndex::psi]);
      s[StateIndex::phi] = wrap_pi(s[StateIndex::phi]);
      const EstimatorState<Scalar> e = to_estimator(s, c);
      const Scalar norm =
          std::sqrt(e.q_WB.w * e.q_WB.w + e.q_WB.x * e.q_WB.x + e.q_WB.y * e.q_WB.y + e.q_WB.z * e.q_WB.z);
      CHECK(std::abs(norm - Scalar(1)) < tolerance);
      const ConvertedState<Scalar> back = from_estimator(e, c);
      const ConvertedState<Scalar> back_negated =
          from_estimator(EstimatorState<Scalar>{e.position_W, e.velocity_W, negated(e.q_WB), e.rate_B}, c);
      CHECK(back.status == conversion_ok);
      BodyState<Scalar> d = back.state - s;
      d[StateIndex::psi] = wrap_pi(d[StateIndex::psi]);
      d[StateIndex::phi] = wrap_pi(d[StateIndex::phi]);
      INFO("convention " << int(c) << ", state " << s.transpose() << "\nback " << back.state.transpose());
      CHECK(d.cwiseAbs().maxCoeff() < tolerance * Scalar(1 + s.cwiseAbs().maxCoeff()));
      CHECK((back_negated.state - back.state).cwiseAbs().maxCoeff() < tolerance);  // q and -q: one attitude
    }
  }
}

TEST_CASE("Known attitudes read the same in ENU/FLU and NED/FRD", "[estimator]") {
  const double yaw = 0.7, pitch_up = 0.2, roll_right = 0.3;
  // NED/FRD: heading yaw from north towards east, nose up by pitch_up, right wing down by roll_right
  const Eigen::Quaterniond q_ned = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(pitch_up, Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(roll_right, Eigen::Vector3d::UnitX());
  EstimatorState<double> ned;
  ned.q_WB = {q_ned.w(), q_ned.x(), q_ned.y(), q_ned.z()};
  ned.position_W = Vector3<double>(1, 2, -3);   // 3 m up
  ned.velocity_W = Vector3<double>(0.5, 0, 0);  // going north
  ned.rate_B = Vector3<double>(0.1, 0.2, 0.3);  // FRD
  const ConvertedState<double> c = from_estimator(ned, FrameConvention::ned_frd);
  REQUIRE(c.status == conversion_ok);
  const BodyState<double>& s = c.state;
  CHECK(s[StateIndex::psi] == Approx(pi<double>() / 2 - yaw).epsilon(1e-12));  // ENU yaw from east, anticlockwise
  CHECK(s[StateIndex::theta] == Approx(-pitch_up).epsilon(1e-12));             // FLU: positive pitch is nose down
  CHECK(s[StateIndex::phi] == Approx(roll_right).epsilon(1e-12));  // FLU: positive roll is right wing down too
  CHECK(position(s).isApprox(Vector3<double>(2, 1, 3), 1e-15));
  CHECK(velocity(s).isApprox(Vector3<double>(0, 0.5, 0), 1e-15));  // north is ENU's +y
  // FLU body rates are (p, -q, -r) of FRD
  const AttitudeTrig<double> a = AttitudeTrig<double>::from(s[StateIndex::theta], s[StateIndex::phi]);
  CHECK(body_rates(a, euler_rates(s)).isApprox(Vector3<double>(0.1, -0.2, -0.3), 1e-12));
  CHECK(body_vector_to(FrameConvention::ned_frd, Vector3<double>(1, 2, 3)) == Vector3<double>(1, -2, -3));
  CHECK(body_vector_to(FrameConvention::enu_flu, Vector3<double>(1, 2, 3)) == Vector3<double>(1, 2, 3));
  // ENU/FLU: a yaw of 0.4 about up is psi = 0.4
  EstimatorState<double> enu;
  enu.q_WB = about(Vector3<double>(0, 0, 1), 0.4);
  CHECK(from_estimator(enu, FrameConvention::enu_flu).state[StateIndex::psi] == Approx(0.4).epsilon(1e-12));
}

TEMPLATE_TEST_CASE("At pitch +-90 degrees the state is finite and flagged", "[estimator]", float, double) {
  using Scalar = TestType;
  for (FrameConvention c : kConventions) {
    for (double pitch : {pi<double>() / 2, -pi<double>() / 2, pi<double>() / 2 - 1e-4}) {
      for (double yaw : {0.0, 1.0, -2.5}) {
        BodyState<double> s = BodyState<double>::Zero();
        s[StateIndex::psi] = yaw;
        s[StateIndex::theta] = pitch;
        s[StateIndex::psi_dot] = 0.2;
        s[StateIndex::phi_dot] = 0.5;
        const EstimatorState<double> e = to_estimator(s, c);
        EstimatorState<Scalar> es{e.position_W.cast<Scalar>(),
                                  e.velocity_W.cast<Scalar>(),
                                  {Scalar(e.q_WB.w), Scalar(e.q_WB.x), Scalar(e.q_WB.y), Scalar(e.q_WB.z)},
                                  e.rate_B.cast<Scalar>()};
        const ConvertedState<Scalar> back = from_estimator(es, c);
        INFO("convention " << int(c) << ", pitch " << pitch << ", yaw " << yaw << ": " << back.state.transpose());
        CHECK(all_finite(back.state));
        CHECK((back.status & conversion_attitude_singular) != 0);
        CHECK(std::abs(double(back.state[StateIndex::theta]) - pitch) < 2e-3);
        // the observable rate phidot - sin(theta) psidot is kept
        const double observable = 0.5 - std::sin(pitch) * 0.2;
        const double got = double(back.state[StateIndex::phi_dot]) -
                           std::sin(double(back.state[StateIndex::theta])) * double(back.state[StateIndex::psi_dot]);
        CHECK(got == Approx(observable).margin(2e-3));
      }
    }
  }
}

TEST_CASE("An invalid quaternion gives a state the controller refuses, never a level attitude", "[estimator]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const VehicleParams<double> v = presets::paper<double>();
  SlidingModeController<double> ctl(v, presets::paper_config<double>());
  for (const AttitudeQuaternion<double>& q :
       {AttitudeQuaternion<double>{0, 0, 0, 0}, AttitudeQuaternion<double>{nan, 0, 0, 0},
        AttitudeQuaternion<double>{2, 0, 0, 0}, AttitudeQuaternion<double>{0.5, 0.5, 0, 0}}) {
    EstimatorState<double> e;
    e.q_WB = q;
    const ConvertedState<double> c = from_estimator(e, FrameConvention::enu_flu);
    CHECK(c.status == conversion_quaternion_invalid);
    const ControlOutput<double> o = ctl.update(c.state, Setpoint<double>{}, 1e-3);
    CHECK((o.status & status_state_nonfinite) != 0);
    CHECK(o.is_fallback());
    CHECK(all_finite(o.voltage));
  }
  // within 10 % of unit norm the quaternion is normalised
  EstimatorState<double> e;
  e.q_WB = {1.05, 0, 0, 0};
  CHECK(from_estimator(e, FrameConvention::enu_flu).status == conversion_ok);
}
