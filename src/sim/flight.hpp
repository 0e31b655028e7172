// One quad_sim flight set up from its options: plant, controller, reference, measurement noise
// and observers. The scalar loop flies it whole (fly()); the batch engine runs its control and
// observer halves (steps()) while it integrates many flights' plants in lanes.
#pragma once

#include <cstdio>

#include "observers.hpp"
#include "options.hpp"
#include "simulation.hpp"

namespace quadsmc::sim {

/// The scenario's path and yaw: analytic, or through waypoints.
struct ScenarioReference {
  TrajectoryKind kind;
  Reference<double> analytic;
  WaypointPath waypoints;
  Setpoint<double> operator()(double t) const;
};

ScenarioReference make_reference(const SimOptions& o);

/// The body state with the options' Gaussian noise; all twelve channels drawn at every call, in
/// state order, so each channel's noise depends on the seed only.
class NoisyMeasurement {
 public:
  explicit NoisyMeasurement(const SimOptions& o);
  BodyState<double> operator()(std::int64_t, double, const PlantState<double>& x);

 private:
  Random noise_;
  double sigma_[StateIndex::body_size];
  bool noisy_;
};

class Flight {
 public:
  using Steps = ClosedLoopSteps<double, SlidingModeController<double>, ScenarioReference, NoisyMeasurement,
                                FlightStatistics, CsvRows, DivergenceMonitor>;
  /// Checks the scenario (UsageError) and sets the flight up; rows go to `csv` when not null.
  Flight(const SimOptions& o, std::FILE* csv);
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  /// Flies it on the library's closed loop.
  RunResult fly();

  const ClosedLoopSpec<double>& spec() const { return spec_; }
  const Plant<double>& plant() const { return plant_; }
  Steps& steps() { return steps_; }
  /// The figures of a flight that ended as `r` says.
  RunResult result(const LoopResult<PlantState<double>>& r) const;

 private:
  ClosedLoopSpec<double> spec_;
  Plant<double> plant_;
  SlidingModeController<double> controller_;
  ScenarioReference reference_;
  NoisyMeasurement measure_;
  FlightStatistics statistics_;
  CsvRows rows_;
  DivergenceMonitor monitor_;
  Steps steps_;
};

}  // namespace quadsmc::sim
