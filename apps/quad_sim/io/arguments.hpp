// One grammar for the arguments of every quad_sim command:
//  - an option starts with "--" and appears at most once;
//  - an option that takes a value reads it after '=' (--out=run.csv) or as the next argument
//    (--out run.csv); a flag takes none, or a value after '=' for the command to read;
//  - --help and -h ask for the command's help, wherever they stand;
//  - every other argument is positional, in order.
// Each command says which options it knows; the messages name the command and the option.
#pragma once
#include <string>
#include <vector>

namespace quadsmc::sim {

struct OptionSyntax {
  const char* name;     ///< without the leading "--"
  bool flag;            ///< takes no value on the command line
  const char* metavar;  ///< what the value looks like, for "missing value" messages ("" for a flag)
};

struct Argument {
  std::string name;        ///< the option's name without "--"
  std::string value;       ///< its value ("" for a bare flag)
  bool has_value = false;  ///< a value was given (always, for an option that takes one)
};

struct CommandLine {
  std::vector<Argument> options;  ///< in the order given, each name once
  std::vector<std::string> positional;
  bool help = false;
  /// The option named `name`, or nullptr when it was not given.
  const Argument* find(const std::string& name) const;
};

/// Splits `args` by the grammar above. `command` ("quad_sim campaign") names the command in
/// messages; `options` are the ones it knows (a null name ends the list). Throws UsageError
/// naming the option: unknown, given twice, or missing its value.
CommandLine parse_command_line(const std::vector<std::string>& args, const std::string& command,
                               const OptionSyntax* options);

}  // namespace quadsmc::sim
