// quadsmc: everything a flight firmware includes: the scalar core, the vehicle's parameters and
// kinematics, and the controller. No plant models, no simulator, no I/O.
#pragma once

#include "quadsmc/control/controller.hpp"
#include "quadsmc/control/output_invariants.hpp"
#include "quadsmc/core/version.hpp"
