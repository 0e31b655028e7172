// One flight written to its output, the same way by every command that flies one.
#pragma once
#include <string>

#include "scenario/options.hpp"

namespace quadsmc::sim {

/// Flies `options` and writes its CSV to options.out (or the default path): the provenance with
/// `command_line`, the rows, and "# complete" or "# FAILED" last. A flight that diverges or leaves
/// the tracking envelope keeps its rows as NAME.FAILED.csv and is reported as "PROGRAM: ...";
/// with a plot folder its figures follow. Returns the exit code (kExitDiverged when it failed);
/// throws UsageError for an invalid scenario, OutputError when a file cannot be written.
int write_flight(const SimOptions& options, const std::string& command_line, const std::string& program);

}  // namespace quadsmc::sim
