// quad_sim merge [--out MERGED.csv] [--report DIR] SHARD...: the steps of campaign/merge.hpp.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "campaign/merge.hpp"
#include "cli/commands.hpp"
#include "cli/run_command.hpp"
#include "io/arguments.hpp"

namespace quadsmc::sim {

namespace {

const OptionSyntax kMergeOptions[] = {
    {"out", false, "MERGED.csv"},
    {"report", false, "DIR"},
    {nullptr, false, ""},
};

const char kMergeHelp[] =
    "usage: quad_sim merge [--out MERGED.csv] [--report DIR] SHARD...\n"
    "Checks that the shards are of one campaign and hold each of its flights once, and prints the report:\n"
    "failure rates with 95 % Wilson intervals per grid point, percentiles, the worst flights (docs/campaigns.md).\n"
    "  --out MERGED.csv  the merged file: the bytes of the campaign flown in one run (never one of the shards)\n"
    "  --report DIR      the report's tables (points.csv, worst.csv, summary.txt) and figures in DIR\n"
    "  --help            this text\n";

struct MergeArgs {
  std::string out, report;
  std::vector<std::string> shards;
  bool help = false;
};

MergeArgs parse_merge_args(const std::vector<std::string>& args) {
  const CommandLine line = parse_command_line(args, "quad_sim merge", kMergeOptions);
  MergeArgs a;
  a.help = line.help;
  for (const char* name : {"out", "report"}) {
    if (const Argument* given = line.find(name)) {
      if (given->value.empty()) throw UsageError(std::string("--") + name + ": expected a path, got an empty string");
      (std::string(name) == "out" ? a.out : a.report) = given->value;
    }
  }
  a.shards = line.positional;
  if (!a.help && a.shards.empty())
    throw UsageError("expected the shard files (quad_sim merge [--out F] [--report DIR] SHARD...)");
  return a;
}

// The merged file is a new one: never one of the shards it is made of (through links too).
void refuse_output_over_a_shard(const MergeArgs& a) {
  struct stat out_stat {};
  if (a.out.empty() || ::stat(a.out.c_str(), &out_stat) != 0) return;
  for (const std::string& shard : a.shards) {
    struct stat shard_stat {};
    if (::stat(shard.c_str(), &shard_stat) == 0 && shard_stat.st_dev == out_stat.st_dev &&
        shard_stat.st_ino == out_stat.st_ino) {
      throw UsageError("--out: " + a.out + " is the shard " + shard +
                       ": the merge writes a new file and never replaces its inputs");
    }
  }
}

}  // namespace

int merge_command(const std::vector<std::string>& args) {
  return run_command("quad_sim merge", [&] {
    const MergeArgs a = parse_merge_args(args);
    if (a.help) return write_to_stdout("quad_sim merge", kMergeHelp);
    refuse_output_over_a_shard(a);
    const MergedCampaign merged = read_shards(a.shards);
    if (!a.out.empty()) write_merged(merged, a.out);
    const MergeReport report = merge_report(merged);
    std::fputs(report.summary.c_str(), stdout);
    std::fprintf(stderr, "  read %zu flights in %s s (%s flights/s)\n", merged.rows.size(),
                 format_number(merged.read_seconds).c_str(),
                 format_number(std::round(double(merged.rows.size()) / std::max(merged.read_seconds, 1e-9))).c_str());
    if (!a.report.empty()) {
      for (const std::string& figure : write_report(merged, report, a.report))
        std::fprintf(stderr, "  plotted %s\n", figure.c_str());
      std::fprintf(stderr, "  wrote %s/points.csv, worst.csv, summary.txt\n", a.report.c_str());
    }
    return int(kExitDone);
  });
}

}  // namespace quadsmc::sim
