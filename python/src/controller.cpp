// The controller in float or double, fed a host's estimator state (ENU/FLU or NED/FRD, the
// quaternion [w, x, y, z]) as the C API is (src/c_api/quadsmc_c.cpp), or the paper's state of
// eq. (22). Bad numbers are not exceptions: they give the controller's safe output and status.
#include <memory>
#include <string>

#include "convert.hpp"

namespace quadsmc::python {

namespace {

using Vehicle = VehicleParams<double>;
using Config = SmcConfig<double>;

// One update's result, held in double (a float controller's values are exact in double).
struct Output {
  ControlOutput<double> out;
  std::uint32_t conversion_status = 0;
};

template <class S>
Output widen(const ControlOutput<S>& o, std::uint32_t conversion) {
  Output w;
  w.out.thrust = double(o.thrust);
  w.out.torque = o.torque.template cast<double>();
  w.out.thrust_request = double(o.thrust_request);
  w.out.torque_request = o.torque_request.template cast<double>();
  w.out.rotor_speed = o.rotor_speed.template cast<double>();
  w.out.voltage = o.voltage.template cast<double>();
  w.out.motor_command = o.motor_command.template cast<double>();
  w.out.surface = o.surface.template cast<double>();
  w.out.accel_command = o.accel_command.template cast<double>();
  w.out.angular_accel_command = o.angular_accel_command.template cast<double>();
  w.out.theta_ref = double(o.theta_ref);
  w.out.phi_ref = double(o.phi_ref);
  w.out.status = o.status;
  w.conversion_status = conversion;
  return w;
}

FrameConvention frame_named(const std::string& frame) {
  if (frame == "enu_flu") return FrameConvention::enu_flu;
  if (frame == "ned_frd") return FrameConvention::ned_frd;
  throw nb::value_error(("frame must be 'enu_flu' or 'ned_frd', got '" + frame + "'").c_str());
}

// The host's estimator state read from Python: position, velocity, quaternion [w, x, y, z], body
// rates, and the measured rotor speeds if given.
struct HostInput {
  EstimatorState<double> state;
  bool measured = false;
  Vector4<double> speeds = Vector4<double>::Zero();
};

HostInput read_host_input(nb::handle position, nb::handle velocity, nb::handle quaternion, nb::handle body_rate,
                          nb::handle rotor_speed) {
  HostInput h;
  h.state.position_W = read_vector<3>(position, "position");
  h.state.velocity_W = read_vector<3>(velocity, "velocity");
  const Vector4<double> q = read_vector<4>(quaternion, "quaternion");
  h.state.q_WB = {q[0], q[1], q[2], q[3]};
  h.state.rate_B = read_vector<3>(body_rate, "body_rate");
  h.measured = !rotor_speed.is_none();
  if (h.measured) h.speeds = read_vector<4>(rotor_speed, "rotor_speed");
  return h;
}

// One update of any of quadsmc's controllers from the host's frame convention, as the C API does:
// the state and setpoint into ENU/FLU, the torques back into the host's body frame.
template <class Control>
Output estimator_update(Control& c, FrameConvention frame, const HostInput& h, const Setpoint<double>& sp, double dt) {
  using S = typename Control::Scalar;
  EstimatorState<S> in;
  in.position_W = h.state.position_W.cast<S>();
  in.velocity_W = h.state.velocity_W.cast<S>();
  in.q_WB = {S(h.state.q_WB.w), S(h.state.q_WB.x), S(h.state.q_WB.y), S(h.state.q_WB.z)};
  in.rate_B = h.state.rate_B.cast<S>();
  const ConvertedState<S> converted = from_estimator(in, frame);
  Setpoint<S> enu = sp.cast<S>();
  setpoint_from_host(enu, frame);
  const Vector4<S> s = h.speeds.cast<S>();
  ControlOutput<S> out = c.update(converted.state, enu, S(dt), h.measured ? &s : nullptr);
  out.torque = body_vector_to(frame, out.torque);
  out.torque_request = body_vector_to(frame, out.torque_request);
  return widen(out, converted.status);
}

// One update from the paper's state of eq. (22), ENU.
template <class Control>
Output state_update(Control& c, nb::handle state, const Setpoint<double>& setpoint, double dt, nb::handle rotor_speed) {
  using S = typename Control::Scalar;
  const BodyState<double> x = read_vector<12>(state, "state");
  const bool measured = !rotor_speed.is_none();
  const Vector4<S> speeds =
      measured ? Vector4<S>(read_vector<4>(rotor_speed, "rotor_speed").cast<S>()) : Vector4<S>::Zero();
  return widen(c.update(x.cast<S>(), setpoint.cast<S>(), S(dt), measured ? &speeds : nullptr), 0);
}

void check_precision(const std::string& precision) {
  if (precision != "float" && precision != "double") {
    throw nb::value_error(("precision must be 'float' or 'double', got '" + precision + "'").c_str());
  }
}

class Controller {
 public:
  Controller(const Vehicle& vehicle, const Config& config, const std::string& frame, const std::string& precision)
      : vehicle_(vehicle), config_(config), frame_(frame_named(frame)) {
    check_precision(precision);
    if (const char* error = validate(vehicle)) raise_value_error("vehicle: ", error);
    if (const char* error = validate(config)) raise_value_error("config: ", error);
    if (const char* w = warning(vehicle)) warn(std::string("vehicle: ") + w);
    if (precision == "float") {
      single_ = std::make_unique<SlidingModeController<float>>(vehicle.cast<float>(), config.cast<float>());
      if (const char* error = single_->config_error()) raise_value_error("in float: ", error);
    } else {
      double_ = std::make_unique<SlidingModeController<double>>(vehicle, config);
    }
  }

