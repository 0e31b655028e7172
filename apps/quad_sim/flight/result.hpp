// How one flight ended, as every engine reports it.
#pragma once
#include <string>

#include "flight/observers.hpp"

namespace quadsmc::sim {

struct RunResult {
  Summary summary;
  bool diverged = false;
  double failure_time = 0;  // s
  std::string failure;      // why it stopped
};

}  // namespace quadsmc::sim
