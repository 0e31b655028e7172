// quadsmc: everything: the firmware part (quadsmc/firmware.hpp), the plant models, and the
// simulator's loop, closed loop, references and random numbers.
#pragma once

#include "quadsmc/firmware.hpp"
#include "quadsmc/model/euler_lagrange.hpp"
#include "quadsmc/model/plant.hpp"
#include "quadsmc/sim/closed_loop.hpp"
#include "quadsmc/sim/loop.hpp"
#include "quadsmc/sim/random.hpp"
#include "quadsmc/sim/rk4.hpp"
#include "quadsmc/sim/tracking_error.hpp"
#include "quadsmc/sim/trajectory.hpp"
#include "quadsmc/sim/waypoints.hpp"
