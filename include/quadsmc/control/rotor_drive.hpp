// quadsmc: the output stage every controller shares: a thrust and body torque request through
// the mixer (its priorities, mixer.hpp) to rotor speeds, the ESC's normalised commands and, for
// eq. (14)'s DC motors, the voltages; with the status bits of what the mixer changed.
#pragma once

#include <cstdint>

#include "quadsmc/control/mixer.hpp"
#include "quadsmc/control/motor_voltage.hpp"
#include "quadsmc/control/status.hpp"
#include "quadsmc/model/vehicle.hpp"

namespace quadsmc {

template <class Scalar>
class RotorDrive {
 public:
  /// For a valid vehicle; `rotor_speed_gain` k_w (1/s) closes the DC motors' speed loop.
  static RotorDrive from(const VehicleParams<Scalar>& v, Scalar rotor_speed_gain) {
    RotorDrive d;
    d.mixer_ = MixerConstants<Scalar>::from(v);
    d.drives_voltage_ = v.rotor.model == RotorModel::dc_motor;
    if (d.drives_voltage_) d.voltage_map_ = MotorVoltageMap<Scalar>::from(v.rotor, rotor_speed_gain);
    d.motor_command_ = MotorCommandMap<Scalar>::from(v.rotor, d.mixer_);
    return d;
  }

  /// Fills out's thrust, torque, rotor speeds, motor commands and voltages (0 without a DC-motor
  /// model) and sets out.status to `status` with the mixer's bits. `measured_rotor_speed`, when
  /// given, closes the DC motors' speed loop; a bad reading falls back to the feed-forward.
  QUADSMC_ALWAYS_INLINE void drive(ControlOutput<Scalar>& out, Scalar thrust, const Vector3<Scalar>& torque,
                                   std::uint32_t status, const Vector4<Scalar>* measured_rotor_speed) const {
    const MixerOutput<Scalar> mixed = allocate(mixer_, thrust, torque);
    if (mixed.saturation & mixer_thrust_clipped) status |= status_thrust_saturated;
    if (mixed.saturation & mixer_roll_pitch_scaled) status |= status_roll_pitch_saturated;
    if (mixed.saturation & mixer_yaw_scaled) status |= status_yaw_saturated;
    out.thrust = mixed.wrench.thrust;
    out.torque = mixed.wrench.torque;
    out.rotor_speed = mixed.rotor_speed;
    motor_command_.commands(mixed.rotor_force, mixed.rotor_speed, out.motor_command);
    if (drives_voltage_) {
      if (!voltage_map_.voltages(out.rotor_speed, measured_rotor_speed, out.voltage)) {
        status |= status_rotor_feedback_invalid;
      }
    } else {
      out.voltage.setZero();
    }
    out.status = status;
  }

  /// The controllers' safe output when their laws cannot run: `hover_thrust` (m g) and no torque,
  /// rotors at the matching speed; with `configuration_valid` false nothing is trusted: all-zero
  /// output (motors off) and status_config_invalid, the caller checks config_error() before flying.
  void drive_safe(ControlOutput<Scalar>& out, bool configuration_valid, Scalar hover_thrust,
                  std::uint32_t status) const {
    out.clear();
    if (!configuration_valid) {
      out.status = status | status_config_invalid;
      return;
    }
    out.thrust_request = hover_thrust;
    drive(out, hover_thrust, Vector3<Scalar>::Zero(), status, nullptr);
  }

  const MixerConstants<Scalar>& mixer() const { return mixer_; }

 private:
  MixerConstants<Scalar> mixer_{};
  MotorVoltageMap<Scalar> voltage_map_{};
  bool drives_voltage_ = false;  // the rotor has eq. (14)'s DC motor
  MotorCommandMap<Scalar> motor_command_{};
};

}  // namespace quadsmc
