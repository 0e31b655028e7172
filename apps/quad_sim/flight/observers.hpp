// The observers of a quad_sim flight, each called at every physics step of the closed loop:
// the error and effort statistics, the CSV rows, and the divergence monitor. A flight in float
// (--precision float) has them too: they read its state and sum in double.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <quadsmc/quadsmc.hpp>

namespace quadsmc::sim {

template <class Scalar>
using FlightTick = Tick<Scalar>;

struct Summary {
  double rms_position = 0, max_position = 0;  // m, over t >= settle_time
  double rms_yaw = 0, max_yaw = 0;            // rad, over t >= settle_time
  double mean_thrust = 0;                     // N
  double rms_torque = 0;                      // N m, |tau_b|
  double thrust_variation_rate = 0;           // N/s: total variation of u over the flight, per second
  double saturation_time = 0;                 // s with the mixer saturated
  double tilt_limit_time = 0;                 // s with the desired tilt or U_z limited
  double max_tilt = 0;                        // rad, acos(cos(theta) cos(phi)), over t >= settle_time
  // A step's figures, over the whole flight: how far the position went past the setpoint along
  // the setpoint's displacement from its first value (m, 0 while the setpoint has not moved),
  // and the last time the position error exceeded 5 cm (s; 0 if it never did).
  double overshoot = 0;
  double last_time_outside_5cm = 0;
  std::int64_t fallback_updates = 0;  // controller updates that gave the safe output
  std::int64_t steps = 0;             // physics steps flown
  std::int64_t error_samples = 0;     // steps at t >= settle_time behind the error figures
  std::int64_t rows = 0;              // CSV rows written
};

/// Thrust and torque the rotors produce at this step.
template <class Scalar>
RotorWrench<Scalar> acting_wrench(const PlantConfig<Scalar>& plant, const FlightTick<Scalar>& tick);

/// Tracking error from settle_time on (the library's TrackingError), control effort, chattering and
/// saturation.
template <class Scalar>
class FlightStatistics {
 public:
  FlightStatistics(const PlantConfig<Scalar>& plant, double settle_time, const LoopConfig<Scalar>& loop)
      : plant_(plant), tracking_(settle_time), loop_(loop) {}
  void operator()(const FlightTick<Scalar>& tick);
  /// The figures after `steps_done` physics steps.
  Summary summary(std::int64_t steps_done) const;

 private:
  const PlantConfig<Scalar>& plant_;
  TrackingError<Scalar> tracking_;  // the error figures from settle_time on (quadsmc/sim/tracking_error.hpp)
  LoopConfig<Scalar> loop_;
  Summary sum_;
  double sum_thrust_ = 0, sum_torque_ = 0, variation_ = 0, previous_thrust_ = 0;
  Vector3<double> first_setpoint_ = Vector3<double>::Zero();  // the setpoint at step 0
  std::int64_t saturated_steps_ = 0, limited_steps_ = 0;
};

/// The CSV's column names, in order.
const std::vector<std::string>& csv_column_names();

/// The CSV rows: one every `log_every` steps, and the step that is no longer finite. Numbers in
/// their shortest round-trip form in the flight's scalar.
template <class Scalar>
class CsvRows {
 public:
  CsvRows(std::FILE* file, const PlantConfig<Scalar>& plant, std::int64_t log_every)
      : file_(file), plant_(plant), log_every_(log_every) {
    line_.reserve(1024);
  }
  void operator()(const FlightTick<Scalar>& tick);
  std::int64_t rows() const { return rows_; }

 private:
  void add(Scalar v);
  std::FILE* file_;
  const PlantConfig<Scalar>& plant_;
  std::int64_t log_every_;
  std::int64_t rows_ = 0;
  std::string line_;
};

/// Stops the flight when the state is no longer finite, the tilt leaves the Euler-angle
/// plant's range, or the vehicle is lost far from its reference.
template <class Scalar>
class DivergenceMonitor {
 public:
  /// How failure() begins when the controller reported tracking lost (left its envelope).
  static constexpr const char* tracking_lost_prefix = "tracking lost: ";
  static constexpr double abort_tilt = 1.4;         // rad, |theta| or |phi|
  static constexpr double abort_distance = 1000.0;  // m from the reference
  bool operator()(const FlightTick<Scalar>& tick);
  bool diverged() const { return !failure_.empty(); }
  /// The flight left the controller's tracking envelope (a kind of divergence).
  bool tracking_lost() const { return tracking_lost_; }
  double failure_time() const { return failure_time_; }
  const std::string& failure() const { return failure_; }

 private:
  std::string failure_;
  double failure_time_ = 0;
  bool tracking_lost_ = false;
};

}  // namespace quadsmc::sim
