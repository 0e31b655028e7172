// quad_sim: flies a quadrotor under sliding-mode control and writes the trajectory. The first
// argument names the command (campaign, merge, compare); without one, quad_sim flies (cli/commands.hpp).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_command.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>& args);
};

constexpr Command kCommands[] = {
    {"campaign", quadsmc::sim::campaign_command},
    {"merge", quadsmc::sim::merge_command},
    {"compare", quadsmc::sim::compare_command},
};

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    for (const Command& c : kCommands) {
      if (!args.empty() && args[0] == c.name) return c.run({args.begin() + 1, args.end()});
    }
    return quadsmc::sim::fly_command(args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quad_sim: internal error: %s\n", e.what());
    return quadsmc::sim::kExitError;
  }
}
