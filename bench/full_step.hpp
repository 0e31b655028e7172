// quadsmc's full closed-loop step as the benchmark measures it (reference, controller, mixer,
// rotors, plant, RK4 at dt = 1 ms), from the same start as reference_step.hpp.
#pragma once

#include <cstdint>

#include <quadsmc/quadsmc.hpp>

namespace quadsmc_bench {

template <class Scalar>
struct FullStep {
  using PlantModel = quadsmc::PlantModel;
  using StateIndex = quadsmc::StateIndex;
  template <class T>
  using Vector3 = quadsmc::Vector3<T>;
  template <class T>
  using Vector4 = quadsmc::Vector4<T>;

  quadsmc::PlantConfig<Scalar> plant;
  quadsmc::Plant<Scalar> model;
  quadsmc::SlidingModeController<Scalar> controller;
  quadsmc::Reference<Scalar> reference;
  quadsmc::PlantState<Scalar> x;
  explicit FullStep(PlantModel kind)
      : plant{quadsmc::presets::paper<Scalar>(), kind, quadsmc::RotorModel::dc_motor},
        model(plant),
        controller(plant.vehicle, quadsmc::presets::paper_config<Scalar>(quadsmc::extraction_for(kind))),
        x(quadsmc::hover_state(plant.vehicle, Vector3<Scalar>(Scalar(0.9), Scalar(0.1), Scalar(1)))) {
    reference.yaw.kind = quadsmc::YawKind::sinusoid;
    x[StateIndex::theta] = Scalar(0.02);
    x[StateIndex::phi] = Scalar(-0.03);
    x[StateIndex::psi_dot] = Scalar(0.1);
  }
  // reference, controller, mixer, rotors, plant, RK4: one physics step at 1 kHz
  void step(std::int64_t k) {
    const Scalar dt = Scalar(1e-3);
    const Scalar t = Scalar(k % 20000) * dt;
    const Vector4<Scalar> speed = x.template segment<4>(StateIndex::rotor_speed_0);
    const quadsmc::ControlOutput<Scalar> o =
        controller.update(x.template head<StateIndex::body_size>(), reference(t), dt, &speed);
    const quadsmc::ActuatorCommand<Scalar> cmd = quadsmc::actuator_command<Scalar>(o);
    const auto f = [&](Scalar, const quadsmc::PlantState<Scalar>& y) { return this->model.derivative(y, cmd); };
    x = quadsmc::project_plant_state(quadsmc::rk4_step(f, t, x, dt));
  }
};

}  // namespace quadsmc_bench
