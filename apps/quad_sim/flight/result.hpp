// How one flight ended, as every engine reports it.
#pragma once
#include <string>

#include "flight/observers.hpp"

namespace quadsmc::sim {

struct RunResult {
  Summary summary;
  bool diverged = false;
  bool tracking_lost = false;  // diverged by leaving the controller's envelope
  double failure_time = 0;     // s
  std::string failure;         // why it stopped (after DivergenceMonitor::tracking_lost_prefix when tracking was lost)
};

}  // namespace quadsmc::sim
