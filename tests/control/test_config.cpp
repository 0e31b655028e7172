// The valid ranges of the vehicle and controller are one source: validate() refuses a value
// just outside each range, and its message states that same range (the one quad_sim prints).
#include <catch2/catch.hpp>

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "support.hpp"

using namespace quadsmc;

namespace {

// "(0, 1e4]" out of a message, as a Range; false when there is none.
bool range_in_message(const std::string& message, Range& r) {
  const std::size_t open = message.find_first_of("([");
  const std::size_t comma = message.find(", ", open);
  const std::size_t close = message.find_first_of(")]", comma);
  if (open == std::string::npos || comma == std::string::npos || close == std::string::npos) return false;
  r.lo_open = message[open] == '(';
  r.hi_open = message[close] == ')';
  r.lo = std::strtod(message.c_str() + open + 1, nullptr);
  r.hi = std::strtod(message.c_str() + comma + 2, nullptr);
  return true;
}

// A value just outside the range at each end that has room (none beyond 1e9: unbounded there).
std::vector<double> outside(const Range& r) {
  std::vector<double> v;
  v.push_back(r.lo_open ? r.lo : r.lo - 1e-3 * (r.hi - r.lo) - 1e-9);
  v.push_back(r.hi_open ? r.hi : r.hi * (1 + 1e-6) + 1e-9);
  return v;
}

template <class Params>
void check_field(const Params& valid, const Range& range, const char* field,
                 const std::function<void(Params&, double)>& set, const char* (*check)(const Params&)) {
  for (double bad : outside(range)) {
    Params p = valid;
    set(p, bad);
    const char* error = check(p);
    INFO(field << " = " << bad);
    REQUIRE(error != nullptr);
    const std::string message(error);
    CHECK(message.find(field) != std::string::npos);
    Range stated{};
    REQUIRE(range_in_message(message, stated));
    CHECK(stated.lo == Approx(range.lo).margin(1e-12));
    CHECK(stated.hi == Approx(range.hi));
    CHECK(stated.lo_open == range.lo_open);
    CHECK(stated.hi_open == range.hi_open);
  }
}

}  // namespace

TEST_CASE("Every controller range is refused outside and stated in validate()'s message", "[config]") {
  using C = SmcConfig<double>;
  const C valid = presets::paper_config<double>();
  const auto v = [](const C& c) { return validate(c); };
  const char* (*check)(const C&) = v;
  check_field<C>(
      valid, ranges::lambda, "gains.lambda", [](C& c, double x) { c.gains.lambda[2] = x; }, check);
  check_field<C>(
      valid, ranges::switching_gain, "gains.k", [](C& c, double x) { c.gains.k[4] = x; }, check);
  check_field<C>(
      valid, ranges::boundary_layer, "gains.boundary_layer", [](C& c, double x) { c.gains.boundary_layer[0] = x; },
      check);
  check_field<C>(
      valid, ranges::integral_gain, "gains.integral_gain", [](C& c, double x) { c.gains.integral_gain[5] = x; }, check);
  check_field<C>(
      valid, ranges::twisting_root_gain, "gains.twisting_root_gain",
      [](C& c, double x) { c.gains.twisting_root_gain[1] = x; }, check);
  check_field<C>(
      valid, ranges::twisting_sign_gain, "gains.twisting_sign_gain",
      [](C& c, double x) { c.gains.twisting_sign_gain[3] = x; }, check);
  check_field<C>(
      valid, ranges::command_filter_frequency, "gains.command_filter_frequency",
      [](C& c, double x) { c.gains.command_filter_frequency = x; }, check);
  check_field<C>(
      valid, ranges::rotor_speed_gain, "gains.rotor_speed_gain", [](C& c, double x) { c.gains.rotor_speed_gain = x; },
      check);
  check_field<C>(
      valid, ranges::max_tilt, "limits.max_tilt", [](C& c, double x) { c.limits.max_tilt = x; }, check);
  check_field<C>(
      valid, ranges::min_vertical_accel, "limits.min_vertical_accel",
      [](C& c, double x) { c.limits.min_vertical_accel = x; }, check);
  check_field<C>(
      valid, ranges::min_thrust_cosine, "limits.min_thrust_cosine",
      [](C& c, double x) { c.limits.min_thrust_cosine = x; }, check);
  check_field<C>(
      valid, ranges::max_dt, "limits.max_dt", [](C& c, double x) { c.limits.max_dt = x; }, check);
  check_field<C>(
      valid, ranges::max_integral_accel, "limits.max_integral_accel",
      [](C& c, double x) { c.limits.max_integral_accel = x; }, check);
  check_field<C>(
      valid, ranges::max_position, "limits.max_position", [](C& c, double x) { c.limits.max_position = x; }, check);
  check_field<C>(
      valid, ranges::max_speed, "limits.max_speed", [](C& c, double x) { c.limits.max_speed = x; }, check);
  check_field<C>(
      valid, ranges::max_angle, "limits.max_angle", [](C& c, double x) { c.limits.max_angle = x; }, check);
  check_field<C>(
      valid, ranges::max_rate, "limits.max_rate", [](C& c, double x) { c.limits.max_rate = x; }, check);
}

