#include "scenario/option_table.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace quadsmc::sim {

std::string range_text(const Range& r) {
  return std::string(r.lo_open ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) +
         (r.hi_open ? ")" : "]");
}

namespace {

// ---- value codecs: text to value (throwing std::invalid_argument with the range) and back ----

[[noreturn]] void bad_value(const std::string& expected) { throw std::invalid_argument(expected); }

std::string with_unit(const std::string& text, const char* unit) { return *unit ? text + " " + unit : text; }

double checked_number(const std::string& text, const Range& r, const char* unit) {
  const std::string expected = with_unit("expected a number in " + range_text(r), unit);
  double v;
  try {
    v = parse_number(text);
  } catch (const std::invalid_argument&) {
    bad_value(expected + ", got " + echo(text));
  }
  if (!r.contains(v)) bad_value(expected + ", got " + text);
  return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : text) {
    if (c == sep) {
      parts.push_back(current);
      current.clear();
    } else if (c != ' ') {
      current += c;
    }
  }
  parts.push_back(current);
  return parts;
}

double checked_value(double v, const Range& r, const char* unit) {
  if (!std::isfinite(v) || !r.contains(v)) {
    bad_value(with_unit("expected a number in " + range_text(r), unit) + ", got " + format_number(v));
  }
  return v;
}

template <int N>
Eigen::Matrix<double, N, 1> checked_vector(const std::string& text, const Range& r, const char* unit) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != std::size_t(N)) {
    bad_value(with_unit("expected " + std::to_string(N) + " comma-separated numbers in " + range_text(r), unit) +
              ", got " + echo(text));
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = checked_number(parts[std::size_t(i)], r, unit);
  return v;
}

// A number as TOML reads it back to the same double: "3" is TOML's integer 3, which is fine,
// but "-0" would be the integer 0, so negative zero is written "-0.0".
std::string toml_number(double v) {
  return std::fpclassify(v) == FP_ZERO && std::signbit(v) ? "-0.0" : format_number(v);
}

template <int N>
std::string vector_text(const Eigen::Matrix<double, N, 1>& v) {
  std::string s = "[";
  for (int i = 0; i < N; ++i) s += (i ? ", " : "") + toml_number(v[i]);
  return s + "]";
}

// The whole text as an integer in [lo, hi].
template <class Int>
Int checked_integer(const std::string& text, Int lo, Int hi) {
  const std::string expected = "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  Int n = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    bad_value(expected + ", got " + echo(text));
  if (n < lo || n > hi) bad_value(expected + ", got " + text);
  return n;
}

