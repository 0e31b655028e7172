#include "options.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include <toml++/toml.h>

namespace quadsmc::sim {

double parse_number(const std::string& text) {
  double value = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;  // from_chars refuses a leading '+'
  const auto [ptr, ec] = std::from_chars(begin, end, value, std::chars_format::general);
  if (begin == end || ec != std::errc() || ptr != end) throw std::invalid_argument("not a number");
  if (!std::isfinite(value)) throw std::invalid_argument("not finite");
  return value;
}

std::string format_number(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, ptr) : std::string("nan");
}

namespace {

// A range [lo, hi] with each end open or closed, printed as in "(0, 0.1]".
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  }
};
constexpr double kBig = 1e9;
const Range any{-kBig, kBig, false, false};
const Range positive{0, kBig, true, false};
const Range non_negative{0, kBig, false, false};

struct Option {
  std::string name;     // --name on the command line; section.key in the TOML file
  std::string section;  // TOML table
  std::string key;      // TOML key
  std::string metavar;  // what the value looks like
  std::string unit;
  std::string help;
  std::function<void(SimOptions&, const std::string&)> set;  // throws std::invalid_argument with the range
  std::function<std::string(const SimOptions&)> get;         // current value, TOML syntax
  bool flag = false;    // takes no value on the command line
};

[[noreturn]] void bad_value(const std::string& expected) { throw std::invalid_argument(expected); }

double checked_number(const std::string& text, const Range& r, const std::string& unit) {
  const std::string expected = "expected a number in " + r.text() + (unit.empty() ? "" : " " + unit);
  double v;
  try {
    v = parse_number(text);
  } catch (const std::invalid_argument&) {
    bad_value(expected + ", got '" + text + "'");
  }
  if (!r.contains(v)) bad_value(expected + ", got " + text);
  return v;
}

