// What the batch engine's packet plant is made of: the values that may differ from flight to
// flight (every number of the plant configuration and of its worked-out constants), visited in
// one fixed order, and the structure that must be the same for all flights of a packet (models,
// switches, layout), against which flights are grouped.
#pragma once

#include <quadsmc/model/plant.hpp>

namespace quadsmc::lanes {

/// The choices that select the plant's code paths: flights fly in one packet only when theirs
/// are equal.
struct PlantStructure {
  PlantModel model = PlantModel::paper;
  RotorModel rotors = RotorModel::dc_motor;
  RotorModel rotor_model = RotorModel::dc_motor;  // the vehicle rotor's constants
  AirframeLayout layout = AirframeLayout::plus;
  bool aerodynamic_friction = true, gyroscopic = true, rotor_drag = false, inflow = false;
  bool paper_plus = false;           // RotorGeometry: the closed form of eqs. (9)-(12)
  bool aerodynamics_active = false;  // rotor drag or inflow acts (plant.hpp)
  bool operator==(const PlantStructure& o) const {
    return model == o.model && rotors == o.rotors && rotor_model == o.rotor_model && layout == o.layout &&
           aerodynamic_friction == o.aerodynamic_friction && gyroscopic == o.gyroscopic && rotor_drag == o.rotor_drag &&
           inflow == o.inflow && paper_plus == o.paper_plus && aerodynamics_active == o.aerodynamics_active;
  }
  bool operator!=(const PlantStructure& o) const { return !(*this == o); }
};

template <class Scalar>
PlantStructure plant_structure(const PlantConfig<Scalar>& c, const quadsmc::detail::BodyConstants<Scalar>& k) {
  PlantStructure s;
  s.model = c.model;
  s.rotors = c.rotors;
  s.rotor_model = c.vehicle.rotor.model;
  s.layout = c.vehicle.airframe.layout;
  s.aerodynamic_friction = c.aerodynamic_friction;
  s.gyroscopic = c.gyroscopic;
  s.rotor_drag = c.aerodynamics.rotor_drag;
  s.inflow = c.aerodynamics.inflow;
  s.paper_plus = k.rotors.paper_plus;
  s.aerodynamics_active = quadsmc::detail::rotor_aerodynamics_active(c);
  return s;
}

/// Sets the structure's choices on a configuration and its constants.
template <class Scalar>
void apply_structure(const PlantStructure& s, PlantConfig<Scalar>& c, quadsmc::detail::BodyConstants<Scalar>& k) {
  c.model = s.model;
  c.rotors = s.rotors;
  c.vehicle.rotor.model = s.rotor_model;
  c.vehicle.airframe.layout = s.layout;
  c.aerodynamic_friction = s.aerodynamic_friction;
  c.gyroscopic = s.gyroscopic;
  c.aerodynamics.rotor_drag = s.rotor_drag;
  c.aerodynamics.inflow = s.inflow;
  k.rotors.paper_plus = s.paper_plus;
}

namespace internal {
template <class Scalar, int N, class F>
void visit(Eigen::Matrix<Scalar, N, 1>& v, F& f) {
  for (int i = 0; i < N; ++i) f(v[i]);
}
}  // namespace internal

/// f(value) on every number of a plant configuration and its constants, in one fixed order.
template <class Scalar, class F>
void for_each_value(PlantConfig<Scalar>& c, quadsmc::detail::BodyConstants<Scalar>& k, F&& f) {
  VehicleParams<Scalar>& v = c.vehicle;
  f(v.mass);
  f(v.arm_length);
  f(v.gravity);
  internal::visit(v.inertia, f);
  internal::visit(v.rotational_friction, f);
  internal::visit(v.translational_drag, f);
  RotorParams<Scalar>& r = v.rotor;
  for (Scalar* x : {&r.thrust_coeff, &r.drag_coeff, &r.rotor_inertia, &r.motor_gain, &r.friction_const, &r.friction_lin,
                    &r.friction_quad, &r.voltage_max, &r.time_constant, &r.speed_min, &r.speed_max, &r.thrust_curve,
                    &r.rotor_drag_coeff, &r.inflow_coeff}) {
    f(*x);
  }
  Airframe<Scalar>& a = v.airframe;
  internal::visit(a.rotor_x, f);
  internal::visit(a.rotor_y, f);
  internal::visit(a.spin, f);
  internal::visit(a.thrust_scale, f);
  internal::visit(a.drag_scale, f);
  f(a.rotor_height);
  internal::visit(c.wind_velocity, f);
  internal::visit(c.wind_force, f);
  internal::visit(c.disturbance_torque, f);
  f(k.inv_mass);
  internal::visit(k.inv_inertia, f);
  RotorGeometry<Scalar>& g = k.rotors;
  internal::visit(g.x, f);
  internal::visit(g.y, f);
  internal::visit(g.spin, f);
  internal::visit(g.thrust_coeff, f);
  internal::visit(g.drag_coeff, f);
  f(g.height);
}

}  // namespace quadsmc::lanes
