// quadsmc: everything a flight firmware includes: the scalar core, the vehicle's parameters and
// kinematics, the conversion of an estimator's state, and the controller. No plant models, no
// simulator, no I/O.
#pragma once

#include "quadsmc/control/controller.hpp"
#include "quadsmc/control/gain_design.hpp"
#include "quadsmc/control/geometric_design.hpp"
#include "quadsmc/control/pid_design.hpp"
#include "quadsmc/control/output_invariants.hpp"
#include "quadsmc/core/version.hpp"
#include "quadsmc/model/estimator_state.hpp"
