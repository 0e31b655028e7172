// quad_sim's commands. Each takes the arguments after its name (io/arguments.hpp's grammar) and
// returns its exit code (cli/run_command.hpp).
#pragma once
#include <string>
#include <vector>

namespace quadsmc::sim {

/// quad_sim [OPTIONS]: one flight, or a batch of them (--batch N).
int fly_command(const std::vector<std::string>& args);
/// quad_sim campaign FILE [OPTIONS]: one shard of a campaign, or one of its flights alone.
int campaign_command(const std::vector<std::string>& args);
/// quad_sim merge [OPTIONS] SHARD...: a campaign's shards checked, combined and reported.
int merge_command(const std::vector<std::string>& args);
/// quad_sim compare [OPTIONS]: the controllers side by side through one suite of scenarios.
int compare_command(const std::vector<std::string>& args);

}  // namespace quadsmc::sim
