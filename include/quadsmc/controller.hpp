// quadsmc: everything a flight firmware includes. No simulator parts, no I/O.
#pragma once

#include "quadsmc/config.hpp"
#include "quadsmc/kinematics.hpp"
#include "quadsmc/math.hpp"
#include "quadsmc/params.hpp"
#include "quadsmc/rotors.hpp"
#include "quadsmc/smc.hpp"
#include "quadsmc/state.hpp"
#include "quadsmc/trig.hpp"
