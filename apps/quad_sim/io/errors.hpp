// The two kinds of failure every quad_sim command reports, and the exit codes they give
// (cli/run_command.hpp turns them into messages and codes).
#pragma once
#include <stdexcept>

namespace quadsmc::sim {

/// Bad input: the message names the option, file, line or field and the valid range. Exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writing an output failed (a full disk, a closed pipe): the message names the path and the
/// reason. Exit code 1.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace quadsmc::sim