  Output update(nb::handle position, nb::handle velocity, nb::handle quaternion, nb::handle body_rate,
                const Setpoint<double>& setpoint, double dt, nb::handle rotor_speed) {
    const HostInput h = read_host_input(position, velocity, quaternion, body_rate, rotor_speed);
    return single_ ? estimator_update(*single_, frame_, h, setpoint, dt)
                   : estimator_update(*double_, frame_, h, setpoint, dt);
  }

  Output update_state(nb::handle state, const Setpoint<double>& setpoint, double dt, nb::handle rotor_speed) {
    return single_ ? state_update(*single_, state, setpoint, dt, rotor_speed)
                   : state_update(*double_, state, setpoint, dt, rotor_speed);
  }

  void reset() {
    if (single_) single_->reset();
    if (double_) double_->reset();
  }

  void set_config(const Config& config) {
    const char* error = single_ ? single_->retune(config.cast<float>()) : double_->retune(config);
    if (error != nullptr) raise_value_error("config: ", error);
    config_ = config;
  }

  const Vehicle& vehicle() const { return vehicle_; }
  const Config& config() const { return config_; }
  std::string frame() const { return frame_ == FrameConvention::enu_flu ? "enu_flu" : "ned_frd"; }
  std::string precision() const { return single_ ? "float" : "double"; }

 private:
  Vehicle vehicle_;
  Config config_;
  FrameConvention frame_ = FrameConvention::enu_flu;
  std::unique_ptr<SlidingModeController<float>> single_;
  std::unique_ptr<SlidingModeController<double>> double_;
};

// A baseline controller (GeometricController, PidController) in float or double, with the same
// inputs and outputs as Controller.
template <template <class> class Control, class ConfigType>
class Baseline {
 public:
  Baseline(const Vehicle& vehicle, const ConfigType& config, const std::string& frame, const std::string& precision)
      : vehicle_(vehicle), config_(config), frame_(frame_named(frame)) {
    check_precision(precision);
    if (const char* error = validate(vehicle)) raise_value_error("vehicle: ", error);
    if (const char* error = validate(config)) raise_value_error("config: ", error);
    if (precision == "float") {
      single_ = std::make_unique<Control<float>>(vehicle.cast<float>(), config.template cast<float>());
      if (const char* error = single_->config_error()) raise_value_error("in float: ", error);
    } else {
      double_ = std::make_unique<Control<double>>(vehicle, config);
    }
  }
  Output update(nb::handle position, nb::handle velocity, nb::handle quaternion, nb::handle body_rate,
                const Setpoint<double>& setpoint, double dt, nb::handle rotor_speed) {
    const HostInput h = read_host_input(position, velocity, quaternion, body_rate, rotor_speed);
    return single_ ? estimator_update(*single_, frame_, h, setpoint, dt)
                   : estimator_update(*double_, frame_, h, setpoint, dt);
  }
  Output update_state(nb::handle state, const Setpoint<double>& setpoint, double dt, nb::handle rotor_speed) {
    return single_ ? state_update(*single_, state, setpoint, dt, rotor_speed)
                   : state_update(*double_, state, setpoint, dt, rotor_speed);
  }
  void reset() {
    if (single_) single_->reset();
    if (double_) double_->reset();
  }
  const Vehicle& vehicle() const { return vehicle_; }
  const ConfigType& config() const { return config_; }
  std::string frame() const { return frame_ == FrameConvention::enu_flu ? "enu_flu" : "ned_frd"; }
  std::string precision() const { return single_ ? "float" : "double"; }

