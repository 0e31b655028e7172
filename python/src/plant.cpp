// quadsmc's plants (include/quadsmc/model/plant.hpp) and RK4, so a Python controller can fly
// them: the state of 16 numbers is eq. (22)'s 12 (ENU, ZYX angles) and the four rotor speeds.
#include <string>

#include "convert.hpp"

namespace quadsmc::python {

namespace {

using Vector16 = PlantState<double>;

class PyPlant {
 public:
  PyPlant(const VehicleParams<double>& vehicle, PlantModel model, nb::handle rotors, bool aerodynamic_friction,
          bool gyroscopic, bool rotor_drag, bool inflow, nb::handle wind_velocity, nb::handle wind_force,
          nb::handle disturbance_torque)
      : plant_(make(vehicle, model, rotors, aerodynamic_friction, gyroscopic, rotor_drag, inflow, wind_velocity,
                    wind_force, disturbance_torque)) {}

  Vector16 derivative(nb::handle state, nb::handle rotor_speed, nb::handle voltage) const {
    return plant_.derivative(read_vector<16>(state, "state"), command(rotor_speed, voltage));
  }

  Vector16 step(nb::handle state, nb::handle rotor_speed, nb::handle voltage, double dt) const {
    if (!(dt > 0)) throw nb::value_error("dt must be > 0 s");
    const ActuatorCommand<double> u = command(rotor_speed, voltage);
    const auto f = [&](double, const Vector16& x) { return plant_.derivative(x, u); };
    return project_plant_state(rk4_step(f, 0.0, Vector16(read_vector<16>(state, "state")), dt));
  }

  Vector16 hover(nb::handle position, double yaw) const {
    return hover_state(plant_.config().vehicle, read_vector<3>(position, "position"), yaw);
  }

  const PlantConfig<double>& config() const { return plant_.config(); }

 private:
  static PlantConfig<double> make(const VehicleParams<double>& vehicle, PlantModel model, nb::handle rotors,
                                  bool aerodynamic_friction, bool gyroscopic, bool rotor_drag, bool inflow,
                                  nb::handle wind_velocity, nb::handle wind_force, nb::handle disturbance_torque) {
    PlantConfig<double> c;
    c.vehicle = vehicle;
    c.model = model;
    c.rotors = rotors.is_none() ? vehicle.rotor.model : nb::cast<RotorModel>(rotors);
    c.aerodynamic_friction = aerodynamic_friction;
    c.gyroscopic = gyroscopic;
    c.aerodynamics = {rotor_drag, inflow};
    c.wind_velocity = read_vector<3>(wind_velocity, "wind_velocity");
    c.wind_force = read_vector<3>(wind_force, "wind_force");
    c.disturbance_torque = read_vector<3>(disturbance_torque, "disturbance_torque");
    if (const char* error = validate(c.vehicle)) raise_value_error("vehicle: ", error);
    if (const char* error = validate(c)) raise_value_error("plant: ", error);
    return c;
  }

  static ActuatorCommand<double> command(nb::handle rotor_speed, nb::handle voltage) {
    ActuatorCommand<double> u;
    if (!rotor_speed.is_none()) u.rotor_speed = read_vector<4>(rotor_speed, "rotor_speed");
    if (!voltage.is_none()) u.voltage = read_vector<4>(voltage, "voltage");
    return u;
  }

  Plant<double> plant_;
};

}  // namespace

void bind_plant(nb::module_& m) {
  nb::enum_<PlantModel>(m, "PlantModel", "The plant's equations of motion.")
      .value("paper", PlantModel::paper, "eq. (1) translation, Euler-Lagrange rotation")
      .value("rigid_body", PlantModel::rigid_body, "u R e3 with yaw, Newton-Euler, rotor aerodynamics");
  const auto zero = nb::make_tuple(0, 0, 0);
  nb::class_<PyPlant>(m, "Plant",
                      "A plant of quadsmc's: state (x, xd, y, yd, z, zd, psi, psid, theta, thetad, phi, phid, w1..w4), "
                      "ENU world, ZYX angles of the FLU body, rotor speeds (rad/s).")
      .def(nb::init<const VehicleParams<double>&, PlantModel, nb::handle, bool, bool, bool, bool, nb::handle,
                    nb::handle, nb::handle>(),
           nb::arg("vehicle"), nb::arg("model") = PlantModel::rigid_body, nb::arg("rotors") = nb::none(),
           nb::arg("aerodynamic_friction") = true, nb::arg("gyroscopic") = true, nb::arg("rotor_drag") = true,
           nb::arg("inflow") = true, nb::arg("wind_velocity") = zero, nb::arg("wind_force") = zero,
           nb::arg("disturbance_torque") = zero)
      .def("derivative", &PyPlant::derivative, nb::arg("state"), nb::arg("rotor_speed") = nb::none(),
           nb::arg("voltage") = nb::none(), "The state's time derivative under a held command.")
      .def("step", &PyPlant::step, nb::arg("state"), nb::arg("rotor_speed") = nb::none(),
           nb::arg("voltage") = nb::none(), nb::arg("dt") = 0.001,
           "One RK4 step of dt (s) under a held command (rotor speeds for ideal and first-order rotors, "
           "voltages for DC motors).")
      .def("hover_state", &PyPlant::hover, nb::arg("position"), nb::arg("yaw") = 0.0,
           "At rest at a position and yaw, rotors at hover speed.")
      .def_prop_ro("model", [](const PyPlant& p) { return p.config().model; })
      .def_prop_ro("rotors", [](const PyPlant& p) { return p.config().rotors; });
}

}  // namespace quadsmc::python
