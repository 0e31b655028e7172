// A campaign's shards merged, in named steps: read_shards (each shard's header and rows checked
// as untrusted input, the campaign covered once), write_merged (the bytes of a single run), then
// merge_report (per-point failure rates and percentiles, the worst flights, the most influential
// parameter) and write_report (its tables and figures).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "campaign/campaign.hpp"

namespace quadsmc::sim {

/// One flight's row of a shard, as the report reads it.
struct MergedRow {
  std::int64_t point = 0;
  std::vector<double> values;  // swept, then uncertain
  double rms = 0, tilt = 0;
  Outcome outcome = Outcome::ok;
  std::string text;  // the row as written, newline included
  bool failed() const { return outcome != Outcome::ok; }
  bool lost() const { return is_lost(outcome); }
};

/// A shard's header, as read.
struct ShardHeader {
  std::string path, identity, campaign_line, file;  // identity: the header up to the shard line
  std::string version = "an unknown version";       // "quadsmc X.Y.Z", from the first header line
  std::vector<std::string> head;                    // the campaign's header lines
  std::string columns;
  std::int64_t begin = 0, end = 0, flights = 0, points = 0;
  std::size_t swept = 0, uncertain = 0;  // the campaign's sweeps and uncertain parameters
  /// The columns its header declares.
  CampaignColumns columns_schema() const { return {swept, uncertain}; }
};

struct MergedCampaign {
  std::vector<ShardHeader> shards;
  std::vector<MergedRow> rows;           // by flight: every flight of the campaign once
  std::vector<std::string> value_names;  // the swept labels, then the uncertain parameters
  std::size_t swept = 0;                 // how many of value_names are swept (from the header)
  double read_seconds = 0;
};

/// Reads the shards of one campaign. Throws UsageError naming the file, line and field of what
/// quad_sim campaign could not have written, a shard of another campaign, a flight missing or
/// given twice.
MergedCampaign read_shards(const std::vector<std::string>& paths);

/// The merged file: the campaign's header and every row in flight order. Throws OutputError.
void write_merged(const MergedCampaign& m, const std::string& path);

struct MergeReport {
  std::string summary;          // what quad_sim merge prints
  std::string points_csv;       // per grid point: failure rate, Wilson interval, percentiles
  std::string worst_csv;        // the worst flights and the command that replays each
  std::size_t influential = 0;  // index into value_names; value_names.size(): none
  double rho = 0;               // its Spearman correlation with the RMS error
};

MergeReport merge_report(const MergedCampaign& m);

/// The report's files and figures in `dir` (created if needed); returns the figures written.
/// Throws OutputError.
std::vector<std::string> write_report(const MergedCampaign& m, const MergeReport& r, const std::string& dir);

}  // namespace quadsmc::sim
