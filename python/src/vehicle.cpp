// Vehicles: the rotor, the airframe and the rigid body, every field of the C++ parameters
// (include/quadsmc/model/vehicle.hpp), the presets, validate() and its warnings.
#include <string>

#include "convert.hpp"

namespace quadsmc::python {

namespace {

using Rotor = RotorParams<double>;
using Frame = Airframe<double>;
using Vehicle = VehicleParams<double>;

Vehicle preset(const std::string& name) {
  if (name == "paper") return presets::paper<double>();
  if (name == "paper_identified_inertia") return presets::paper_identified_inertia<double>();
  if (name == "crazyflie") return presets::crazyflie<double>();
  if (name == "hummingbird") return presets::hummingbird<double>();
  throw nb::value_error(
      ("vehicle preset '" + name + "' is unknown (paper, paper_identified_inertia, crazyflie, hummingbird)").c_str());
}

}  // namespace

void bind_vehicle(nb::module_& m) {
  nb::enum_<RotorModel>(m, "RotorModel", "How a rotor's speed follows its command.")
      .value("ideal", RotorModel::ideal, "the speed is the command at once")
      .value("dc_motor", RotorModel::dc_motor, "eq. (14)'s DC motor, driven by a voltage")
      .value("first_order", RotorModel::first_order, "wdot = (w_cmd - w) / time_constant");
  nb::enum_<AirframeLayout>(m, "AirframeLayout", "Rotor layout; numbering and spins in docs/frames.md.")
      .value("plus", AirframeLayout::plus, "1 +x, 2 +y, 3 -x, 4 -y; spins -1, +1, -1, +1")
      .value("x", AirframeLayout::x, "the Crazyflie's: 1 FR, 2 BR, 3 BL, 4 FL; spins +1, -1, +1, -1")
      .value("custom", AirframeLayout::custom, "rotor_x, rotor_y and spin given")
      .value("px4_quad_x", AirframeLayout::px4_quad_x, "PX4's: 1 FR, 2 BL, 3 FL, 4 BR; spins +1, +1, -1, -1")
      .value("betaflight_quad_x", AirframeLayout::betaflight_quad_x,
             "Betaflight's, props in: 1 BR, 2 FR, 3 BL, 4 FL; spins -1, +1, +1, -1");

  nb::class_<Rotor> rotor(m, "Rotor", "One rotor's motor and propeller (SI units, rad/s).");
  rotor.def(nb::init<>())
      .def_rw("thrust_coeff", &Rotor::thrust_coeff, "kf: thrust F = kf w^2 (N s^2)")
      .def_rw("drag_coeff", &Rotor::drag_coeff, "kd: reaction torque kd w^2 (N m s^2)")
      .def_rw("rotor_inertia", &Rotor::rotor_inertia, "Jr: rotor and propeller inertia (kg m^2)")
      .def_rw("motor_gain", &Rotor::motor_gain, "DC motor, eq. (14): b (rad/s^2/V)")
      .def_rw("friction_const", &Rotor::friction_const, "DC motor: beta0 (rad/s^2)")
      .def_rw("friction_lin", &Rotor::friction_lin, "DC motor: beta1 (1/s)")
      .def_rw("friction_quad", &Rotor::friction_quad, "DC motor: beta2 (1/rad)")
      .def_rw("voltage_max", &Rotor::voltage_max, "DC motor: supply voltage (V)")
      .def_rw("model", &Rotor::model, "RotorModel: which motor constants apply")
      .def_rw("time_constant", &Rotor::time_constant, "first order: tau (s)")
      .def_rw("speed_min", &Rotor::speed_min, "first order, ideal: lowest speed (rad/s)")
      .def_rw("speed_max", &Rotor::speed_max, "first order, ideal: highest speed (rad/s)")
      .def_rw("thrust_curve", &Rotor::thrust_curve, "a of F / F_max = (1 - a) u + a u^2 (-)")
      .def_rw("rotor_drag_coeff", &Rotor::rotor_drag_coeff, "H-force per rotor and rad/s (N s^2/m)")
      .def_rw("inflow_coeff", &Rotor::inflow_coeff, "thrust lost in climb per rotor and rad/s (N s^2/m)");
  rotor.def("__copy__", [](const Rotor& r) { return r; });

  nb::class_<Frame> frame(m, "Airframe", "Rotor layout: plus, X, the flight stacks' X orders, or rotor by rotor.");
  frame.def(nb::init<>()).def_rw("layout", &Frame::layout, "AirframeLayout");
  vector_field<4>(frame, "rotor_x", &Frame::rotor_x, "custom: hub positions along x_b, FLU body (m)");
  vector_field<4>(frame, "rotor_y", &Frame::rotor_y, "custom: hub positions along y_b, FLU body (m)");
  vector_field<4>(frame, "spin", &Frame::spin, "custom: +1 counter-clockwise seen from above, -1 clockwise");
  vector_field<4>(frame, "thrust_scale", &Frame::thrust_scale, "kf_i = thrust_scale_i kf (-)");
  vector_field<4>(frame, "drag_scale", &Frame::drag_scale, "kd_i = drag_scale_i kd (-)");
  frame.def_rw("rotor_height", &Frame::rotor_height, "hubs above the centre of mass along z_b (m)");
  frame.def("__copy__", [](const Frame& a) { return a; });

  nb::class_<Vehicle> vehicle(m, "Vehicle",
                              "The rigid vehicle: body, rotors and their layout (docs/model.md). Vector fields "
                              "are returned as copies: assign a whole vector to change one.");
  vehicle.def(nb::init<>())
      .def_static("preset", &preset, nb::arg("name"),
                  "A preset: 'paper', 'paper_identified_inertia', 'crazyflie' or 'hummingbird'.")
      .def_rw("mass", &Vehicle::mass, "m (kg)")
      .def_rw("arm_length", &Vehicle::arm_length, "centre of mass to rotor axis (m)")
      .def_rw("gravity", &Vehicle::gravity, "g (m/s^2)");
  vector_field<3>(vehicle, "inertia", &Vehicle::inertia, "(Ixx, Iyy, Izz), FLU body axes (kg m^2)");
  vector_field<3>(vehicle, "rotational_friction", &Vehicle::rotational_friction, "Kfa (N m s^2), rigid body");
  vector_field<3>(vehicle, "translational_drag", &Vehicle::translational_drag, "Kft (N s/m), rigid body");
  vehicle.def_rw("rotor", &Vehicle::rotor, "Rotor: every rotor's motor and propeller")
      .def_rw("airframe", &Vehicle::airframe, "Airframe: the rotor layout")
      .def(
          "validate",
          [](const Vehicle& v) {
            if (const char* error = validate(v)) raise_value_error("vehicle: ", error);
            if (const char* w = warning(v)) warn(std::string("vehicle: ") + w);
          },
          "Raises ValueError naming the first non-physical field and its range; warns (UserWarning) of what "
          "is accepted but worth a look.")
      .def(
          "error", [](const Vehicle& v) -> const char* { return validate(v); },
          "The first non-physical field and its range, or None.")
      .def(
          "warning", [](const Vehicle& v) -> const char* { return warning(v); },
          "What is accepted but worth a look, or None.")
      .def(
          "hover_rotor_speed", [](const Vehicle& v) { return hover_rotor_speed(v); }, "sqrt(m g / (4 kf)) (rad/s)")
      .def("__copy__", [](const Vehicle& v) { return v; })
      .def(
          "__deepcopy__", [](const Vehicle& v, nb::handle) { return v; }, nb::arg("memo"));
}

}  // namespace quadsmc::python
