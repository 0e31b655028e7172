// The controller's configuration (include/quadsmc/control/smc_config.hpp), the design from the
// vehicle and its check (gain_design.hpp), with the C++ defaults.
#include <string>

#include "convert.hpp"

namespace quadsmc::python {

namespace {

using Gains = SmcGains<double>;
using Limits = SmcLimits<double>;
using Reference = ReferenceModelParams<double>;
using Config = SmcConfig<double>;
using Budget = UncertaintyBudget<double>;

DesignSpec<double> spec_of(double control_rate, const Budget& budget,
                           SlidingAlgorithm algorithm = SlidingAlgorithm::first_order) {
  DesignSpec<double> spec;
  spec.control_rate = control_rate;
  spec.budget = budget;
  spec.algorithm = algorithm;
  return spec;
}

Config design(const VehicleParams<double>& vehicle, double control_rate, const Budget& budget,
              SlidingAlgorithm algorithm) {
  if (const char* error = validate(vehicle)) raise_value_error("vehicle: ", error);
  if (!ranges::control_rate.contains(control_rate)) {
    throw nb::value_error(("control_rate must be in (0, 1e6] Hz, got " + std::to_string(control_rate)).c_str());
  }
  const DesignSpec<double> spec = spec_of(control_rate, budget, algorithm);
  if (const char* error = design_problem(vehicle, spec)) raise_value_error("", error);
  return design_config(vehicle, spec);
}

Config preset(const std::string& name, double control_rate) {
  if (name == "paper") return presets::paper_config<double>();
  if (name == "paper_rigid_body") return presets::paper_config<double>(AttitudeExtraction::rigid_body);
  if (name == "robust") {
    Config c = presets::paper_config<double>();
    c.gains = presets::robust_gains<double>();
    return c;
  }
  if (name == "crazyflie")
    return design(presets::crazyflie<double>(), control_rate, Budget{}, SlidingAlgorithm::first_order);
  if (name == "hummingbird")
    return design(presets::hummingbird<double>(), control_rate, Budget{}, SlidingAlgorithm::first_order);
  throw nb::value_error(
      ("configuration preset '" + name + "' is unknown (paper, paper_rigid_body, robust, crazyflie, hummingbird)")
          .c_str());
}

}  // namespace

void bind_config(nb::module_& m) {
  nb::enum_<SwitchingFunction>(m, "SwitchingFunction", "The switching term of the laws: sign, sat or tanh of S / Phi.")
      .value("sign", SwitchingFunction::sign, "sign(S): ideal sliding mode")
      .value("saturation", SwitchingFunction::saturation, "sat(S / Phi)")
      .value("tanh", SwitchingFunction::tanh, "tanh(S / Phi)");
  nb::enum_<SlidingAlgorithm>(m, "SlidingAlgorithm", "The law on every surface S = edot + lambda e.")
      .value("first_order", SlidingAlgorithm::first_order, "eq. (25): k sw(S), with the switching function")
      .value("super_twisting", SlidingAlgorithm::super_twisting,
             "Levant's super-twisting: k1 |S|^(1/2) sign(S) + w, w' = k2 sign(S)");
  nb::enum_<AttitudeExtraction>(m, "AttitudeExtraction",
                                "How the desired roll and pitch are deduced from the position laws.")
      .value("paper_model", AttitudeExtraction::paper_model, "eqs. (33)-(34), for the paper's plant only")
      .value("rigid_body", AttitudeExtraction::rigid_body, "from u R e3 = m (u_x, u_y, U_z): every physical vehicle");
  nb::enum_<DesiredAngleDerivatives>(m, "DesiredAngleDerivatives", "Where the desired angles' rates come from.")
      .value("zero", DesiredAngleDerivatives::zero)
      .value("command_filter", DesiredAngleDerivatives::command_filter);

  nb::class_<Gains> gains(m, "Gains", "The six laws' gains, channels x, y, z, psi, theta, phi (eq. (25)).");
  gains.def(nb::init<>());
  vector_field<6>(gains, "lambda_", &Gains::lambda, "surface slopes lambda (1/s)");
  vector_field<6>(gains, "k", &Gains::k, "switching gains (m/s^2, rad/s^2)");
  vector_field<6>(gains, "boundary_layer", &Gains::boundary_layer, "Phi (m/s, rad/s)");
  vector_field<6>(gains, "integral_gain", &Gains::integral_gain,
                  "lambda_I of the integral surface (1/s^2); 0: the paper's law");
  vector_field<6>(gains, "twisting_root_gain", &Gains::twisting_root_gain,
                  "super-twisting k1, the gain of |S|^(1/2) sign(S) ((m/s)^(1/2)/s, rad^(1/2)/s^(3/2))");
  vector_field<6>(gains, "twisting_sign_gain", &Gains::twisting_sign_gain,
                  "super-twisting k2, the rate of w (m/s^3, rad/s^3)");
  gains.def_rw("switching", &Gains::switching, "SwitchingFunction")
      .def_rw("algorithm", &Gains::algorithm, "SlidingAlgorithm")
      .def_rw("command_filter_frequency", &Gains::command_filter_frequency, "rad/s")
      .def_rw("rotor_speed_gain", &Gains::rotor_speed_gain, "rotor speed loop bandwidth (1/s)");

  nb::class_<Limits>(m, "Limits", "Safety limits and the plausibility bounds of the inputs.")
      .def(nb::init<>())
      .def_rw("max_tilt", &Limits::max_tilt, "rad")
      .def_rw("min_vertical_accel", &Limits::min_vertical_accel, "m/s^2")
      .def_rw("min_thrust_cosine", &Limits::min_thrust_cosine, "-")
      .def_rw("max_dt", &Limits::max_dt, "a longer period is refused (s)")
      .def_rw("max_integral_accel", &Limits::max_integral_accel, "anti-windup bound (m/s^2, rad/s^2)")
      .def_rw("max_tracking_error", &Limits::max_tracking_error, "m")
      .def_rw("max_tracking_tilt", &Limits::max_tracking_tilt, "rad")
      .def_rw("max_position", &Limits::max_position, "m")
      .def_rw("max_speed", &Limits::max_speed, "m/s")
      .def_rw("max_angle", &Limits::max_angle, "rad")
      .def_rw("max_rate", &Limits::max_rate, "rad/s");

  nb::class_<Reference>(m, "ReferenceModel", "The position reference model (docs/gain-design.md).")
      .def(nb::init<>())
      .def_rw("bandwidth", &Reference::bandwidth, "w_r (rad/s); 0: off")
      .def_rw("max_accel", &Reference::max_accel, "A (m/s^2)")
      .def_rw("max_speed", &Reference::max_speed, "V (m/s)")
      .def_rw("lead_time", &Reference::lead_time, "T_lead (s)");

  nb::class_<Config>(m, "Config", "The controller's configuration: gains, limits and choices.")
      .def(nb::init<>())
      .def_static("preset", &preset, nb::arg("name"), nb::arg("control_rate") = 500.0,
                  "'paper', 'paper_rigid_body', 'robust', or the designed 'crazyflie' and 'hummingbird' at "
                  "control_rate (Hz).")
      .def_rw("gains", &Config::gains)
      .def_rw("limits", &Config::limits)
      .def_rw("extraction", &Config::extraction)
      .def_rw("angle_derivatives", &Config::angle_derivatives)
      .def_rw("rotor_drag_feedforward", &Config::rotor_drag_feedforward)
      .def_rw("command_filter_lead", &Config::command_filter_lead)
      .def_rw("integral_thrust_scaling", &Config::integral_thrust_scaling)
      .def_rw("reference_model", &Config::reference_model)
      .def_rw("drag_adaptation_gain", &Config::drag_adaptation_gain, "1/m^2; 0: off")
      .def_rw("max_drag_adaptation", &Config::max_drag_adaptation, "1/s")
      .def(
          "validate",
          [](const Config& c) {
            if (const char* error = validate(c)) raise_value_error("config: ", error);
          },
          "Raises ValueError naming the first invalid field and its range.")
      .def("error", [](const Config& c) -> const char* { return validate(c); })
      .def("__copy__", [](const Config& c) { return c; })
      .def(
          "__deepcopy__", [](const Config& c, nb::handle) { return c; }, nb::arg("memo"));

  nb::class_<Budget>(m, "Budget", "What designed gains must tolerate: model errors and wind.")
      .def(nb::init<>())
      .def(
          "__init__",
          [](Budget* b, double mass, double inertia, double wind_speed) {
            new (b) Budget{mass, inertia, wind_speed};
          },
          nb::arg("mass") = 0.5, nb::arg("inertia") = 0.3, nb::arg("wind_speed") = 2.0)
      .def_rw("mass", &Budget::mass, "|true / model mass - 1| up to this, in [0, 0.8]")
      .def_rw("inertia", &Budget::inertia, "the same for each principal inertia, in [0, 0.8]")
      .def_rw("wind_speed", &Budget::wind_speed, "steady wind up to this (m/s)");

  m.def("design_config", &design, nb::arg("vehicle"), nb::arg("control_rate") = 500.0, nb::arg("budget") = Budget{},
        nb::arg("algorithm") = SlidingAlgorithm::first_order,
        "Gains designed from the vehicle for a control rate (Hz), a budget and a law (docs/gain-design.md).");
  m.def(
      "check_design",
      [](const VehicleParams<double>& v, const Config& c, double control_rate, const Budget& budget) -> const char* {
        return check_design(v, c, spec_of(control_rate, budget));
      },
      nb::arg("vehicle"), nb::arg("config"), nb::arg("control_rate") = 500.0, nb::arg("budget") = Budget{},
      "The design rule the configuration breaks on this vehicle, or None.");
}

}  // namespace quadsmc::python
