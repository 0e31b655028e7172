// The exit codes of every quad_sim command, and the one policy that turns a command's errors
// into a message on standard error and its exit code.
#pragma once
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "io/errors.hpp"

namespace quadsmc::sim {

enum ExitCode : int {
  kExitDone = 0,      // finished; its outputs are complete
  kExitError = 1,     // an output could not be written (OutputError), or an internal error
  kExitUsage = 2,     // bad input (UsageError): nothing was flown or written
  kExitDiverged = 3,  // one flight diverged or left the tracking envelope; its rows are kept
};

/// Runs `body` (which returns an exit code) and reports what it throws as "PROGRAM: message":
/// a UsageError exits 2, an OutputError 1. Anything else is left to main(), an internal error.
template <class Body>
int run_command(const std::string& program, Body&& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return kExitUsage;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", program.c_str(), e.what());
    return kExitError;
  }
}

/// Writes `text` (a command's --help) to standard output: kExitDone, or kExitError with a
/// message when standard output cannot be written.
inline int write_to_stdout(const std::string& program, const std::string& text) {
  if (std::fputs(text.c_str(), stdout) >= 0 && std::fflush(stdout) == 0 && !std::ferror(stdout)) return kExitDone;
  std::fprintf(stderr, "%s: writing standard output failed: %s\n", program.c_str(), std::strerror(errno));
  return kExitError;
}

}  // namespace quadsmc::sim