// The whole text as an integer in [lo, hi]; `kind` names it in the message ("an integer").
template <class Int>
Int checked_integer(const std::string& text, Int lo, Int hi, const char* kind) {
  const std::string expected =
      std::string("expected ") + kind + " in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  Int n = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) bad_value(expected + ", got '" + text + "'");
  if (n < lo || n > hi) bad_value(expected + ", got " + text);
  return n;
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

template <int N>
Eigen::Matrix<double, N, 1> checked_vector(const std::string& text, const Range& r, const std::string& unit) {
  const std::vector<std::string> parts = split(text, ',');
  if (parts.size() != std::size_t(N)) {
    bad_value("expected " + std::to_string(N) + " comma-separated numbers in " + r.text() +
              (unit.empty() ? "" : " " + unit) + ", got '" + text + "'");
  }
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = checked_number(parts[std::size_t(i)], r, unit);
  return v;
}

template <int N>
std::string vector_text(const Eigen::Matrix<double, N, 1>& v) {
  std::string s = "[";
  for (int i = 0; i < N; ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

template <class Enum>
Enum checked_choice(const std::string& text, const std::vector<std::pair<std::string, Enum>>& choices) {
  for (const auto& [name, value] : choices) {
    if (text == name) return value;
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c.first;
  bad_value("expected one of " + list + ", got '" + text + "'");
}
template <class Enum>
std::string choice_name(Enum value, const std::vector<std::pair<std::string, Enum>>& choices) {
  for (const auto& [name, v] : choices) {
    if (v == value) return name;
  }
  return "?";
}

bool checked_bool(const std::string& text) {
  if (text == "true" || text == "on" || text == "1") return true;
  if (text == "false" || text == "off" || text == "0") return false;
  bad_value("expected true or false, got '" + text + "'");
}

const std::vector<std::pair<std::string, TrajectoryKind>> kTrajectories = {
    {"hover", TrajectoryKind::hover},     {"step", TrajectoryKind::step},       {"circle", TrajectoryKind::circle},
    {"helix", TrajectoryKind::helix},     {"figure8", TrajectoryKind::figure8}, {"waypoints", TrajectoryKind::waypoints}};
const std::vector<std::pair<std::string, YawKind>> kYaw = {
    {"constant", YawKind::constant}, {"ramp", YawKind::ramp}, {"sinusoid", YawKind::sinusoid}};
const std::vector<std::pair<std::string, PlantModel>> kPlants = {{"paper", PlantModel::paper},
                                                                 {"rigid", PlantModel::rigid_body}};
const std::vector<std::pair<std::string, RotorModel>> kRotors = {{"ideal", RotorModel::ideal},
                                                                 {"dc", RotorModel::dc_motor}};
const std::vector<std::pair<std::string, SwitchingFunction>> kSwitching = {
    {"sign", SwitchingFunction::sign}, {"sat", SwitchingFunction::saturation}, {"tanh", SwitchingFunction::tanh}};
const std::vector<std::pair<std::string, DesiredAngleDerivatives>> kDerivatives = {
    {"zero", DesiredAngleDerivatives::zero}, {"filter", DesiredAngleDerivatives::command_filter}};
const std::vector<std::pair<std::string, AttitudeExtraction>> kExtraction = {
    {"paper", AttitudeExtraction::paper_model}, {"rigid", AttitudeExtraction::rigid_body}};

// Builders for the common kinds of option.
Option number(std::string name, std::string section, std::string key, std::string unit, Range r,
              std::function<double&(SimOptions&)> field, std::string help) {
  Option o{name, section, key, "NUM", unit, help, nullptr, nullptr};
  o.set = [field, r, unit](SimOptions& s, const std::string& v) { field(s) = checked_number(v, r, unit); };
  o.get = [field](const SimOptions& s) { return format_number(field(const_cast<SimOptions&>(s))); };
  o.help += " " + r.text();
  return o;
}
template <int N>
Option vector(std::string name, std::string section, std::string key, std::string metavar, std::string unit, Range r,
              std::function<Eigen::Matrix<double, N, 1>&(SimOptions&)> field, std::string help) {
  Option o{name, section, key, metavar, unit, help, nullptr, nullptr};
  o.set = [field, r, unit](SimOptions& s, const std::string& v) { field(s) = checked_vector<N>(v, r, unit); };
  o.get = [field](const SimOptions& s) { return vector_text<N>(field(const_cast<SimOptions&>(s))); };
  o.help += ", each in " + r.text();
  return o;
}
template <class Enum>
Option choice(std::string name, std::string section, std::string key, std::vector<std::pair<std::string, Enum>> choices,
              std::function<Enum&(SimOptions&)> field, std::string help,
              std::function<void(SimOptions&)> after = nullptr) {
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c.first;
  Option o{name, section, key, list, "", help, nullptr, nullptr};
  o.set = [field, choices, after](SimOptions& s, const std::string& v) {
    field(s) = checked_choice(v, choices);
    if (after) after(s);
  };
  o.get = [field, choices](const SimOptions& s) { return quoted(choice_name(field(const_cast<SimOptions&>(s)), choices)); };
  return o;
}
Option boolean(std::string name, std::string section, std::string key, std::function<bool&(SimOptions&)> field,
               std::string help) {
  Option o{name, section, key, "true|false", "", help, nullptr, nullptr};
  o.set = [field](SimOptions& s, const std::string& v) { field(s) = checked_bool(v); };
  o.get = [field](const SimOptions& s) { return field(const_cast<SimOptions&>(s)) ? "true" : "false"; };
  return o;
}

const std::vector<Option>& option_table() {
  static const std::vector<Option> table = [] {
    std::vector<Option> t;
    using S = SimOptions;
    // scenario
    t.push_back(choice<TrajectoryKind>("traj", "scenario", "traj", kTrajectories,
                                       [](S& s) -> TrajectoryKind& { return s.trajectory; },
                                       "reference path"));
    t.push_back(number("duration", "scenario", "duration", "s", {0, 1e6, true, false},
                       [](S& s) -> double& { return s.duration; }, "flight time, a whole number of --dt steps"));
    t.push_back(number("dt", "scenario", "dt", "s", {0, 0.1, true, false}, [](S& s) -> double& { return s.dt; },
                       "physics step"));
    t.push_back(number("control-rate", "scenario", "control_rate", "Hz", {0, 1e6, false, false},
                       [](S& s) -> double& { return s.control_rate; },
                       "controller rate, 0 for the physics rate 1/dt; 1/dt must be a whole multiple of it"));
    t.push_back(vector<3>("center", "scenario", "center", "X,Y,Z", "m", any,
                          [](S& s) -> Vec3& { return s.path.center; }, "centre of circle/helix/figure8, hover point, step start"));
    t.push_back(number("radius", "scenario", "radius", "m", {0, 1000, true, false},
                       [](S& s) -> double& { return s.path.radius; }, "circle/helix radius, figure8 half-width"));
    t.push_back(number("rate", "scenario", "rate", "rad/s", {0, 20, true, false},
                       [](S& s) -> double& { return s.path.rate; }, "angular rate along circle/helix/figure8"));
    t.push_back(number("climb-rate", "scenario", "climb_rate", "m/s", {-10, 10, false, false},
                       [](S& s) -> double& { return s.path.climb_rate; }, "helix vertical speed"));
    t.push_back(vector<3>("step-offset", "scenario", "step_offset", "X,Y,Z", "m", {-1000, 1000, false, false},
                          [](S& s) -> Vec3& { return s.path.step_offset; }, "size of the step"));
    t.push_back(number("step-time", "scenario", "step_time", "s", non_negative,
                       [](S& s) -> double& { return s.path.step_time; }, "instant of the step"));
    {
      Option o{"waypoints", "scenario", "waypoints", "X,Y,Z;X,Y,Z;...", "m",
               "points of the waypoints path (at least 2), each coordinate in [-1e4, 1e4]", nullptr, nullptr};
      o.set = [](S& s, const std::string& v) {
        std::vector<Vec3> points;
        for (const std::string& p : split(v, ';')) points.push_back(checked_vector<3>(p, {-1e4, 1e4, false, false}, "m"));
        if (points.size() < 2) bad_value("expected at least 2 points X,Y,Z;X,Y,Z, got '" + v + "'");
        s.waypoints = points;
      };
      o.get = [](const S& s) {
        std::string text;
        for (const Vec3& p : s.waypoints) {
          text += (text.empty() ? "" : ";") + format_number(p[0]) + "," + format_number(p[1]) + "," + format_number(p[2]);
        }
        return quoted(text);
      };
      t.push_back(o);
    }
    t.push_back(number("segment-time", "scenario", "segment_time", "s", {0, 1e5, true, false},
                       [](S& s) -> double& { return s.segment_time; }, "duration of each waypoint segment"));
    t.push_back(choice<YawKind>("yaw", "scenario", "yaw", kYaw, [](S& s) -> YawKind& { return s.yaw.kind; },
                                "yaw reference"));
    t.push_back(number("yaw0", "scenario", "yaw0", "rad", {-100, 100, false, false},
                       [](S& s) -> double& { return s.yaw.yaw0; }, "initial yaw reference"));
    t.push_back(number("yaw-rate", "scenario", "yaw_rate", "rad/s", {-10, 10, false, false},
                       [](S& s) -> double& { return s.yaw.rate; }, "yaw ramp rate"));
    t.push_back(number("yaw-amplitude", "scenario", "yaw_amplitude", "rad", {0, 10, false, false},
                       [](S& s) -> double& { return s.yaw.amplitude; }, "yaw sinusoid amplitude"));
    t.push_back(number("yaw-frequency", "scenario", "yaw_frequency", "rad/s", {0, 20, false, false},
                       [](S& s) -> double& { return s.yaw.frequency; }, "yaw sinusoid angular frequency"));
    t.push_back(vector<3>("initial-position", "scenario", "initial_position", "X,Y,Z", "m", any,
                          [](S& s) -> Vec3& { return s.initial_position; }, "start position"));
    t.push_back(vector<3>("initial-velocity", "scenario", "initial_velocity", "VX,VY,VZ", "m/s", {-100, 100, false, false},
                          [](S& s) -> Vec3& { return s.initial_velocity; }, "start velocity"));
    t.push_back(vector<3>("initial-attitude", "scenario", "initial_attitude", "PSI,THETA,PHI", "rad", {-1.4, 1.4, false, false},
                          [](S& s) -> Vec3& { return s.initial_attitude; }, "start yaw, pitch, roll"));
    // plant
    t.push_back(choice<PlantModel>("plant", "plant", "model", kPlants, [](S& s) -> PlantModel& { return s.plant; },
                                   "paper: eq. (1) and Euler-Lagrange; rigid: u R e3 with yaw, Newton-Euler, drag"));
    t.push_back(choice<RotorModel>("rotors", "plant", "rotors", kRotors, [](S& s) -> RotorModel& { return s.rotors; },
                                   "ideal: speeds follow the command; dc: eq. (14) driven by voltages"));
    t.push_back(boolean("rotor-feedback", "plant", "rotor_feedback", [](S& s) -> bool& { return s.rotor_feedback; },
                        "close the rotor speed loop on measured speeds (dc rotors)"));
    t.push_back(boolean("aero", "plant", "aerodynamic_friction", [](S& s) -> bool& { return s.aerodynamic_friction; },
                        "rigid plant: friction Kfa and drag Kft"));
    t.push_back(boolean("gyro", "plant", "gyroscopic", [](S& s) -> bool& { return s.gyroscopic; },
                        "rigid plant: rotor gyroscopic torque"));
    t.push_back(vector<3>("wind", "plant", "wind_force", "FX,FY,FZ", "N", {-100, 100, false, false},
                          [](S& s) -> Vec3& { return s.wind_force; }, "constant external force, inertial frame (rigid plant)"));
    t.push_back(vector<3>("disturbance-torque", "plant", "disturbance_torque", "TX,TY,TZ", "N m", {-10, 10, false, false},
                          [](S& s) -> Vec3& { return s.disturbance_torque; }, "constant external torque, body frame (rigid plant)"));
    t.push_back(number("mass-error", "plant", "mass_error", "", {-0.9, 10, false, false},
                       [](S& s) -> double& { return s.mass_error; }, "plant mass = vehicle mass x (1 + this)"));
    t.push_back(number("inertia-error", "plant", "inertia_error", "", {-0.9, 10, false, false},
                       [](S& s) -> double& { return s.inertia_error; }, "plant inertia = vehicle inertia x (1 + this)"));
    // vehicle (the controller's model; the plant's before mismatch)
    t.push_back(number("mass", "vehicle", "mass", "kg", positive, [](S& s) -> double& { return s.vehicle.mass; }, "mass m"));
    t.push_back(number("arm", "vehicle", "arm_length", "m", positive, [](S& s) -> double& { return s.vehicle.arm_length; },
                       "arm length l"));
    t.push_back(number("gravity", "vehicle", "gravity", "m/s^2", positive, [](S& s) -> double& { return s.vehicle.gravity; },
                       "gravity g"));
    t.push_back(vector<3>("inertia", "vehicle", "inertia", "IXX,IYY,IZZ", "kg m^2", positive,
                          [](S& s) -> Vec3& { return s.vehicle.inertia; }, "principal inertia"));
    t.push_back(vector<3>("rotational-friction", "vehicle", "rotational_friction", "KX,KY,KZ", "N m s^2", non_negative,
                          [](S& s) -> Vec3& { return s.vehicle.rotational_friction; }, "Kfa"));
    t.push_back(vector<3>("translational-drag", "vehicle", "translational_drag", "KX,KY,KZ", "N s/m", non_negative,
                          [](S& s) -> Vec3& { return s.vehicle.translational_drag; }, "Kft"));
    t.push_back(number("kf", "vehicle", "thrust_coeff", "N s^2", positive,
                       [](S& s) -> double& { return s.vehicle.rotor.thrust_coeff; }, "thrust coefficient"));
    t.push_back(number("kd", "vehicle", "drag_coeff", "N m s^2", positive,
                       [](S& s) -> double& { return s.vehicle.rotor.drag_coeff; }, "rotor drag coefficient"));
    t.push_back(number("jr", "vehicle", "rotor_inertia", "kg m^2", non_negative,
                       [](S& s) -> double& { return s.vehicle.rotor.rotor_inertia; }, "rotor inertia"));
    t.push_back(number("motor-gain", "vehicle", "motor_gain", "rad/s^2/V", positive,
                       [](S& s) -> double& { return s.vehicle.rotor.motor_gain; }, "b of eq. (14)"));
    t.push_back(number("beta0", "vehicle", "friction_const", "rad/s^2", non_negative,
                       [](S& s) -> double& { return s.vehicle.rotor.friction_const; }, "beta0 of eq. (14)"));
    t.push_back(number("beta1", "vehicle", "friction_lin", "1/s", non_negative,
                       [](S& s) -> double& { return s.vehicle.rotor.friction_lin; }, "beta1 of eq. (14)"));
    t.push_back(number("beta2", "vehicle", "friction_quad", "1/rad", non_negative,
                       [](S& s) -> double& { return s.vehicle.rotor.friction_quad; }, "beta2 of eq. (14)"));
    t.push_back(number("vmax", "vehicle", "voltage_max", "V", positive,
                       [](S& s) -> double& { return s.vehicle.rotor.voltage_max; }, "supply voltage"));
    // controller
    t.push_back(vector<6>("lambda", "gains", "lambda", "X,Y,Z,PSI,THETA,PHI", "1/s", positive,
                          [](S& s) -> Vector6<double>& { return s.controller.gains.lambda; }, "surface slopes lambda_1..6"));
    t.push_back(vector<6>("k", "gains", "k", "X,Y,Z,PSI,THETA,PHI", "m/s^2 | rad/s^2", non_negative,
                          [](S& s) -> Vector6<double>& { return s.controller.gains.k; }, "switching gains k_1..6"));
    t.push_back(vector<6>("boundary-layer", "gains", "boundary_layer", "X,Y,Z,PSI,THETA,PHI", "m/s | rad/s", positive,
                          [](S& s) -> Vector6<double>& { return s.controller.gains.boundary_layer; },
                          "boundary layer half-widths Phi_1..6"));
    t.push_back(vector<6>("integral", "gains", "integral", "X,Y,Z,PSI,THETA,PHI", "1/s^2", non_negative,
                          [](S& s) -> Vector6<double>& { return s.controller.gains.integral; },
                          "integral surface gains lambda_I (0: the paper's law)"));
    t.push_back(choice<SwitchingFunction>("switching", "gains", "switching", kSwitching,
                                          [](S& s) -> SwitchingFunction& { return s.controller.gains.switching; },
                                          "sign(S), sat(S/Phi) or tanh(S/Phi)"));
    t.push_back(choice<AttitudeExtraction>("extraction", "controller", "extraction", kExtraction,
                                           [](S& s) -> AttitudeExtraction& { return s.controller.extraction; },
                                           "desired roll/pitch formula (default: the plant's)",
                                           [](S& s) { s.extraction_set = true; }));
    t.push_back(choice<DesiredAngleDerivatives>("angle-derivatives", "controller", "angle_derivatives", kDerivatives,
                                                [](S& s) -> DesiredAngleDerivatives& { return s.controller.angle_derivatives; },
                                                "desired roll/pitch derivatives: zero or command filter"));
    t.push_back(number("filter-frequency", "controller", "filter_frequency", "rad/s", {0, 1e4, true, false},
                       [](S& s) -> double& { return s.controller.limits.command_filter_frequency; }, "command filter natural frequency"));
    t.push_back(number("max-tilt", "controller", "max_tilt", "rad", {0, 1.5, true, true},
                       [](S& s) -> double& { return s.controller.limits.max_tilt; }, "limit on desired roll/pitch"));
    t.push_back(number("min-vertical-accel", "controller", "min_vertical_accel", "m/s^2", positive,
                       [](S& s) -> double& { return s.controller.limits.min_vertical_accel; }, "floor of U_z"));
    t.push_back(number("min-thrust-cosine", "controller", "min_thrust_cosine", "", {0, 1, true, false},
                       [](S& s) -> double& { return s.controller.limits.min_thrust_cosine; },
                       "below this cos(theta)cos(phi) the thrust ramps to 0"));
    t.push_back(number("rotor-speed-gain", "controller", "rotor_speed_gain", "1/s", non_negative,
                       [](S& s) -> double& { return s.controller.limits.rotor_speed_gain; }, "rotor speed loop bandwidth"));
    t.push_back(number("max-integral-accel", "controller", "max_integral_accel", "m/s^2 | rad/s^2", non_negative,
                       [](S& s) -> double& { return s.controller.limits.max_integral_accel; },
                       "anti-windup bound on lambda_I int(e)"));
    // noise
    t.push_back(number("noise-attitude", "noise", "attitude", "rad", {0, 1, false, false},
                       [](S& s) -> double& { return s.noise_attitude; }, "std dev on measured psi, theta, phi (paper Fig. 7)"));
    t.push_back(number("noise-rates", "noise", "rates", "rad/s", {0, 10, false, false},
                       [](S& s) -> double& { return s.noise_rates; }, "std dev on measured Euler rates"));
    t.push_back(number("noise-position", "noise", "position", "m", {0, 10, false, false},
                       [](S& s) -> double& { return s.noise_position; }, "std dev on measured x, y, z"));
    t.push_back(number("noise-velocity", "noise", "velocity", "m/s", {0, 10, false, false},
                       [](S& s) -> double& { return s.noise_velocity; }, "std dev on measured velocities"));
    {
      Option o{"seed", "noise", "seed", "N", "", "seed of the noise generator, an integer in [0, 2^64)", nullptr, nullptr};
      o.set = [](S& s, const std::string& v) {
        s.seed = checked_integer<std::uint64_t>(v, 0, ~std::uint64_t(0), "an integer");
      };
      o.get = [](const S& s) { return std::to_string(s.seed); };
      t.push_back(o);
    }
    // output
    {
      Option o{"out", "output", "out", "PATH", "", "CSV file, - for standard output (default quad_sim_<traj>.csv)", nullptr, nullptr};
      o.set = [](S& s, const std::string& v) {
        if (v.empty()) bad_value("expected a file path or -, got an empty string");
        s.out = v;
      };
      o.get = [](const S& s) { return quoted(default_output_path(s)); };
      t.push_back(o);
    }
    {
      Option o{"log-every", "output", "log_every", "N", "", "write one row every N physics steps, N in [1, 1e9]", nullptr, nullptr};
      o.set = [](S& s, const std::string& v) {
        const double n = checked_number(v, {1, 1e9, false, false}, "");
        if (n - std::floor(n) > 0) bad_value("expected a whole number in [1, 1e9], got " + v);
        s.log_every = static_cast<std::int64_t>(n);
      };
      o.get = [](const S& s) { return std::to_string(s.log_every); };
      t.push_back(o);
    }
    t.push_back(number("settle-time", "output", "settle_time", "s", non_negative,
                       [](S& s) -> double& { return s.settle_time; }, "error statistics start at this time"));
    {
      Option o{"plot", "output", "plot", "DIR", "", "render the PNG figures of the run into DIR (gnuplot)", nullptr, nullptr};
      o.set = [](S& s, const std::string& v) {
        if (v.empty()) bad_value("expected a directory, got an empty string");
        s.plot_dir = v;
      };
      o.get = [](const S& s) { return s.plot_dir.empty() ? std::string() : quoted(s.plot_dir); };
      t.push_back(o);
    }
    {
      Option o{"no-output", "output", "no_output", "", "", "run and print the summary only, write no CSV", nullptr, nullptr};
      o.flag = true;
      o.set = [](S& s, const std::string& v) { s.no_output = checked_bool(v); };
      o.get = [](const S& s) { return s.no_output ? "true" : "false"; };
      t.push_back(o);
    }
    // batch
    const auto whole = [](std::string name, std::string key, std::int64_t lo, std::int64_t hi,
                          std::function<std::int64_t&(S&)> field, std::string help) {
      Option o{name, "batch", key, "N", "", help + " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]", nullptr, nullptr};
      o.set = [field, lo, hi](S& s, const std::string& v) { field(s) = checked_integer(v, lo, hi, "a whole number"); };
      o.get = [field](const S& s) { return std::to_string(field(const_cast<S&>(s))); };
      return o;
    };
    t.push_back(whole("batch", "flights", 0, 100000000, [](S& s) -> std::int64_t& { return s.batch_flights; },
                      "Monte-Carlo: fly N independent flights, write one summary row each (0: one flight)"));
    t.push_back(whole("threads", "threads", 0, 1024, [](S& s) -> std::int64_t& { return s.threads; },
                      "batch worker threads, 0 for every core"));
    t.push_back(number("mc-mass-error", "batch", "mass_error_sigma", "", {0, 1, false, false},
                       [](S& s) -> double& { return s.mc_mass_error; }, "std dev of each flight's relative mass error"));
    t.push_back(number("mc-inertia-error", "batch", "inertia_error_sigma", "", {0, 1, false, false},
                       [](S& s) -> double& { return s.mc_inertia_error; }, "std dev of each flight's relative inertia error"));
    t.push_back(number("mc-wind", "batch", "wind_sigma", "N", {0, 10, false, false},
                       [](S& s) -> double& { return s.mc_wind; }, "std dev of each flight's horizontal wind force components"));
    {
      Option o{"progress", "batch", "progress", "", "", "show batch progress on standard error", nullptr, nullptr};
      o.flag = true;
      o.set = [](S& s, const std::string& v) { s.progress = checked_bool(v); };
      o.get = [](const S& s) { return s.progress ? "true" : "false"; };
      t.push_back(o);
    }
    return t;
  }();
  return table;
}

const Option* find_option(const std::string& name) {
  for (const Option& o : option_table()) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

void apply(SimOptions& s, const Option& o, const std::string& value, const std::string& where) {
  try {
    o.set(s, value);
  } catch (const std::invalid_argument& e) {
    throw UsageError(where + e.what());
  }
}

// TOML scalar or array as the text the command line would give.
std::string toml_text(const toml::node& node, const std::string& where) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) return f->get() > 0 ? "inf" : (f->get() < 0 ? "-inf" : "nan");
    return format_number(f->get());
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string text;
    for (const toml::node& element : *a) {
      if (element.is_array()) {  // waypoints as [[x, y, z], ...]
        text += (text.empty() ? "" : ";") + toml_text(element, where);
      } else {
        text += (text.empty() ? "" : ",") + toml_text(element, where);
      }
    }
    return text;
  }
  throw UsageError(where + "unsupported value type");
}

}  // namespace

void apply_config_text(SimOptions& s, const std::string& text, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    std::ostringstream m;
    m << "--config: " << path;
    if (begin.line > 0) m << ":" << begin.line << ":" << begin.column;
    m << ": " << e.description();
    throw UsageError(m.str());
  }
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    const auto line_of = [&](const toml::node& n) {
      return path + ":" + std::to_string(n.source().begin.line) + ": ";
    };
    const toml::table* table = section_node.as_table();
    if (table == nullptr) {
      throw UsageError("--config: " + line_of(section_node) + "'" + section +
                       "' must be a table ([scenario], [plant], [vehicle], [gains], [controller], [noise], [output])");
    }
    for (const auto& [key, node] : *table) {
      const Option* option = nullptr;
      for (const Option& o : option_table()) {
        if (o.section == section && o.key == key.str()) option = &o;
      }
      const std::string where = "--config: " + line_of(node) + section + "." + std::string(key.str()) + ": ";
      if (option == nullptr) throw UsageError(where + "unknown key (see quad_sim --help for the keys)");
      apply(s, *option, toml_text(node, where), where);
    }
  }
}

