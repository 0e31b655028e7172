// quadsmc: umbrella header. Firmware should include quadsmc/controller.hpp instead.
#pragma once

#include "quadsmc/closed_loop.hpp"
#include "quadsmc/controller.hpp"
#include "quadsmc/loop.hpp"
#include "quadsmc/models.hpp"
#include "quadsmc/rk4.hpp"
#include "quadsmc/trajectory.hpp"
