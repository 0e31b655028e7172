// One quad_sim flight set up from its Scenario: plant, controller, reference, measurement noise
// and observers, in double or (--precision float) in float. The scalar loop flies it whole
// (fly()); the batch engine runs its control and observer halves (steps()) while it integrates
// many flights' plants in lanes.
#pragma once

#include <cstdio>
#include <type_traits>

#include "flight/chosen_controller.hpp"
#include "flight/observers.hpp"
#include "flight/result.hpp"
#include "scenario/checks.hpp"
#include "scenario/options.hpp"

namespace quadsmc::sim {

/// The scenario's path and yaw: analytic, or through waypoints.
struct ScenarioReference {
  TrajectoryKind kind;
  Reference<double> analytic;
  WaypointPath waypoints;
  Setpoint<double> operator()(double t) const;
};

ScenarioReference make_reference(const Scenario& o);

/// The reference in the flight's scalar: worked out in double, then rounded.
template <class Scalar>
struct ReferenceIn {
  const ScenarioReference* reference;
  Setpoint<Scalar> operator()(Scalar t) const {
    if constexpr (std::is_same_v<Scalar, double>) {
      return (*reference)(t);
    } else {
      return (*reference)(double(t)).template cast<Scalar>();
    }
  }
};

/// The body state with the scenario's Gaussian noise (drawn in double); all twelve channels drawn
/// at every call, in state order, so each channel's noise depends on the seed only.
template <class Scalar>
class NoisyMeasurement {
 public:
  explicit NoisyMeasurement(const Scenario& o);
  BodyState<Scalar> operator()(std::int64_t, Scalar, const PlantState<Scalar>& x);

 private:
  Random noise_;
  double sigma_[StateIndex::body_size];
  bool noisy_;
};

template <class Scalar>
class Flight {
 public:
  using Steps = ClosedLoopSteps<Scalar, ChosenController<Scalar>, ReferenceIn<Scalar>, NoisyMeasurement<Scalar>,
                                FlightStatistics<Scalar>, CsvRows<Scalar>, DivergenceMonitor<Scalar>>;
  /// Checks the scenario (UsageError) and sets the flight up; one row every `log_every` physics
  /// steps goes to `csv` when it is not null.
  Flight(const Scenario& o, std::FILE* csv, std::int64_t log_every = 1);
  Flight(const Flight&) = delete;
  Flight& operator=(const Flight&) = delete;

  /// Flies it on the library's closed loop.
  RunResult fly();

  const ClosedLoopSpec<Scalar>& spec() const { return spec_; }
  const Plant<Scalar>& plant() const { return plant_; }
  Steps& steps() { return steps_; }
  /// The figures of a flight that ended as `r` says.
  RunResult result(const LoopResult<PlantState<Scalar>>& r) const;

 private:
  ClosedLoopSpec<Scalar> spec_;
  Plant<Scalar> plant_;
  ChosenController<Scalar> controller_;
  ScenarioReference reference_;
  ReferenceIn<Scalar> reference_in_;
  NoisyMeasurement<Scalar> measure_;
  FlightStatistics<Scalar> statistics_;
  CsvRows<Scalar> rows_;
  DivergenceMonitor<Scalar> monitor_;
  Steps steps_;
};

}  // namespace quadsmc::sim