namespace {
void read_config_file(SimOptions& s, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("--config: cannot read " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UsageError("--config: cannot read " + path);
  apply_config_text(s, text.str(), path);
}
}  // namespace

std::string trajectory_name(TrajectoryKind k) { return choice_name(k, kTrajectories); }

std::string default_output_path(const SimOptions& o) {
  if (!o.out.empty()) return o.out;
  return "quad_sim_" + trajectory_name(o.trajectory) + (o.batch_flights > 0 ? "_batch.csv" : ".csv");
}

SimOptions parse_options(const std::vector<std::string>& args) {
  SimOptions s;
  // --config first, wherever it stands, so the command line overrides the file.
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string value;
    if (args[i] == "--config") {
      if (i + 1 >= args.size()) throw UsageError("--config: expected a file path");
      value = args[i + 1];
    } else if (args[i].rfind("--config=", 0) == 0) {
      value = args[i].substr(9);
    } else {
      continue;
    }
    if (!s.config_file.empty()) throw UsageError("--config: given twice");
    if (value.empty()) throw UsageError("--config: expected a file path, got an empty string");
    s.config_file = value;
  }
  if (!s.config_file.empty()) read_config_file(s, s.config_file);

  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      s.help = true;
      continue;
    }
    if (arg == "--version") {
      s.version = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      throw UsageError("unexpected argument '" + arg + "' (options start with --; see quad_sim --help)");
    }
    std::string name = arg.substr(2), value;
    bool has_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    if (name == "config") {
      if (!has_value) ++i;
      continue;
    }
    const Option* o = find_option(name);
    if (o == nullptr) throw UsageError("--" + name + ": unknown option (see quad_sim --help)");
    if (o->flag && !has_value) {
      value = "true";
    } else if (!has_value) {
      if (i + 1 >= args.size()) throw UsageError("--" + name + ": missing value (" + o->metavar + ")");
      value = args[++i];
    }
    apply(s, *o, value, "--" + name + ": ");
  }
  if (!(s.control_rate > 0)) s.control_rate = 1.0 / s.dt;
  if (!s.extraction_set) {
    s.controller.extraction =
        s.plant == PlantModel::paper ? AttitudeExtraction::paper_model : AttitudeExtraction::rigid_body;
  }
  return s;
}