TEST_CASE("Every vehicle and rotor range is refused outside and stated in validate()'s message", "[config]") {
  using V = VehicleParams<double>;
  const V valid = presets::paper<double>();
  const auto v = [](const V& p) { return validate(p); };
  const char* (*check)(const V&) = v;
  check_field<V>(
      valid, ranges::mass, "mass", [](V& p, double x) { p.mass = x; }, check);
  check_field<V>(
      valid, ranges::arm_length, "arm_length", [](V& p, double x) { p.arm_length = x; }, check);
  check_field<V>(
      valid, ranges::gravity, "gravity", [](V& p, double x) { p.gravity = x; }, check);
  check_field<V>(
      valid, ranges::inertia, "inertia", [](V& p, double x) { p.inertia.setConstant(x); }, check);
  check_field<V>(
      valid, ranges::rotational_friction, "rotational_friction", [](V& p, double x) { p.rotational_friction[1] = x; },
      check);
  check_field<V>(
      valid, ranges::translational_drag, "translational_drag", [](V& p, double x) { p.translational_drag[2] = x; },
      check);
  check_field<V>(
      valid, ranges::thrust_coeff, "rotor.thrust_coeff", [](V& p, double x) { p.rotor.thrust_coeff = x; }, check);
  check_field<V>(
      valid, ranges::drag_coeff, "rotor.drag_coeff", [](V& p, double x) { p.rotor.drag_coeff = x; }, check);
  check_field<V>(
      valid, ranges::rotor_inertia, "rotor.rotor_inertia", [](V& p, double x) { p.rotor.rotor_inertia = x; }, check);
  // a DC motor's drive must be > 0; the ranges admit 0, the value of rotors without one
  const Range dc_drive_gain{0, ranges::motor_gain.hi, true, false}, dc_supply{0, ranges::voltage_max.hi, true, false};
  check_field<V>(
      valid, dc_drive_gain, "rotor.motor_gain", [](V& p, double x) { p.rotor.motor_gain = x; }, check);
  check_field<V>(
      valid, ranges::friction_const, "rotor.friction_const", [](V& p, double x) { p.rotor.friction_const = x; }, check);
  check_field<V>(
      valid, ranges::friction_lin, "rotor.friction_lin", [](V& p, double x) { p.rotor.friction_lin = x; }, check);
  check_field<V>(
      valid, ranges::friction_quad, "rotor.friction_quad", [](V& p, double x) { p.rotor.friction_quad = x; }, check);
  check_field<V>(
      valid, dc_supply, "rotor.voltage_max", [](V& p, double x) { p.rotor.voltage_max = x; }, check);
}

TEST_CASE("Every design spec range is refused outside and stated in validate()'s message", "[config][design]") {
  using D = DesignSpec<double>;
  const D valid{};
  const auto v = [](const D& d) { return validate(d); };
  const char* (*check)(const D&) = v;
  REQUIRE(check(valid) == nullptr);
  check_field<D>(
      valid, ranges::control_rate, "control_rate", [](D& d, double x) { d.control_rate = x; }, check);
  check_field<D>(
      valid, ranges::budget_mass, "budget.mass", [](D& d, double x) { d.budget.mass = x; }, check);
  check_field<D>(
      valid, ranges::budget_inertia, "budget.inertia", [](D& d, double x) { d.budget.inertia = x; }, check);
  check_field<D>(
      valid, ranges::budget_wind_speed, "budget.wind_speed", [](D& d, double x) { d.budget.wind_speed = x; }, check);
  D unknown_law = valid;
  unknown_law.algorithm = static_cast<SlidingAlgorithm>(2);
  REQUIRE(check(unknown_law) != nullptr);
  CHECK(std::string(check(unknown_law)).find("algorithm") != std::string::npos);
}
