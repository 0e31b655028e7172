#include "io/arguments.hpp"

#include "io/errors.hpp"

namespace quadsmc::sim {

const Argument* CommandLine::find(const std::string& name) const {
  for (const Argument& a : options) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

namespace {

const OptionSyntax* syntax_of(const OptionSyntax* options, const std::string& name) {
  for (const OptionSyntax* o = options; o->name != nullptr; ++o) {
    if (name == o->name) return o;
  }
  return nullptr;
}

std::string shortened(const std::string& name) { return name.size() > 60 ? name.substr(0, 57) + "..." : name; }

}  // namespace

CommandLine parse_command_line(const std::vector<std::string>& args, const std::string& command,
                               const OptionSyntax* options) {
  CommandLine line;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") {
      line.help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      line.positional.push_back(arg);
      continue;
    }
    Argument a;
    a.name = arg.substr(2);
    if (const auto eq = a.name.find('='); eq != std::string::npos) {
      a.value = a.name.substr(eq + 1);
      a.name = a.name.substr(0, eq);
      a.has_value = true;
    }
    const OptionSyntax* syntax = syntax_of(options, a.name);
    if (syntax == nullptr) {
      throw UsageError("--" + shortened(a.name) + ": unknown option of " + command + " (see " + command + " --help)");
    }
    if (line.find(a.name) != nullptr) throw UsageError("--" + a.name + ": given twice (each option at most once)");
    if (!syntax->flag && !a.has_value) {
      if (i + 1 >= args.size()) {
        throw UsageError("--" + a.name + ": missing value" +
                         (*syntax->metavar ? std::string(" (") + syntax->metavar + ")" : ""));
      }
      a.value = args[++i];
      a.has_value = true;
    }
    line.options.push_back(std::move(a));
  }
  return line;
}

}  // namespace quadsmc::sim