std::vector<std::string> describe_options(const SimOptions& s) {
  std::vector<std::string> lines;
  std::string section;
  for (const Option& o : option_table()) {
    if (o.section != section) {
      section = o.section;
      lines.push_back("[" + section + "]");
    }
    const std::string value = o.get(s);
    if (!value.empty()) lines.push_back(o.key + " = " + value);  // unset options (--plot) are left out
  }
  return lines;
}

std::string help_text() {
  std::ostringstream h;
  h << "usage: quad_sim [--traj circle] [options]\n"
       "Simulates the sliding-mode control of the paper's quadrotor (Zeghlache) and writes the\n"
       "trajectory as CSV. Numbers use '.' as decimal point whatever the locale.\n\n"
       "  --help                 this text\n"
       "  --version              program and library version\n"
       "  --config FILE          TOML parameter file ([section] key = value, keys below);\n"
       "                         options on the command line override it\n";
  const SimOptions defaults = parse_options({});
  std::string section;
  for (const Option& o : option_table()) {
    if (o.section != section) {
      section = o.section;
      h << "\n [" << section << "]\n";
    }
    std::string left = "  --" + o.name + (o.flag ? "" : " " + o.metavar);
    if (left.size() < 25) left.resize(25, ' '); else left += "\n" + std::string(25, ' ');
    h << left << o.help;
    if (!o.unit.empty()) h << " (" << o.unit << ")";
    const std::string value = o.get(defaults);
    h << "\n" << std::string(25, ' ') << "default " << (value.empty() ? "none" : value) << "; file key " << o.section
      << "." << o.key << "\n";
  }
  h << "\nExit status: 0 done, 2 bad input, 3 the flight diverged (rows kept in *.FAILED.csv), 1 other errors.\n";
  return h.str();
}

}  // namespace quadsmc::sim