bool checked_bool(const std::string& text) {
  if (text == "true" || text == "on" || text == "1") return true;
  if (text == "false" || text == "off" || text == "0") return false;
  bad_value("expected true or false, got " + echo(text));
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

template <class Enum>
struct Choice {
  const char* name;
  Enum value;
};

template <class Enum, std::size_t N>
Enum checked_choice(const std::string& text, const Choice<Enum> (&choices)[N]) {
  for (const Choice<Enum>& c : choices) {
    if (text == c.name) return c.value;
  }
  std::string list;
  for (const Choice<Enum>& c : choices) list += (list.empty() ? "" : ", ") + std::string(c.name);
  bad_value("expected one of " + list + ", got " + echo(text));
}

constexpr Choice<TrajectoryKind> kTrajectories[] = {
    {"hover", TrajectoryKind::hover}, {"step", TrajectoryKind::step},       {"circle", TrajectoryKind::circle},
    {"helix", TrajectoryKind::helix}, {"figure8", TrajectoryKind::figure8}, {"waypoints", TrajectoryKind::waypoints}};
constexpr Choice<YawKind> kYaw[] = {
    {"constant", YawKind::constant}, {"ramp", YawKind::ramp}, {"sinusoid", YawKind::sinusoid}};
constexpr Choice<PlantModel> kPlants[] = {{"paper", PlantModel::paper}, {"rigid", PlantModel::rigid_body}};
constexpr Choice<RotorModel> kRotors[] = {
    {"ideal", RotorModel::ideal}, {"dc", RotorModel::dc_motor}, {"first-order", RotorModel::first_order}};
constexpr Choice<Precision> kPrecisions[] = {{"double", Precision::double_precision},
                                             {"float", Precision::single_precision}};
constexpr Choice<Engine> kEngines[] = {
    {"auto", Engine::automatic}, {"scalar", Engine::scalar}, {"sse2", Engine::sse2}, {"avx2", Engine::avx2}};
constexpr Choice<AirframeLayout> kAirframes[] = {{"plus", AirframeLayout::plus},
                                                 {"x", AirframeLayout::x},
                                                 {"px4-quad-x", AirframeLayout::px4_quad_x},
                                                 {"betaflight-quad-x", AirframeLayout::betaflight_quad_x}};
constexpr Choice<SwitchingFunction> kSwitching[] = {
    {"sign", SwitchingFunction::sign}, {"sat", SwitchingFunction::saturation}, {"tanh", SwitchingFunction::tanh}};
constexpr Choice<SlidingAlgorithm> kAlgorithm[] = {{"first-order", SlidingAlgorithm::first_order},
                                                   {"super-twisting", SlidingAlgorithm::super_twisting}};
constexpr Choice<ControllerKind> kControllerKind[] = {
    {"smc", ControllerKind::sliding_mode}, {"geometric", ControllerKind::geometric}, {"pid", ControllerKind::pid}};
constexpr Choice<DesiredAngleDerivatives> kDerivatives[] = {{"zero", DesiredAngleDerivatives::zero},
                                                            {"filter", DesiredAngleDerivatives::command_filter}};
constexpr Choice<AttitudeExtraction> kExtraction[] = {{"paper", AttitudeExtraction::paper_model},
                                                      {"rigid", AttitudeExtraction::rigid_body}};

// A field of the options reached through a chain of members from one of their parts
// (SimOptions::scenario, ::batch or ::run): (options .* Part .* ... .* Path).
template <auto Part, auto... Path>
struct Field {
  /// Only a scenario's fields can be set on a Scenario alone (what a campaign draws and sweeps).
  static constexpr bool in_scenario = std::is_same_v<decltype(Part), Scenario SimOptions::*>;
  template <class Options>
  static auto& of(Options& s) {
    return in(s.*Part);
  }
  template <class PartT>
  static auto& in(PartT& p) {
    return (p.*....*Path);
  }
};

template <class F>
struct Number {
  static constexpr ValueKind kind = ValueKind::number;
  static void set(SimOptions& s, const std::string& v, const Option& o) {
    F::of(s) = checked_number(v, *o.range, o.unit);
  }
  static std::string get(const SimOptions& s, const Option&) { return toml_number(F::of(s)); }
  static constexpr bool scenario_value = F::in_scenario;
  static void set_value(Scenario& s, int index, double v, const Option& o) {
    if (index >= 0) bad_value("a number has no component " + std::to_string(index));
    F::in(s) = checked_value(v, *o.range, o.unit);
  }
};
template <class F, int N>
struct Vector {
  static constexpr ValueKind kind = ValueKind::numbers;
  static void set(SimOptions& s, const std::string& v, const Option& o) {
    F::of(s) = checked_vector<N>(v, *o.range, o.unit);
  }
  static std::string get(const SimOptions& s, const Option&) { return vector_text<N>(F::of(s)); }
  static constexpr bool scenario_value = F::in_scenario;
  static void set_value(Scenario& s, int index, double v, const Option& o) {
    if (index < 0 || index >= N)
      bad_value("expected a component in [0, " + std::to_string(N - 1) + "], got " + std::to_string(index));
    F::in(s)[index] = checked_value(v, *o.range, o.unit);
  }
};
template <class F>
struct Whole {  // a whole number within the row's range
  static constexpr ValueKind kind = ValueKind::integer;
  static void set(SimOptions& s, const std::string& v, const Option& o) {
    F::of(s) = checked_integer<std::int64_t>(v, std::int64_t(o.range->lo), std::int64_t(o.range->hi));
  }
  static std::string get(const SimOptions& s, const Option&) { return std::to_string(F::of(s)); }
};
template <class F>
struct Boolean {
  static constexpr ValueKind kind = ValueKind::boolean;
  static void set(SimOptions& s, const std::string& v, const Option&) { F::of(s) = checked_bool(v); }
  static std::string get(const SimOptions& s, const Option&) { return F::of(s) ? "true" : "false"; }
};
template <class F, const auto& Choices>
struct OneOf {
  static constexpr ValueKind kind = ValueKind::text;
  static void set(SimOptions& s, const std::string& v, const Option&) { F::of(s) = checked_choice(v, Choices); }
  static std::string get(const SimOptions& s, const Option&) {
    for (const auto& c : Choices) {
      if (c.value == F::of(s)) return quoted(c.name);
    }
    return "\"?\"";
  }
};
template <class F>
struct Text {  // a non-empty string; unset (empty) is left out of the provenance
  static constexpr ValueKind kind = ValueKind::text;
  static void set(SimOptions& s, const std::string& v, const Option&) {
    if (v.empty()) bad_value("expected a non-empty value, got an empty string");
    F::of(s) = v;
  }
  static std::string get(const SimOptions& s, const Option&) { return F::of(s).empty() ? "" : quoted(F::of(s)); }
};

// The options whose reading does more than store a value.
struct Waypoints {
  static constexpr ValueKind kind = ValueKind::points;
  static void set(SimOptions& s, const std::string& v, const Option& o) {
    std::vector<Vec3> points;
    for (const std::string& p : split(v, ';')) points.push_back(checked_vector<3>(p, *o.range, o.unit));
    if (points.size() < 2) bad_value("expected at least 2 points X,Y,Z;X,Y,Z, got " + echo(v));
    s.scenario.waypoints = points;
  }
  static std::string get(const SimOptions& s, const Option&) {  // [[x, y, z], ...]
    std::string text;
    for (const Vec3& p : s.scenario.waypoints) text += (text.empty() ? "" : ", ") + vector_text<3>(p);
    return "[" + text + "]";
  }
};

struct Seed {
  static constexpr ValueKind kind = ValueKind::integer;
  static void set(SimOptions& s, const std::string& v, const Option&) {
    s.scenario.seed = checked_integer<std::uint64_t>(v, 0, ~std::uint64_t(0));
  }
  static std::string get(const SimOptions& s, const Option&) { return std::to_string(s.scenario.seed); }
};
struct Output {  // the CSV path; its default depends on the trajectory
  static constexpr ValueKind kind = ValueKind::text;
  static void set(SimOptions& s, const std::string& v, const Option&) {
    if (v.empty()) bad_value("expected a file path or -, got an empty string");
    s.run.out = v;
  }
  static std::string get(const SimOptions& s, const Option&) { return quoted(default_output_path(s)); }
};

// The vehicle preset: parse_options() and apply_config_text() apply it before every other option,
// so that the vehicle's fields given anywhere override it.
struct VehiclePreset {
  static constexpr ValueKind kind = ValueKind::text;
  static void set(SimOptions& s, const std::string& v, const Option&) {
    if (v == "paper") {
      s.scenario.vehicle = presets::paper<double>();
    } else if (v == "crazyflie") {
      s.scenario.vehicle = presets::crazyflie<double>();
    } else if (v == "hummingbird") {
      s.scenario.vehicle = presets::hummingbird<double>();
    } else {
      bad_value("expected one of paper, crazyflie, hummingbird, got " + echo(v));
    }
    s.scenario.vehicle_preset = v;
  }
  static std::string get(const SimOptions& s, const Option&) { return quoted(s.scenario.vehicle_preset); }
};
template <class Base, bool Scenario::*Set>
struct Remembered {  // a choice that records that it was made, else a default of another option's applies
  static constexpr ValueKind kind = Base::kind;
  static void set(SimOptions& s, const std::string& v, const Option& o) {
    Base::set(s, v, o);
    s.scenario.*Set = true;
  }
  static std::string get(const SimOptions& s, const Option& o) { return Base::get(s, o); }
};

// Codec::set_value where the codec has one (a scenario's numbers and vectors), else nullptr.
template <class Codec, class = void>
struct ValueSetter {
  static constexpr void (*set)(Scenario&, int, double, const Option&) = nullptr;
};
template <class Codec>
struct ValueSetter<Codec, std::enable_if_t<Codec::scenario_value>> {
  static constexpr void (*set)(Scenario&, int, double, const Option&) = &Codec::set_value;
};

template <class Codec>
constexpr Option row(const char* name, const char* section, const char* key, const char* metavar, const char* unit,
                     const Range* range, const char* help, bool flag = false) {
  return {name, section, key,        metavar, unit, help, range, &Codec::set, &Codec::get, ValueSetter<Codec>::set,
          flag, true,    Codec::kind};
}
// An option that says how to run, not what to fly: left out of the provenance's parameters.
template <class Codec>
constexpr Option how_to_run(const char* name, const char* section, const char* key, const char* metavar,
                            const Range* range, const char* help, bool flag = false) {
  return {name, section, key,        metavar, "", help, range, &Codec::set, &Codec::get, ValueSetter<Codec>::set,
          flag, false,   Codec::kind};
}

using S = SimOptions;
using Gains = SmcGains<double>;
using Limits = SmcLimits<double>;
using Vehicle = VehicleParams<double>;
using Rotor = RotorParams<double>;
template <auto... Path>
using ScenarioField = Field<&S::scenario, Path...>;
template <auto... Path>
using BatchField = Field<&S::batch, Path...>;
template <auto... Path>
using RunField = Field<&S::run, Path...>;
template <auto... Path>
using Gain = ScenarioField<&Scenario::controller, &SmcConfig<double>::gains, Path...>;
template <auto... Path>
using Limit = ScenarioField<&Scenario::controller, &SmcConfig<double>::limits, Path...>;
template <auto... Path>
using GeometricGain = ScenarioField<&Scenario::geometric, &GeometricConfig<double>::gains, Path...>;
template <auto... Path>
using VehicleField = ScenarioField<&Scenario::vehicle, Path...>;
template <auto... Path>
using RotorField = ScenarioField<&Scenario::vehicle, &Vehicle::rotor, Path...>;

// Ranges of the simulator's own options (the vehicle's and controller's are the library's).
constexpr Range kDuration{0, 1e6, true, false}, kDt{1e-9, 0.1, false, false}, kControlRate{0, 1e6, false, false};
constexpr Range kAnywhere{-1e9, 1e9, false, false}, kRadius{0, 1000, true, false}, kPathRate{0, 20, true, false};
constexpr Range kClimbRate{-10, 10, false, false}, kStepOffset{-1000, 1000, false, false};
constexpr Range kTime{0, 1e9, false, false}, kWaypoint{-1e4, 1e4, false, false}, kSegmentTime{0, 1e5, true, false};
constexpr Range kYaw0{-100, 100, false, false}, kYawRate{-10, 10, false, false}, kYawAmplitude{0, 10, false, false};
constexpr Range kYawFrequency{0, 20, false, false}, kInitialVelocity{-100, 100, false, false};
constexpr Range kInitialAttitude{-1.4, 1.4, false, false}, kWind{-100, 100, false, false};
constexpr Range kTorque{-10, 10, false, false}, kMismatch{-0.9, 10, false, false}, kThrustLoss{0, 0.9, false, false};
constexpr Range kAnimateSpeed{0, 1000, true, false};
constexpr Range kNoiseAngle{0, 1, false, false}, kNoise{0, 10, false, false}, kLogEvery{1, 1e9, false, false};
constexpr Range kFlights{0, 1e8, false, false}, kThreads{0, 1024, false, false}, kSigma{0, 1, false, false};
constexpr Range kWindSigma{0, 10, false, false};
constexpr Range kWindSpeed{-100, 100, false, false};
constexpr Range kMaxSteps{1, 9e15, false, false}, kMaxOutput{0, 9e15, false, false};

constexpr const char* kChannels = "X,Y,Z,PSI,THETA,PHI";

const Option kOptions[] = {
    // scenario
    row<OneOf<ScenarioField<&Scenario::trajectory>, kTrajectories>>(
        "traj", "scenario", "traj", "hover|step|circle|helix|figure8|waypoints", "", nullptr, "reference path"),
    row<Number<ScenarioField<&Scenario::duration>>>("duration", "scenario", "duration", "NUM", "s", &kDuration,
                                                    "flight time, a whole number of --dt steps"),
    row<Number<ScenarioField<&Scenario::dt>>>("dt", "scenario", "dt", "NUM", "s", &kDt, "physics step"),
    row<OneOf<ScenarioField<&Scenario::precision>, kPrecisions>>(
        "precision", "scenario", "precision", "double|float", "", nullptr,
        "the scalar of the plant, the controller and RK4: double, or float as in flight firmware (the figures are "
        "summed in double)"),
    row<Number<ScenarioField<&Scenario::control_rate>>>(
        "control-rate", "scenario", "control_rate", "NUM", "Hz", &kControlRate,
        "controller rate, 0 for the physics rate 1/dt; 1/dt must be a whole multiple of it"),
    row<Vector<ScenarioField<&Scenario::path, &PathParams<double>::center>, 3>>(
        "center", "scenario", "center", "X,Y,Z", "m", &kAnywhere,
        "centre of circle/helix/figure8, hover point, step start"),
    row<Number<ScenarioField<&Scenario::path, &PathParams<double>::radius>>>(
        "radius", "scenario", "radius", "NUM", "m", &kRadius, "circle/helix radius, figure8 half-width"),
    row<Number<ScenarioField<&Scenario::path, &PathParams<double>::rate>>>(
        "rate", "scenario", "rate", "NUM", "rad/s", &kPathRate, "angular rate along circle/helix/figure8"),
    row<Number<ScenarioField<&Scenario::path, &PathParams<double>::climb_rate>>>(
        "climb-rate", "scenario", "climb_rate", "NUM", "m/s", &kClimbRate, "helix vertical speed"),
    row<Vector<ScenarioField<&Scenario::path, &PathParams<double>::step_offset>, 3>>(
        "step-offset", "scenario", "step_offset", "X,Y,Z", "m", &kStepOffset, "size of the step"),
    row<Number<ScenarioField<&Scenario::path, &PathParams<double>::step_time>>>(
        "step-time", "scenario", "step_time", "NUM", "s", &kTime, "instant of the step"),
    row<Waypoints>("waypoints", "scenario", "waypoints", "X,Y,Z;X,Y,Z;...", "m", &kWaypoint,
                   "points of the waypoints path (at least 2)"),
    row<Number<ScenarioField<&Scenario::segment_time>>>("segment-time", "scenario", "segment_time", "NUM", "s",
                                                        &kSegmentTime, "duration of each waypoint segment"),
    row<OneOf<ScenarioField<&Scenario::yaw, &YawParams<double>::kind>, kYaw>>(
        "yaw", "scenario", "yaw", "constant|ramp|sinusoid", "", nullptr, "yaw reference"),
    row<Number<ScenarioField<&Scenario::yaw, &YawParams<double>::yaw0>>>("yaw0", "scenario", "yaw0", "NUM", "rad",
                                                                         &kYaw0, "initial yaw reference"),
    row<Number<ScenarioField<&Scenario::yaw, &YawParams<double>::rate>>>("yaw-rate", "scenario", "yaw_rate", "NUM",
                                                                         "rad/s", &kYawRate, "yaw ramp rate"),
    row<Number<ScenarioField<&Scenario::yaw, &YawParams<double>::amplitude>>>(
        "yaw-amplitude", "scenario", "yaw_amplitude", "NUM", "rad", &kYawAmplitude, "yaw sinusoid amplitude"),
    row<Number<ScenarioField<&Scenario::yaw, &YawParams<double>::frequency>>>(
        "yaw-frequency", "scenario", "yaw_frequency", "NUM", "rad/s", &kYawFrequency, "yaw sinusoid angular frequency"),
    row<Vector<ScenarioField<&Scenario::initial_position>, 3>>("initial-position", "scenario", "initial_position",
                                                               "X,Y,Z", "m", &kAnywhere, "start position"),
    row<Vector<ScenarioField<&Scenario::initial_velocity>, 3>>("initial-velocity", "scenario", "initial_velocity",
                                                               "VX,VY,VZ", "m/s", &kInitialVelocity, "start velocity"),
    row<Vector<ScenarioField<&Scenario::initial_attitude>, 3>>("initial-attitude", "scenario", "initial_attitude",
                                                               "PSI,THETA,PHI", "rad", &kInitialAttitude,
                                                               "start yaw, pitch, roll"),
    // plant
    row<Remembered<OneOf<ScenarioField<&Scenario::plant>, kPlants>, &Scenario::plant_set>>(
        "plant", "plant", "model", "paper|rigid", "", nullptr,
        "paper: eq. (1) and Euler-Lagrange; rigid: u R e3 with yaw, Newton-Euler, drag (default: paper for the paper vehicle, else rigid)"),
    row<Remembered<OneOf<ScenarioField<&Scenario::rotors>, kRotors>, &Scenario::rotors_set>>(
        "rotors", "plant", "rotors", "ideal|dc|first-order", "", nullptr,
        "ideal: speeds follow the command; dc: eq. (14) driven by voltages; first-order: speed lag (default: the vehicle's)"),
    row<Boolean<ScenarioField<&Scenario::rotor_drag>>>("rotor-drag", "plant", "rotor_drag", "true|false", "", nullptr,
                                                       "rigid plant: the rotors' H-forces (vehicle rotor_drag_coeff)"),
    row<Boolean<ScenarioField<&Scenario::inflow>>>("inflow", "plant", "inflow", "true|false", "", nullptr,
                                                   "rigid plant: thrust lost in climb (vehicle inflow_coeff)"),
    row<Vector<ScenarioField<&Scenario::wind_velocity>, 3>>(
        "wind-speed", "plant", "wind_velocity", "VX,VY,VZ",
        "m/s", &kWindSpeed, "steady wind, inertial frame: drag acts on the air-relative velocity (rigid plant)"),
    row<Boolean<ScenarioField<&Scenario::rotor_feedback>>>("rotor-feedback", "plant", "rotor_feedback", "true|false",
                                                           "", nullptr,
                                                           "close the rotor speed loop on measured speeds (dc rotors)"),
    row<Boolean<ScenarioField<&Scenario::aerodynamic_friction>>>("aero", "plant", "aerodynamic_friction", "true|false",
                                                                 "", nullptr, "rigid plant: friction Kfa and drag Kft"),
    row<Boolean<ScenarioField<&Scenario::gyroscopic>>>("gyro", "plant", "gyroscopic", "true|false", "", nullptr,
                                                       "rigid plant: rotor gyroscopic torque"),
    row<Vector<ScenarioField<&Scenario::wind_force>, 3>>("wind", "plant", "wind_force", "FX,FY,FZ", "N", &kWind,
                                                         "constant external force, inertial frame (rigid plant)"),
    row<Vector<ScenarioField<&Scenario::disturbance_torque>, 3>>("disturbance-torque", "plant", "disturbance_torque",
                                                                 "TX,TY,TZ", "N m", &kTorque,
                                                                 "constant external torque, body frame (rigid plant)"),
    row<Number<ScenarioField<&Scenario::mass_error>>>("mass-error", "plant", "mass_error", "NUM", "", &kMismatch,
                                                      "plant mass = vehicle mass x (1 + this)"),
    row<Number<ScenarioField<&Scenario::rotor_drag_error>>>("rotor-drag-error", "plant", "rotor_drag_error", "NUM", "",
                                                            &kMismatch,
                                                            "plant rotor drag coefficient = vehicle's x (1 + this)"),
    row<Number<ScenarioField<&Scenario::inertia_error>>>("inertia-error", "plant", "inertia_error", "NUM", "",
                                                         &kMismatch, "plant inertia = vehicle inertia x (1 + this)"),
    row<Vector<ScenarioField<&Scenario::rotor_thrust_loss>, 4>>(
        "rotor-thrust-loss", "plant", "rotor_thrust_loss", "L1,L2,L3,L4", "", &kThrustLoss,
        "plant rotor i's thrust = (1 - L_i) x what the controller expects (a weak motor), in the layout's numbering"),
    // vehicle (the controller's model; the plant's before mismatch)
    row<VehiclePreset>("vehicle", "vehicle", "preset", "paper|crazyflie|hummingbird", "", nullptr,
                       "vehicle preset (sources: docs/model.md, Parameters); the vehicle options below override it"),
    row<OneOf<VehicleField<&Vehicle::airframe, &Airframe<double>::layout>, kAirframes>>(
        "airframe", "vehicle", "airframe", "plus|x|px4-quad-x|betaflight-quad-x", "", nullptr,
        "rotor layout (x: the Crazyflie's numbering)"),
    row<Number<RotorField<&Rotor::time_constant>>>("motor-time-constant", "vehicle", "time_constant", "NUM", "s",
                                                   &ranges::time_constant, "first-order motors: time constant"),
    row<Number<RotorField<&Rotor::speed_max>>>("speed-max", "vehicle", "speed_max", "NUM", "rad/s", &ranges::speed_max,
                                               "first-order and ideal motors: highest rotor speed"),
    row<Number<VehicleField<&Vehicle::mass>>>("mass", "vehicle", "mass", "NUM", "kg", &ranges::mass, "mass m"),
    row<Number<VehicleField<&Vehicle::arm_length>>>("arm", "vehicle", "arm_length", "NUM", "m", &ranges::arm_length,
                                                    "arm length l"),
    row<Number<VehicleField<&Vehicle::gravity>>>("gravity", "vehicle", "gravity", "NUM", "m/s^2", &ranges::gravity,
                                                 "gravity g"),
    row<Vector<VehicleField<&Vehicle::inertia>, 3>>("inertia", "vehicle", "inertia", "IXX,IYY,IZZ", "kg m^2",
                                                    &ranges::inertia, "principal inertia"),
    row<Vector<VehicleField<&Vehicle::rotational_friction>, 3>>("rotational-friction", "vehicle", "rotational_friction",
                                                                "KX,KY,KZ", "N m s^2", &ranges::rotational_friction,
                                                                "Kfa"),
    row<Vector<VehicleField<&Vehicle::translational_drag>, 3>>("translational-drag", "vehicle", "translational_drag",
                                                               "KX,KY,KZ", "N s/m", &ranges::translational_drag, "Kft"),
    row<Number<RotorField<&Rotor::thrust_coeff>>>("kf", "vehicle", "thrust_coeff", "NUM", "N s^2",
                                                  &ranges::thrust_coeff, "thrust coefficient"),
    row<Number<RotorField<&Rotor::drag_coeff>>>("kd", "vehicle", "drag_coeff", "NUM", "N m s^2", &ranges::drag_coeff,
                                                "rotor drag coefficient"),
    row<Number<RotorField<&Rotor::rotor_drag_coeff>>>("rotor-drag-coeff", "vehicle", "rotor_drag_coeff", "NUM",
                                                      "N s^2/m", &ranges::rotor_drag_coeff,
                                                      "rotor H-force coefficient c_h"),
    row<Number<RotorField<&Rotor::inflow_coeff>>>("inflow-coeff", "vehicle", "inflow_coeff", "NUM", "N s^2/m",
                                                  &ranges::inflow_coeff, "rotor inflow coefficient c_z"),
    row<Number<RotorField<&Rotor::rotor_inertia>>>("jr", "vehicle", "rotor_inertia", "NUM", "kg m^2",
                                                   &ranges::rotor_inertia, "rotor inertia"),
    row<Number<RotorField<&Rotor::motor_gain>>>("motor-gain", "vehicle", "motor_gain", "NUM", "rad/s^2/V",
                                                &ranges::motor_gain, "b of eq. (14)"),
    row<Number<RotorField<&Rotor::friction_const>>>("beta0", "vehicle", "friction_const", "NUM", "rad/s^2",
                                                    &ranges::friction_const, "beta0 of eq. (14)"),
    row<Number<RotorField<&Rotor::friction_lin>>>("beta1", "vehicle", "friction_lin", "NUM", "1/s",
                                                  &ranges::friction_lin, "beta1 of eq. (14)"),
    row<Number<RotorField<&Rotor::friction_quad>>>("beta2", "vehicle", "friction_quad", "NUM", "1/rad",
                                                   &ranges::friction_quad, "beta2 of eq. (14)"),
    row<Number<RotorField<&Rotor::voltage_max>>>("vmax", "vehicle", "voltage_max", "NUM", "V", &ranges::voltage_max,
                                                 "supply voltage"),
    // controller gains
    row<Vector<Gain<&Gains::lambda>, 6>>("lambda", "gains", "lambda", kChannels, "1/s", &ranges::lambda,
                                         "surface slopes lambda_1..6"),
    row<Vector<Gain<&Gains::k>, 6>>("k", "gains", "k", kChannels, "m/s^2 | rad/s^2", &ranges::switching_gain,
                                    "switching gains k_1..6"),
    row<Vector<Gain<&Gains::boundary_layer>, 6>>("boundary-layer", "gains", "boundary_layer", kChannels, "m/s | rad/s",
                                                 &ranges::boundary_layer, "boundary layer half-widths Phi_1..6"),
    row<Vector<Gain<&Gains::integral_gain>, 6>>("integral", "gains", "integral", kChannels, "1/s^2",
                                                &ranges::integral_gain,
                                                "integral surface gains lambda_I (0: the paper's law)"),
    row<OneOf<Gain<&Gains::switching>, kSwitching>>("switching", "gains", "switching", "sign|sat|tanh", "", nullptr,
                                                    "sign(S), sat(S/Phi) or tanh(S/Phi)"),
    row<OneOf<Gain<&Gains::algorithm>, kAlgorithm>>(
        "law", "gains", "law", "first-order|super-twisting", "", nullptr,
        "the law on every surface: eq. (25) with k and the switching function, or super-twisting with k1, k2 "
        "(designed with --design-gains)"),
    row<Vector<Gain<&Gains::twisting_root_gain>, 6>>("k1", "gains", "twisting_root_gain", kChannels,
                                                     "(m/s)^0.5/s | rad^0.5/s^1.5", &ranges::twisting_root_gain,
                                                     "super-twisting gains k1_1..6 of |S|^(1/2) sign(S)"),
    row<Vector<Gain<&Gains::twisting_sign_gain>, 6>>("k2", "gains", "twisting_sign_gain", kChannels, "m/s^3 | rad/s^3",
                                                     &ranges::twisting_sign_gain,
                                                     "super-twisting gains k2_1..6, the rate of w"),
    // the geometric controller's gains (--controller geometric)
    row<Vector<GeometricGain<&GeometricGains<double>::position>, 3>>(
        "geo-kx", "geometric", "position", "KX,KY,KZ", "1/s^2", &ranges::geometric_gain,
        "geometric controller: position gains k_x / m (default: crazyflie-firmware's controller_lee.c)"),
    row<Vector<GeometricGain<&GeometricGains<double>::velocity>, 3>>("geo-kv", "geometric", "velocity", "KX,KY,KZ",
                                                                     "1/s", &ranges::geometric_gain,
                                                                     "geometric controller: velocity gains k_v / m"),
    row<Vector<GeometricGain<&GeometricGains<double>::attitude>, 3>>(
        "geo-kr", "geometric", "attitude", "KX,KY,KZ", "1/s^2", &ranges::geometric_gain,
        "geometric controller: attitude gains k_R / J about body x, y, z"),
    row<Vector<GeometricGain<&GeometricGains<double>::rate>, 3>>(
        "geo-kw", "geometric", "rate", "KX,KY,KZ", "1/s", &ranges::geometric_gain,
        "geometric controller: body-rate gains k_W / J about body x, y, z"),
    row<Boolean<ScenarioField<&Scenario::geometric, &GeometricConfig<double>::jerk_feedforward>>>(
        "geo-jerk", "geometric", "jerk_feedforward", "true|false", "", nullptr,
        "geometric controller: Omega_d from the setpoint's jerk (its acceleration's change between updates)"),
    // controller choices, tuning and limits
    row<OneOf<ScenarioField<&Scenario::controller_kind>, kControllerKind>>(
        "controller", "controller", "type", "smc|geometric|pid", "", nullptr,
        "the controller that flies: quadsmc's sliding-mode controller (--law), the geometric baseline on "
        "SE(3) of Lee et al. with the --geo-* gains, or the cascaded PID of crazyflie-firmware's structure "
        "(its defaults, or designed by --design-gains) (docs/baselines.md)"),
    row<Boolean<ScenarioField<&Scenario::design_gains>>>(
        "design-gains", "controller", "design_gains", "", "", nullptr,
        "replace gains, filter and integrals by the ones designed from the vehicle, "
        "--control-rate and the budget (docs/gain-design.md); the --geo-* gains too (docs/baselines.md)",
        true),
    row<Number<ScenarioField<&Scenario::budget, &UncertaintyBudget<double>::mass>>>(
        "budget-mass", "controller", "budget_mass", "NUM", "", &ranges::budget_mass,
        "design budget: relative mass error"),
    row<Number<ScenarioField<&Scenario::budget, &UncertaintyBudget<double>::inertia>>>(
        "budget-inertia", "controller", "budget_inertia", "NUM", "", &ranges::budget_inertia,
        "design budget: relative inertia error"),
    row<Number<ScenarioField<&Scenario::budget, &UncertaintyBudget<double>::wind_speed>>>(
        "budget-wind", "controller", "budget_wind", "NUM", "m/s", &ranges::budget_wind_speed,
        "design budget: steady wind"),
    row<Number<Limit<&Limits::max_tracking_error>>>("max-tracking-error", "controller", "max_tracking_error", "NUM",
                                                    "m", &ranges::max_tracking_error,
                                                    "tracking envelope: position error"),
    row<Number<Limit<&Limits::max_tracking_tilt>>>("max-tracking-tilt", "controller", "max_tracking_tilt", "NUM", "rad",
                                                   &ranges::max_tracking_tilt, "tracking envelope: tilt"),
    row<Remembered<OneOf<ScenarioField<&Scenario::controller, &SmcConfig<double>::extraction>, kExtraction>,
                   &Scenario::extraction_set>>("extraction", "controller", "extraction", "paper|rigid", "", nullptr,
                                               "desired roll/pitch formula (default: the plant's)"),
    row<OneOf<ScenarioField<&Scenario::controller, &SmcConfig<double>::angle_derivatives>, kDerivatives>>(
        "angle-derivatives", "controller", "angle_derivatives", "zero|filter", "", nullptr,
        "desired roll/pitch derivatives: zero or command filter"),
    row<Number<Gain<&Gains::command_filter_frequency>>>("filter-frequency", "controller", "filter_frequency", "NUM",
                                                        "rad/s", &ranges::command_filter_frequency,
                                                        "command filter natural frequency"),
    row<Number<Limit<&Limits::max_tilt>>>("max-tilt", "controller", "max_tilt", "NUM", "rad", &ranges::max_tilt,
                                          "limit on desired roll/pitch"),
    row<Number<Limit<&Limits::min_vertical_accel>>>("min-vertical-accel", "controller", "min_vertical_accel", "NUM",
                                                    "m/s^2", &ranges::min_vertical_accel, "floor of U_z"),
    row<Number<Limit<&Limits::min_thrust_cosine>>>("min-thrust-cosine", "controller", "min_thrust_cosine", "NUM", "",
                                                   &ranges::min_thrust_cosine,
                                                   "below this cos(theta)cos(phi) the thrust ramps to 0"),
    row<Number<Gain<&Gains::rotor_speed_gain>>>("rotor-speed-gain", "controller", "rotor_speed_gain", "NUM", "1/s",
                                                &ranges::rotor_speed_gain, "rotor speed loop bandwidth"),
    row<Number<Limit<&Limits::max_integral_accel>>>("max-integral-accel", "controller", "max_integral_accel", "NUM",
                                                    "m/s^2 | rad/s^2", &ranges::max_integral_accel,
                                                    "anti-windup bound on lambda_I int(e)"),
    row<Number<ScenarioField<&Scenario::controller, &SmcConfig<double>::reference_model,
                             &ReferenceModelParams<double>::bandwidth>>>(
        "reference-bandwidth", "controller", "reference_bandwidth", "NUM", "rad/s", &ranges::reference_bandwidth,
        "position reference model: bandwidth w_r of its approach to the setpoint (0: off)"),
    row<Number<ScenarioField<&Scenario::controller, &SmcConfig<double>::reference_model,
                             &ReferenceModelParams<double>::max_accel>>>(
        "reference-max-accel", "controller", "reference_max_accel", "NUM", "m/s^2", &ranges::reference_max_accel,
        "position reference model: bound on the acceleration it adds"),
    row<Number<ScenarioField<&Scenario::controller, &SmcConfig<double>::reference_model,
                             &ReferenceModelParams<double>::max_speed>>>(
        "reference-max-speed", "controller", "reference_max_speed", "NUM", "m/s", &ranges::reference_max_speed,
        "position reference model: bound on the velocity it adds"),
    row<Number<ScenarioField<&Scenario::controller, &SmcConfig<double>::reference_model,
                             &ReferenceModelParams<double>::lead_time>>>(
        "reference-lead", "controller", "reference_lead_time", "NUM", "s", &ranges::reference_lead_time,
        "position reference model: the setpoint's acceleration given this far ahead"),
    row<Number<ScenarioField<&Scenario::controller, &SmcConfig<double>::drag_adaptation_gain>>>(
        "drag-adaptation-gain", "controller", "drag_adaptation_gain", "NUM", "1/m^2", &ranges::drag_adaptation_gain,
        "gamma of the horizontal drag adaptation (0: off)"),
    row<Number<ScenarioField<&Scenario::controller, &SmcConfig<double>::max_drag_adaptation>>>(
        "max-drag-adaptation", "controller", "max_drag_adaptation", "NUM", "1/s", &ranges::max_drag_adaptation,
        "bound on the learnt drag rate"),
    // measurement noise
    row<Number<ScenarioField<&Scenario::noise_attitude>>>("noise-attitude", "noise", "attitude", "NUM", "rad",
                                                          &kNoiseAngle,
                                                          "std dev on measured psi, theta, phi (paper Fig. 7)"),
    row<Number<ScenarioField<&Scenario::noise_rates>>>("noise-rates", "noise", "rates", "NUM", "rad/s", &kNoise,
                                                       "std dev on measured Euler rates"),
    row<Number<ScenarioField<&Scenario::noise_position>>>("noise-position", "noise", "position", "NUM", "m", &kNoise,
                                                          "std dev on measured x, y, z"),
    row<Number<ScenarioField<&Scenario::noise_velocity>>>("noise-velocity", "noise", "velocity", "NUM", "m/s", &kNoise,
                                                          "std dev on measured velocities"),
    row<Seed>("seed", "noise", "seed", "N", "", nullptr, "seed of the noise generator, an integer in [0, 2^64)"),
    // output
    row<Output>("out", "output", "out", "PATH", "", nullptr,
                "CSV file, - for standard output (default quad_sim_<traj>.csv)"),
    row<Whole<RunField<&RunSettings::log_every>>>("log-every", "output", "log_every", "N", "", &kLogEvery,
                                                  "write one row every N physics steps"),
    row<Number<ScenarioField<&Scenario::settle_time>>>("settle-time", "output", "settle_time", "NUM", "s", &kTime,
                                                       "error statistics start at this time"),
    row<Text<RunField<&RunSettings::plot_dir>>>("plot", "output", "plot", "DIR", "", nullptr,
                                                "render the PNG figures of the run into DIR (gnuplot)"),
    row<Text<RunField<&RunSettings::animate_gif>>>(
        "animate", "output", "animate", "FILE", "", nullptr,
        "draw the flight as an animated GIF (gnuplot), 25 frames per second"),
    row<Number<RunField<&RunSettings::animate_speed>>>("animate-speed", "output", "animate_speed", "NUM", "",
                                                       &kAnimateSpeed,
                                                       "--animate's playback: flight seconds per second"),
    row<Boolean<RunField<&RunSettings::no_output>>>("no-output", "output", "no_output", "", "", nullptr,
                                                    "run and print the summary only, write no CSV", true),
    row<Whole<RunField<&RunSettings::max_steps>>>("max-steps", "output", "max_steps", "N", "", &kMaxSteps,
                                                  "refuse a run of more physics steps (a batch: all flights)"),
    row<Whole<RunField<&RunSettings::max_output>>>("max-output", "output", "max_output", "BYTES", "", &kMaxOutput,
                                                   "refuse a run whose CSV could grow larger"),
    // batch
    row<Whole<BatchField<&BatchDraws::flights>>>(
        "batch", "batch", "flights", "N", "", &kFlights,
        "Monte-Carlo: fly N independent flights, write one summary row each (0: one flight)"),
    how_to_run<Whole<RunField<&RunSettings::threads>>>(
        "threads", "batch", "threads", "N", &kThreads,
        "batch worker threads, 0 for every core (the results do not depend on it)"),
    row<Number<BatchField<&BatchDraws::mass_error_sigma>>>("mc-mass-error", "batch", "mass_error_sigma", "NUM", "",
                                                           &kSigma, "std dev of each flight's relative mass error"),
    row<Number<BatchField<&BatchDraws::inertia_error_sigma>>>("mc-inertia-error", "batch", "inertia_error_sigma", "NUM",
                                                              "", &kSigma,
                                                              "std dev of each flight's relative inertia error"),
    row<Number<BatchField<&BatchDraws::wind_sigma>>>("mc-wind", "batch", "wind_sigma", "NUM", "N", &kWindSigma,
                                                     "std dev of each flight's horizontal wind force components"),
    how_to_run<OneOf<RunField<&RunSettings::engine>, kEngines>>(
        "engine", "batch", "engine", "auto|scalar|sse2|avx2", nullptr,
        "how the flights' plants are integrated: in SIMD lanes, several flights at once (auto: the widest the "
        "processor has), or one by one (scalar); the results do not depend on it"),
    how_to_run<Boolean<RunField<&RunSettings::progress>>>("progress", "batch", "progress", "", nullptr,
                                                          "show batch progress on standard error", true),
    how_to_run<Boolean<RunField<&RunSettings::resume>>>(
        "resume", "batch", "resume", "", nullptr,
        "complete the batch a killed run left in OUT.partial, without flying its finished flights again", true),
};

}  // namespace

std::string trajectory_name(TrajectoryKind k) {
  for (const Choice<TrajectoryKind>& c : kTrajectories) {
    if (c.value == k) return c.name;
  }
  return "?";
}

Engine engine_named(const std::string& text) { return checked_choice(text, kEngines); }

const Option* option_table_begin() { return std::begin(kOptions); }
const Option* option_table_end() { return std::end(kOptions); }

}  // namespace quadsmc::sim
