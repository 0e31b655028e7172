// The controller a scenario chose (--controller): quadsmc's sliding-mode controller, the geometric
// baseline or the cascaded PID, behind the one update() the closed loop calls. A switch on the kind, no
// virtual call, so that each flies exactly as it does alone.
#pragma once

#include "scenario/checks.hpp"
#include "scenario/options.hpp"

namespace quadsmc::sim {

template <class Scalar_>
class ChosenController {
 public:
  using Scalar = Scalar_;
  /// For a scenario check_scenario() accepted.
  explicit ChosenController(const Scenario& o)
      : kind_(o.controller_kind),
        sliding_mode_(o.vehicle.cast<Scalar>(), o.controller.cast<Scalar>()),
        geometric_(o.vehicle.cast<Scalar>(), geometric_config(o).cast<Scalar>()),
        pid_(o.vehicle.cast<Scalar>(), pid_config(o).cast<Scalar>()) {}

  void update(ControlOutput<Scalar>& out, const BodyState<Scalar>& state, const Setpoint<Scalar>& setpoint, Scalar dt,
              const Vector4<Scalar>* measured_rotor_speed) noexcept {
    if (kind_ == ControllerKind::geometric) {
      geometric_.update(out, state, setpoint, dt, measured_rotor_speed);
    } else if (kind_ == ControllerKind::pid) {
      pid_.update(out, state, setpoint, dt, measured_rotor_speed);
    } else {
      sliding_mode_.update(out, state, setpoint, dt, measured_rotor_speed);
    }
  }

 private:
  ControllerKind kind_;
  SlidingModeController<Scalar> sliding_mode_;
  GeometricController<Scalar> geometric_;
  PidController<Scalar> pid_;
};

}  // namespace quadsmc::sim