  /// Binds it as `name`, with Controller's methods.
  static void bind(nb::module_& m, const char* name, const char* doc) {
    nb::class_<Baseline>(m, name, doc)
        .def(nb::init<const Vehicle&, const ConfigType&, const std::string&, const std::string&>(), nb::arg("vehicle"),
             nb::arg("config") = ConfigType{}, nb::arg("frame") = "enu_flu", nb::arg("precision") = "double")
        .def("update", &Baseline::update, nb::arg("position"), nb::arg("velocity"), nb::arg("quaternion"),
             nb::arg("body_rate"), nb::arg("setpoint"), nb::arg("dt"), nb::arg("rotor_speed") = nb::none(),
             "One control tick from the estimator's state, as Controller.update.")
        .def("update_state", &Baseline::update_state, nb::arg("state"), nb::arg("setpoint"), nb::arg("dt"),
             nb::arg("rotor_speed") = nb::none(), "One control tick from the paper's state of eq. (22), ENU.")
        .def("reset", &Baseline::reset, "Forgets what the controller built up (held setpoint, integrals).")
        .def_prop_ro("vehicle", &Baseline::vehicle)
        .def_prop_ro("config", &Baseline::config)
        .def_prop_ro("frame", &Baseline::frame)
        .def_prop_ro("precision", &Baseline::precision);
  }

