#include "flight/observers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>

#include "io/text.hpp"

namespace quadsmc::sim {

using detail::in_double;  // quadsmc/sim/tracking_error.hpp: a double flight's vectors are not copied

template <class Scalar>
RotorWrench<Scalar> acting_wrench(const PlantConfig<Scalar>& plant, const FlightTick<Scalar>& tick) {
  return rotor_wrench(plant.vehicle, acting_rotor_speed(plant, tick.state, tick.command));
}

template <class Scalar>
void FlightStatistics<Scalar>::operator()(const FlightTick<Scalar>& tick) {
  const PlantState<double>& x = in_double(tick.state);
  if (tick.control_tick && tick.control.is_fallback()) ++sum_.fallback_updates;
  if (!all_finite(x)) return;
  tracking_(tick);
  const Vector3<double> reference = in_double(tick.setpoint.position), error = position(x) - reference;
  if (tick.step == 0) first_setpoint_ = reference;
  const Vector3<double> moved = reference - first_setpoint_;
  const double moved_norm = moved.norm();
  if (moved_norm > 0) sum_.overshoot = std::max(sum_.overshoot, error.dot(moved) / moved_norm);
  if (error.squaredNorm() > 0.05 * 0.05) sum_.last_time_outside_5cm = double(tick.time);
  const RotorWrench<Scalar> acting = acting_wrench(plant_, tick);
  const double thrust = double(acting.thrust);
  sum_thrust_ += thrust;
  sum_torque_ += in_double(acting.torque).squaredNorm();
  if (tick.step > 0) variation_ += std::abs(thrust - previous_thrust_);
  previous_thrust_ = thrust;
  if (tick.step < loop_.steps) {  // the status holds over the step that follows
    if (tick.control.status & status_mixer_saturated_mask) ++saturated_steps_;
    if (tick.control.status & (status_tilt_limited | status_vertical_accel_limited)) ++limited_steps_;
  }
}

template <class Scalar>
Summary FlightStatistics<Scalar>::summary(std::int64_t steps_done) const {
  Summary s = sum_;
  const double dt = double(loop_.dt);
  s.steps = steps_done;
  s.saturation_time = double(saturated_steps_) * dt;
  s.tilt_limit_time = double(limited_steps_) * dt;
  s.error_samples = tracking_.samples();
  s.rms_position = tracking_.rms_position();
  s.max_position = tracking_.max_position();
  s.rms_yaw = tracking_.rms_yaw();
  s.max_yaw = tracking_.max_yaw();
  s.max_tilt = tracking_.max_tilt();
  const double samples = double(steps_done + 1);
  s.mean_thrust = sum_thrust_ / samples;
  s.rms_torque = std::sqrt(sum_torque_ / samples);
  const double flown = double(steps_done) * dt;
  s.thrust_variation_rate = flown > 0 ? variation_ / flown : 0.0;
  return s;
}

const std::vector<std::string>& csv_column_names() {
  static const std::vector<std::string> names = {
      "t",       "x",         "y",       "z",     "vx",    "vy",      "vz",      "psi",       "theta",   "phi",
      "psi_dot", "theta_dot", "phi_dot", "x_ref", "y_ref", "z_ref",   "psi_ref", "theta_ref", "phi_ref", "u",
      "tau_x",   "tau_y",     "tau_z",   "w1",    "w2",    "w3",      "w4",      "V1",        "V2",      "V3",
      "V4",      "S_x",       "S_y",     "S_z",   "S_psi", "S_theta", "S_phi",   "status"};
  return names;
}

template <class Scalar>
void CsvRows<Scalar>::add(Scalar v) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round-trip form
  if (!line_.empty()) line_ += ',';
  line_.append(buffer, ec == std::errc() ? ptr : buffer);
}

template <class Scalar>
void CsvRows<Scalar>::operator()(const FlightTick<Scalar>& tick) {
  const PlantState<Scalar>& x = tick.state;
  if (file_ == nullptr || !(tick.step % log_every_ == 0 || !all_finite(x))) return;
  const RotorWrench<Scalar> wrench = acting_wrench(plant_, tick);
  const Vector4<Scalar> speed = acting_rotor_speed(plant_, x, tick.command);
  const Setpoint<Scalar>& sp = tick.setpoint;
  const ControlOutput<Scalar>& c = tick.control;
  for (Scalar v : {tick.time,
                   x[StateIndex::x],
                   x[StateIndex::y],
                   x[StateIndex::z],
                   x[StateIndex::x_dot],
                   x[StateIndex::y_dot],
                   x[StateIndex::z_dot],
                   x[StateIndex::psi],
                   x[StateIndex::theta],
                   x[StateIndex::phi],
                   x[StateIndex::psi_dot],
                   x[StateIndex::theta_dot],
                   x[StateIndex::phi_dot],
                   sp.position[0],
                   sp.position[1],
                   sp.position[2],
                   sp.yaw,
                   c.theta_ref,
                   c.phi_ref,
                   wrench.thrust,
                   wrench.torque[0],
                   wrench.torque[1],
                   wrench.torque[2]}) {
    add(v);
  }
  for (int i = 0; i < 4; ++i) add(speed[i]);
  for (int i = 0; i < 4; ++i) add(tick.command.voltage[i]);
  for (int i = 0; i < 6; ++i) add(c.surface[i]);
  line_ += ',' + std::to_string(c.status) + '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
  line_.clear();
  ++rows_;
}

template <class Scalar>
bool DivergenceMonitor<Scalar>::operator()(const FlightTick<Scalar>& tick) {
  const PlantState<double>& x = in_double(tick.state);
  std::string why;
  if (!all_finite(x)) {
    why = "the state is no longer finite";
  } else if (std::abs(x[StateIndex::theta]) > abort_tilt || std::abs(x[StateIndex::phi]) > abort_tilt) {
    why = "tilt beyond " + format_number(abort_tilt) + " rad (pitch " + format_number(x[StateIndex::theta]) +
          ", roll " + format_number(x[StateIndex::phi]) + " rad)";
  } else if ((in_double(tick.setpoint.position) - position(x)).norm() > abort_distance) {
    why = "more than " + format_number(abort_distance) + " m from the reference";
  } else if (tick.control_tick && (tick.control.status & status_tracking_lost)) {
    tracking_lost_ = true;
    why = std::string(tracking_lost_prefix) + "error " +
          format_number(std::round((in_double(tick.setpoint.position) - position(x)).norm() * 1e6) / 1e6) +
          " m, tilt " +
          format_number(std::round(std::acos(std::cos(x[StateIndex::theta]) * std::cos(x[StateIndex::phi])) * 1e6) /
                        1e6) +
          " rad (the controller's envelope: --max-tracking-error, --max-tracking-tilt)";
  }
  if (why.empty()) return true;
  failure_ = why;
  failure_time_ = double(tick.time);
  return false;
}

template class FlightStatistics<double>;
template class FlightStatistics<float>;
template class CsvRows<double>;
template class CsvRows<float>;
template class DivergenceMonitor<double>;
template class DivergenceMonitor<float>;

}  // namespace quadsmc::sim
