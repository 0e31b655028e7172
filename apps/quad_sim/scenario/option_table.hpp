// quad_sim's options as one table of rows: each names its command-line option, its key in the
// TOML parameter file, its valid range (the library's own for vehicle and controller fields),
// its help, and how to read and print its value. The command line, the parameter file, --help
// and the CSV's provenance header all read it.
#pragma once

#include <string>

#include "scenario/options.hpp"

namespace quadsmc::sim {

/// What a value is, as the parameter file must spell it.
enum class ValueKind { number, numbers, integer, boolean, text, points };

struct Option {
  const char* name;     ///< --name on the command line
  const char* section;  ///< TOML table
  const char* key;      ///< TOML key
  const char* metavar;  ///< what the value looks like
  const char* unit;
  const char* help;
  const Range* range;  ///< numbers and vectors: each value's range; nullptr for the others
  /// Reads `text` into the options; throws std::invalid_argument naming the range.
  void (*set)(SimOptions& options, const std::string& text, const Option& self);
  /// The current value in TOML syntax; empty for an unset value.
  std::string (*get)(const SimOptions& options, const Option& self);
  /// A scenario's numbers and vectors: sets the number (`index` -1) or the vector's component
  /// `index` to `value`, within the row's range; throws std::invalid_argument naming the range.
  /// nullptr for the other kinds and for how-to-run options. What a campaign draws and sweeps
  /// goes through it.
  void (*set_value)(Scenario& scenario, int index, double value, const Option& self);
  bool flag;       ///< takes no value on the command line
  bool recorded;   ///< in the provenance's parameters (false: how to run, not what to fly)
  ValueKind kind;  ///< the TOML type the parameter file must give
};

/// Every option, in the order of --help.
const Option* option_table_begin();
const Option* option_table_end();

/// "(0, 0.1]": a range as --help and the messages print it.
std::string range_text(const Range& r);

/// The engine --engine names (auto, scalar, sse2, avx2); throws std::invalid_argument naming the
/// choices.
Engine engine_named(const std::string& text);

}  // namespace quadsmc::sim