 private:
  Vehicle vehicle_;
  ConfigType config_;
  FrameConvention frame_;
  std::unique_ptr<Control<float>> single_;
  std::unique_ptr<Control<double>> double_;
};

DesignSpec<double> baseline_spec(const Vehicle& vehicle, double control_rate, const UncertaintyBudget<double>& budget) {
  if (const char* error = validate(vehicle)) raise_value_error("vehicle: ", error);
  DesignSpec<double> spec;
  spec.control_rate = control_rate;
  spec.budget = budget;
  if (const char* error = validate(spec)) raise_value_error("", error);
  return spec;
}

template <class Member>
auto vector_getter(Member member) {
  return [member](const Output& o) { return o.out.*member; };
}

}  // namespace

void bind_controller(nb::module_& m) {
  nb::class_<Setpoint<double>> setpoint(m, "Setpoint",
                                        "The reference: position, velocity, acceleration in the world frame of the "
                                        "controller's convention, and yaw (the host's heading) with its rates.");
  setpoint
      .def(
          "__init__",
          [](Setpoint<double>* s, nb::handle position, nb::handle velocity, nb::handle acceleration, double yaw,
             double yaw_rate, double yaw_accel) {
            new (s) Setpoint<double>{read_vector<3>(position, "position"),
                                     read_vector<3>(velocity, "velocity"),
                                     read_vector<3>(acceleration, "acceleration"),
                                     yaw,
                                     yaw_rate,
                                     yaw_accel};
          },
          nb::arg("position") = nb::make_tuple(0, 0, 0), nb::arg("velocity") = nb::make_tuple(0, 0, 0),
          nb::arg("acceleration") = nb::make_tuple(0, 0, 0), nb::arg("yaw") = 0.0, nb::arg("yaw_rate") = 0.0,
          nb::arg("yaw_accel") = 0.0)
      .def_rw("yaw", &Setpoint<double>::yaw, "rad")
      .def_rw("yaw_rate", &Setpoint<double>::yaw_rate, "rad/s")
      .def_rw("yaw_accel", &Setpoint<double>::yaw_accel, "rad/s^2");
  vector_field<3>(setpoint, "position", &Setpoint<double>::position, "m");
  vector_field<3>(setpoint, "velocity", &Setpoint<double>::velocity, "m/s");
  vector_field<3>(setpoint, "acceleration", &Setpoint<double>::acceleration, "m/s^2");

  nb::class_<Output>(m, "Output", "One update's commands, the quantities behind them and the status bits.")
      .def_prop_ro(
          "thrust", [](const Output& o) { return o.out.thrust; }, "u the rotor speeds produce (N)")
      .def_prop_ro("torque", vector_getter(&ControlOutput<double>::torque), "tau_b, host body frame (N m)")
      .def_prop_ro(
          "thrust_request", [](const Output& o) { return o.out.thrust_request; }, "u before the mixer (N)")
      .def_prop_ro("torque_request", vector_getter(&ControlOutput<double>::torque_request), "before the mixer (N m)")
      .def_prop_ro("rotor_speed", vector_getter(&ControlOutput<double>::rotor_speed), "commanded w_i (rad/s)")
      .def_prop_ro("voltage", vector_getter(&ControlOutput<double>::voltage), "V_i; 0 without a DC-motor model")
      .def_prop_ro("motor_command", vector_getter(&ControlOutput<double>::motor_command), "u_i in [0, 1]")
      .def_prop_ro("surface", vector_getter(&ControlOutput<double>::surface), "S_x..S_phi, quadsmc's ENU/FLU")
      .def_prop_ro("accel_command", vector_getter(&ControlOutput<double>::accel_command), "(u_x, u_y, U_z), ENU")
      .def_prop_ro("angular_accel_command", vector_getter(&ControlOutput<double>::angular_accel_command),
                   "(psidd, thetadd, phidd) (rad/s^2)")
      .def_prop_ro(
          "theta_ref", [](const Output& o) { return o.out.theta_ref; }, "desired pitch (rad)")
      .def_prop_ro(
          "phi_ref", [](const Output& o) { return o.out.phi_ref; }, "desired roll (rad)")
      .def_prop_ro(
          "status_bits", [](const Output& o) { return o.out.status; }, "ControlStatus bits (int)")
      .def_prop_ro(
          "conversion_status_bits", [](const Output& o) { return o.conversion_status; },
          "the quaternion's conversion bits (int)")
      .def_prop_ro(
          "is_fallback", [](const Output& o) { return o.out.is_fallback(); },
          "the output is the safe fallback, not the laws' result");

  nb::dict bits;
  const std::pair<const char*, std::uint32_t> status_names[] = {
      {"CONFIG_INVALID", status_config_invalid},
      {"STATE_NONFINITE", status_state_nonfinite},
      {"SETPOINT_NONFINITE", status_setpoint_nonfinite},
      {"DT_INVALID", status_dt_invalid},
      {"TILT_LIMITED", status_tilt_limited},
      {"VERTICAL_ACCEL_LIMITED", status_vertical_accel_limited},
      {"THRUST_TILT_LIMITED", status_thrust_tilt_limited},
      {"ATTITUDE_SINGULAR", status_attitude_singular},
      {"THRUST_SATURATED", status_thrust_saturated},
      {"ROLL_PITCH_SATURATED", status_roll_pitch_saturated},
      {"YAW_SATURATED", status_yaw_saturated},
      {"ROTOR_FEEDBACK_INVALID", status_rotor_feedback_invalid},
      {"INTERNAL_NONFINITE", status_internal_nonfinite},
      {"STATE_OUT_OF_RANGE", status_state_out_of_range},
      {"SETPOINT_OUT_OF_RANGE", status_setpoint_out_of_range},
      {"TRACKING_LOST", status_tracking_lost}};
  for (const auto& [name, bit] : status_names) bits[name] = bit;
  m.attr("STATUS_BITS") = bits;
  m.attr("STATUS_FALLBACK_MASK") = status_fallback_mask;
  nb::dict conversion;
  conversion["QUATERNION_INVALID"] = std::uint32_t(conversion_quaternion_invalid);
  conversion["ATTITUDE_SINGULAR"] = std::uint32_t(conversion_attitude_singular);
  m.attr("CONVERSION_BITS") = conversion;

  nb::class_<Controller>(
      m, "Controller",
      "The sliding-mode controller, in float or double, fed the estimator state of a frame convention.")
      .def(nb::init<const Vehicle&, const Config&, const std::string&, const std::string&>(), nb::arg("vehicle"),
           nb::arg("config"), nb::arg("frame") = "enu_flu", nb::arg("precision") = "double")
      .def("update", &Controller::update, nb::arg("position"), nb::arg("velocity"), nb::arg("quaternion"),
           nb::arg("body_rate"), nb::arg("setpoint"), nb::arg("dt"), nb::arg("rotor_speed") = nb::none(),
           "One control tick from the estimator's state: position and velocity (world frame), the attitude "
           "quaternion [w, x, y, z] (body to world), body rates (rad/s); dt since the previous tick (s); "
           "measured rotor speeds (rad/s) if any.")
      .def("update_state", &Controller::update_state, nb::arg("state"), nb::arg("setpoint"), nb::arg("dt"),
           nb::arg("rotor_speed") = nb::none(),
           "One control tick from the paper's state of eq. (22), ENU: (x, xd, y, yd, z, zd, psi, psid, theta, "
           "thetad, phi, phid); the setpoint in ENU.")
      .def("reset", &Controller::reset, "Forgets the command filter, the reference model, the integrals.")
      .def("set_config", &Controller::set_config, nb::arg("config"),
           "New gains in flight: integrals keep their acceleration, the command filter its angles and rates. "
           "Raises ValueError (and changes nothing) for an invalid configuration.")
      .def_prop_ro("vehicle", &Controller::vehicle)
      .def_prop_ro("config", &Controller::config)
      .def_prop_ro("frame", &Controller::frame)
      .def_prop_ro("precision", &Controller::precision);

  using GGains = GeometricGains<double>;
  using GConfig = GeometricConfig<double>;
  nb::class_<GGains> ggains(m, "GeometricGains",
                            "Lee's gains per unit mass and inertia (defaults: crazyflie-firmware's controller_lee.c).");
  ggains.def(nb::init<>()).def_rw("rotor_speed_gain", &GGains::rotor_speed_gain, "k_w of the DC motors (1/s)");
  vector_field<3>(ggains, "position", &GGains::position, "k_x / m (1/s^2)");
  vector_field<3>(ggains, "velocity", &GGains::velocity, "k_v / m (1/s)");
  vector_field<3>(ggains, "attitude", &GGains::attitude, "k_R / J about body x, y, z (1/s^2)");
  vector_field<3>(ggains, "rate", &GGains::rate, "k_W / J about body x, y, z (1/s)");
  nb::class_<GConfig>(m, "GeometricConfig", "The geometric controller's gains, limits and jerk feed-forward.")
      .def(nb::init<>())
      .def_rw("gains", &GConfig::gains)
      .def_rw("limits", &GConfig::limits)
      .def_rw("jerk_feedforward", &GConfig::jerk_feedforward,
              "Omega_d from the setpoint's jerk (its acceleration's change between updates)");
  m.def(
      "design_geometric",
      [](const Vehicle& vehicle, double control_rate, const UncertaintyBudget<double>& budget) {
        return design_geometric(vehicle, baseline_spec(vehicle, control_rate, budget));
      },
      nb::arg("vehicle"), nb::arg("control_rate") = 500.0, nb::arg("budget") = UncertaintyBudget<double>{},
      "Geometric gains placing the sliding-mode design's poles (docs/baselines.md).");
  Baseline<GeometricController, GConfig>::bind(
      m, "GeometricController",
      "The geometric tracking controller on SE(3) (Lee et al. 2010), with Controller's interface.");

  using PGains = PidGains<double>;
  using PConfig = PidConfig<double>;
  nb::class_<PGains> pgains(m, "PidGains", "The cascaded PID's gains per unit mass and inertia (SI).");
  pgains.def(nb::init<>())
      .def_rw("max_speed_offset", &PGains::max_speed_offset, "|v_cmd - v_d| bound (m/s)")
      .def_rw("max_velocity_integral", &PGains::max_velocity_integral, "(m/s^2)")
      .def_rw("max_attitude_integral", &PGains::max_attitude_integral, "(rad/s)")
      .def_rw("max_rate_integral", &PGains::max_rate_integral, "(rad/s^2)")
      .def_rw("rotor_speed_gain", &PGains::rotor_speed_gain, "k_w of the DC motors (1/s)");
  vector_field<3>(pgains, "position_p", &PGains::position_p, "1/s");
  vector_field<3>(pgains, "velocity_p", &PGains::velocity_p, "1/s");
  vector_field<3>(pgains, "velocity_i", &PGains::velocity_i, "1/s^2");
  vector_field<3>(pgains, "attitude_p", &PGains::attitude_p, "roll, pitch, yaw (1/s)");
  vector_field<3>(pgains, "attitude_i", &PGains::attitude_i, "1/s^2");
  vector_field<3>(pgains, "rate_p", &PGains::rate_p, "body x, y, z (1/s)");
  vector_field<3>(pgains, "rate_i", &PGains::rate_i, "1/s^2");
  vector_field<3>(pgains, "rate_d", &PGains::rate_d, "-");
  nb::class_<PConfig>(m, "PidConfig", "The cascaded PID's gains and limits.")
      .def(nb::init<>())
      .def_rw("gains", &PConfig::gains)
      .def_rw("limits", &PConfig::limits);
  m.def(
      "design_pid",
      [](const Vehicle& vehicle, double control_rate, const UncertaintyBudget<double>& budget) {
        return design_pid(vehicle, baseline_spec(vehicle, control_rate, budget));
      },
      nb::arg("vehicle"), nb::arg("control_rate") = 500.0, nb::arg("budget") = UncertaintyBudget<double>{},
      "PID gains closing the sliding-mode design's poles (docs/baselines.md).");
  Baseline<PidController, PConfig>::bind(
      m, "PidController", "The cascaded PID of crazyflie-firmware's structure, with Controller's interface.");
}

}  // namespace quadsmc::python
