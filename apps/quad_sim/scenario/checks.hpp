// What a scenario needs beyond each option's own range, checked before anything flies or is
// written: a physical vehicle and plant, whole step counts, rates RK4 can follow, the budgets.
#pragma once
#include "scenario/options.hpp"

namespace quadsmc::sim {

/// The vehicle the plant flies: the options' vehicle with their mass, inertia and rotor-drag errors.
VehicleParams<double> plant_vehicle(const SimOptions& o);

/// Checks everything the flight needs beyond single-option ranges (vehicle validity, rates,
/// whole step counts, the step and output budgets). Throws UsageError naming the option.
void check_scenario(const SimOptions& o);

}  // namespace quadsmc::sim
