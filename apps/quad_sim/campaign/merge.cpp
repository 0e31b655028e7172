#include "campaign/merge.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

#include "campaign/campaign.hpp"
#include "campaign/statistics.hpp"
#include "io/output_file.hpp"
#include "io/plot.hpp"
#include "io/text.hpp"
#include <quadsmc/core/version.hpp>

namespace quadsmc::sim {

namespace {

// The first field of a shard's row that quad_sim campaign could not have written, or "": the
// flight inside the shard's range, the grid point inside the grid, every number finite and in
// quad_sim's own form, the outcome one of the criteria's.
std::string bad_row_field(const std::vector<std::string>& f, const std::vector<std::string>& names,
                          const ShardHeader& s) {
  const CampaignColumns col = s.columns_schema();
  if (f.size() != col.count()) {
    return "the number of fields (" + std::to_string(f.size()) + ", expected " + std::to_string(col.count()) + ")";
  }
  std::int64_t whole = 0;
  if (!written_whole(f[col.flight], s.begin, s.end - 1, whole)) return names[col.flight];
  if (!written_whole(f[col.point], 0, s.points - 1, whole)) return names[col.point];
  double value = 0;
  for (std::size_t i = col.first_value; i < col.rms_position(); ++i) {
    if (!written_number(f[i], -1e300, 1e300, value)) return names[i];
  }
  const char* bad = bad_measured_field(f, col, std::numeric_limits<std::int64_t>::max());
  return bad != nullptr ? bad : "";
}

// "quadsmc X.Y.Z" from the first header line; untrusted: kept only when made of a version's characters.
void read_version(const std::string& line, ShardHeader& s) {
  const std::string writer = "(quadsmc ";
  const auto at = line.find(writer);
  if (line.rfind("# quad_sim ", 0) != 0 || at == std::string::npos) return;
  const auto close = line.find(')', at);
  const std::string named = close == std::string::npos ? "" : line.substr(at + 1, close - at - 1);
  const bool plain = named.size() > 8 && named.size() <= 40 && std::all_of(named.begin() + 8, named.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
                     });
  if (plain) s.version = named;
}

// "# shard I/K: flights B to E": sets [begin, end). Throws UsageError, also for numbers out of range.
void read_shard_line(const std::string& line, const std::string& path, std::int64_t& begin, std::int64_t& end) {
  long long shard = 0, shards = 0, b = 0, e = 0;
  if (std::sscanf(line.c_str(), "# shard %lld/%lld: flights %lld to %lld", &shard, &shards, &b, &e) != 4) {
    throw UsageError("merge: " + path + ": a bad shard line: " + echo(line));
  }
  // untrusted numbers: a campaign has at most 1e12 flights, so E + 1 cannot overflow
  constexpr long long kMaxFlights = 1000000000000LL;
  if (shard < 0 || shard >= shards || shards > 1000000 || b < 0 || e < b || e >= kMaxFlights) {
    throw UsageError("merge: " + path +
                     ": a bad shard line (0 <= I < K <= 1000000, 0 <= B <= E < 1e12): " + echo(line));
  }
  begin = b;
  end = e + 1;
}

// A header line of a shard ('#'): the shard and file lines, else the campaign's own lines, which
// give its identity, its size, and (in its [campaign] table) its sweeps and uncertain parameters.
void read_header_line(const std::string& line, ShardHeader& s, bool& in_campaign_table) {
  if (line.rfind("# shard ", 0) == 0) return read_shard_line(line, s.path, s.begin, s.end);
  if (line.rfind("# file: ", 0) == 0) {
    s.file = line.substr(8);
    return;
  }
  s.head.push_back(line);
  s.identity += line + "\n";
  read_version(line, s);
  if (line.rfind("# campaign ", 0) == 0) {
    s.campaign_line = line;
    const auto colon = line.find(": ");
    if (colon == std::string::npos) throw UsageError("merge: " + s.path + ": a bad campaign line");
    s.flights = std::strtoll(line.c_str() + colon + 2, nullptr, 10);
    const std::size_t grid = line.find(" flights, ");
    if (grid != std::string::npos) s.points = std::strtoll(line.c_str() + grid + 10, nullptr, 10);
  }
  if (line.rfind("# [", 0) == 0) in_campaign_table = line == "# [campaign]";
  if (in_campaign_table && line.rfind("# sweep = ", 0) == 0) ++s.swept;
  if (in_campaign_table && line.rfind("# uncertain = ", 0) == 0) ++s.uncertain;
}

// The column line: the campaign's columns, the same as the first shard's. Throws UsageError.
void read_columns(const std::string& line, std::int64_t line_number, ShardHeader& s, const std::string& first_path,
                  const std::string& first_columns, std::vector<std::string>& names) {
  s.columns = line;
  if (line.rfind("flight,point", 0) != 0)
    throw UsageError("merge: " + s.path + " is not a campaign shard (no flight column)");
  if (!first_columns.empty() && line != first_columns) {
    throw UsageError("merge: " + s.path + ":" + std::to_string(line_number) + ": its columns are not those of " +
                     first_path + ": a shard of another campaign or version (this shard: " + s.version +
                     "; this merge: quadsmc " QUADSMC_VERSION_STRING ")");
  }
  names = split_fields(line);
  if (names.size() < 8) throw UsageError("merge: " + s.path + " is not a campaign shard (too few columns)");
  if (s.end <= s.begin || s.points < 1)
    throw UsageError("merge: " + s.path + " is not a campaign shard (no shard or campaign line)");
  if (names.size() != s.columns_schema().count()) {
    throw UsageError("merge: " + s.path + ":" + std::to_string(line_number) + ": " + std::to_string(names.size() - 8) +
                     " value columns, but its campaign has " + std::to_string(s.swept) + " sweeps and " +
                     std::to_string(s.uncertain) + " uncertain parameters");
  }
}

// A row bad_row_field() accepted (every number finite, in quad_sim's form), read by the schema.
// Sets `flight`.
MergedRow parse_row(const std::string& line, const std::vector<std::string>& f, const CampaignColumns& col,
                    std::int64_t& flight) {
  const auto value = [&](std::size_t i) { return parse_number(f[i]); };
  MergedRow r;
  flight = std::strtoll(f[col.flight].c_str(), nullptr, 10);
  r.point = std::strtoll(f[col.point].c_str(), nullptr, 10);
  for (std::size_t i = col.first_value; i < col.rms_position(); ++i) r.values.push_back(value(i));
  r.rms = value(col.rms_position());
  r.tilt = value(col.max_tilt());
  outcome_named(f[col.outcome()], r.outcome);
  r.text = line + "\n";
  return r;
}

// Where each flight's row came from: -1 for none yet.
struct Owners {
  std::vector<std::int32_t> shard;
  std::int64_t read = 0;
};

// Reads one shard: its header, and its rows into `rows` (by flight). Throws UsageError.
ShardHeader read_shard(const std::string& path, int shard_number, const std::vector<std::string>& paths,
                       const std::string& first_columns, std::vector<MergedRow>& rows, Owners& owners) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("merge: cannot read " + path + ": " + std::strerror(errno));
  ShardHeader s;
  s.path = path;
  bool complete = false, in_campaign_table = false;
  std::int64_t rows_read = 0, rows_declared = -1, line_number = 0;
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (complete) throw UsageError("merge: " + path + ": lines after '# complete': not a campaign shard");
    if (line.rfind("# complete: ", 0) == 0) {
      complete = true;
      rows_declared = std::strtoll(line.c_str() + 12, nullptr, 10);
    } else if (!line.empty() && line[0] == '#') {
      read_header_line(line, s, in_campaign_table);
    } else if (s.columns.empty()) {
      read_columns(line, line_number, s, paths[0], first_columns, names);
    } else {
      const std::vector<std::string> fields = split_fields(line);
      if (const std::string bad = bad_row_field(fields, names, s); !bad.empty()) {
        throw UsageError("merge: " + path + ":" + std::to_string(line_number) + ": field " + bad + " of " + echo(line) +
                         " is not what quad_sim campaign writes for this shard");
      }
      std::int64_t flight = -1;
      MergedRow r = parse_row(line, fields, s.columns_schema(), flight);
      if (flight < 0 || flight >= std::int64_t(rows.size())) {
        throw UsageError("merge: " + path + ": flight " + std::to_string(flight) + " is not in the campaign (0 to " +
                         std::to_string(rows.size() - 1) + ")");
      }
      std::int32_t& owner = owners.shard[std::size_t(flight)];
      if (owner >= 0) {
        throw UsageError("merge: flight " + std::to_string(flight) + " appears twice: in " + paths[std::size_t(owner)] +
                         " and in " + path + " (a shard given twice?)");
      }
      owner = shard_number;
      rows[std::size_t(flight)] = std::move(r);
      ++rows_read;
      ++owners.read;
    }
  }
  if (!complete) {
    throw UsageError("merge: " + path +
                     " is incomplete (a shard still running, or killed: 'quad_sim campaign FILE --shard I/K "
                     "--resume' completes it)");
  }
  if (rows_declared != rows_read) {
    throw UsageError("merge: " + path + ": " + std::to_string(rows_read) + " rows, its last line says " +
                     std::to_string(rows_declared));
  }
  return s;
}

// "12 of 100 flights missing: 3, 7 to 17 (a shard not given?)" when `missing` is not 0.
void refuse_gaps(const std::vector<std::pair<std::int64_t, std::int64_t>>& gaps, std::int64_t flights) {
  std::int64_t missing = 0;
  std::string list;
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    const auto [from, to] = gaps[i];
    missing += to - from;
    if (i < 5)
      list += (list.empty() ? "" : ", ") +
              (to - from == 1 ? std::to_string(from) : std::to_string(from) + " to " + std::to_string(to - 1));
  }
  if (missing == 0) return;
  throw UsageError("merge: " + std::to_string(missing) + " of " + std::to_string(flights) +
                   " flights missing: " + list + (gaps.size() >= 5 ? ", ..." : "") + " (a shard not given?)");
}

// The campaign's flight count from the first shard's header, and the shards' declared ranges
// covering it: a gap is refused before the campaign's rows are allocated.
std::int64_t declared_flights(const std::vector<std::string>& paths) {
  std::ifstream first(paths[0]);
  if (!first) throw UsageError("merge: cannot read " + paths[0] + ": " + std::strerror(errno));
  std::int64_t flights = -1;
  for (std::string line; std::getline(first, line) && !line.empty() && line[0] == '#';) {
    if (line.rfind("# campaign ", 0) == 0 && line.find(": ") != std::string::npos) {
      flights = std::strtoll(line.c_str() + line.find(": ") + 2, nullptr, 10);
    }
  }
  if (flights < 1 || flights > 1000000000000LL) {
    throw UsageError("merge: " + paths[0] + " is not a campaign shard (no campaign line of 1 to 1e12 flights)");
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> ranges;
  for (const std::string& path : paths) {
    std::ifstream shard(path);
    if (!shard) throw UsageError("merge: cannot read " + path + ": " + std::strerror(errno));
    std::int64_t b = -1, e = -1;
    for (std::string l; std::getline(shard, l) && !l.empty() && l[0] == '#';) {
      if (l.rfind("# shard ", 0) == 0) read_shard_line(l, path, b, e);
    }
    if (b < 0 || e <= b || e > flights) {
      throw UsageError("merge: " + path + " is not a shard of this campaign's " + std::to_string(flights) +
                       " flights (its shard line)");
    }
    ranges.emplace_back(b, e);
  }
  std::sort(ranges.begin(), ranges.end());
  std::vector<std::pair<std::int64_t, std::int64_t>> gaps;
  std::int64_t covered_to = 0;
  for (const auto& [b, e] : ranges) {
    if (b > covered_to) gaps.emplace_back(covered_to, b);
    covered_to = std::max(covered_to, e);
  }
  if (covered_to < flights) gaps.emplace_back(covered_to, flights);
  refuse_gaps(gaps, flights);
  return flights;
}

}  // namespace

MergedCampaign read_shards(const std::vector<std::string>& paths) {
  const auto start = std::chrono::steady_clock::now();
  MergedCampaign m;
  const std::int64_t flights = declared_flights(paths);
  m.rows.resize(std::size_t(flights));
  Owners owners;
  owners.shard.assign(std::size_t(flights), -1);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    m.shards.push_back(read_shard(paths[i], int(i), paths, i == 0 ? "" : m.shards[0].columns, m.rows, owners));
    const ShardHeader &shard = m.shards.back(), &first = m.shards.front();
    if (shard.identity != first.identity) {
      throw UsageError("merge: " + paths[i] + " is a shard of another campaign (" + shard.campaign_line.substr(2) +
                       ", written by " + shard.version + ") than " + paths[0] + " (" + first.campaign_line.substr(2) +
                       ", written by " + first.version + ")");
    }
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> gaps;  // every flight once
  for (std::int64_t j = 0; j < flights;) {
    std::int64_t k = j;
    while (k < flights && owners.shard[std::size_t(k)] < 0) ++k;
    if (k > j) gaps.emplace_back(j, k);
    j = k + 1;
  }
  refuse_gaps(gaps, flights);
  const ShardHeader& first = m.shards.front();
  const std::vector<std::string> names = split_fields(first.columns);
  const CampaignColumns col = first.columns_schema();
  m.value_names.assign(names.begin() + std::ptrdiff_t(col.first_value),
                       names.begin() + std::ptrdiff_t(col.rms_position()));
  m.swept = first.swept;
  m.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return m;
}

void write_merged(const MergedCampaign& m, const std::string& path) {
  OutputFile out;
  out.open(path, "--out");
  std::string text;
  for (const std::string& l : m.shards.front().head) text += l + "\n";
  text += m.shards.front().columns + "\n";
  out.write(text);
  for (const MergedRow& r : m.rows) out.write(r.text);
  out.write("# complete: " + std::to_string(m.rows.size()) + " rows\n");
  out.commit(out.target());
}

namespace {

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_number(std::round(v * 1e9) / 1e9);
}

// One grid point's flights: its swept values, the errors (a lost flight as +inf) and the counts.
struct PointStatistics {
  std::vector<double> values, rms, tilt;  // rms and tilt ascending
  std::int64_t flights = 0, failures = 0, lost = 0;
};

std::vector<PointStatistics> point_statistics(const MergedCampaign& m) {
  std::int64_t points = 0;
  for (const MergedRow& r : m.rows) points = std::max(points, r.point + 1);
  std::vector<PointStatistics> stats(static_cast<std::size_t>(points));
  const double inf = std::numeric_limits<double>::infinity();
  for (const MergedRow& r : m.rows) {
    PointStatistics& p = stats[std::size_t(r.point)];
    if (p.flights == 0) p.values.assign(r.values.begin(), r.values.begin() + std::ptrdiff_t(m.swept));
    ++p.flights;
    p.failures += r.failed();
    p.lost += r.lost();
    p.rms.push_back(r.lost() ? inf : r.rms);
    p.tilt.push_back(r.lost() ? inf : r.tilt);
  }
  for (PointStatistics& p : stats) {
    std::sort(p.rms.begin(), p.rms.end());
    std::sort(p.tilt.begin(), p.tilt.end());
  }
  return stats;
}

std::string points_table(const MergedCampaign& m, const std::vector<PointStatistics>& stats) {
  std::ostringstream table;
  table << "point";
  for (std::size_t v = 0; v < m.swept; ++v) table << "," << m.value_names[v];
  table
      << ",flights,failures,failure_rate,wilson_low,wilson_high,lost,rms_p50,rms_p90,rms_p99,rms_max,tilt_p50,tilt_p90,tilt_p99,tilt_max\n";
  for (std::size_t p = 0; p < stats.size(); ++p) {
    const PointStatistics& s = stats[p];
    const auto [low, high] = wilson_interval(s.failures, s.flights);
    table << p;
    for (const double v : s.values) table << "," << num(v);
    table << "," << s.flights << "," << s.failures << "," << num(double(s.failures) / double(s.flights)) << ","
          << num(low) << "," << num(high) << "," << s.lost;
    for (const double q : {50.0, 90.0, 99.0, 100.0}) table << "," << num(percentile(s.rms, q));
    for (const double q : {50.0, 90.0, 99.0, 100.0}) table << "," << num(percentile(s.tilt, q));
    table << "\n";
  }
  return table.str();
}

std::string points_summary(const MergedCampaign& m, const std::vector<PointStatistics>& stats) {
  std::int64_t failures = 0;
  for (const PointStatistics& s : stats) failures += s.failures;
  std::ostringstream summary;  // what the shards say only: the same shards give the same bytes
  summary << "quad_sim merge: " << m.rows.size() << " flights of " << m.shards.front().campaign_line.substr(2)
          << ", from " << m.shards.size() << " shard" << (m.shards.size() == 1 ? "" : "s") << "\n";
  summary << "  failed the criteria: " << failures << " ("
          << num(std::round(1e4 * double(failures) / double(m.rows.size())) / 100) << " %)\n";
  summary << "  per grid point: failure rate [95 % Wilson interval], RMS position error p50 / p90 / p99 / max (m)\n";
  for (const PointStatistics& s : stats) {
    const auto [low, high] = wilson_interval(s.failures, s.flights);
    summary << "   ";
    for (std::size_t v = 0; v < m.swept; ++v) summary << " " << m.value_names[v] << "=" << num(s.values[v]);
    char line[256];
    std::snprintf(line, sizeof line, "  %5.1f %% [%5.1f, %5.1f]  %.4g / %.4g / %.4g / %.4g\n",
                  100.0 * double(s.failures) / double(s.flights), 100 * low, 100 * high, percentile(s.rms, 50),
                  percentile(s.rms, 90), percentile(s.rms, 99), percentile(s.rms, 100));
    summary << line;
  }
  return summary.str();
}

// The ten worst flights (lost first, then by RMS error) with the command that replays each:
// their table, and their lines of the summary.
std::pair<std::string, std::string> worst_flights(const MergedCampaign& m) {
  std::vector<std::int64_t> order(m.rows.size());
  std::iota(order.begin(), order.end(), 0);
  const auto worse = [&](std::int64_t x, std::int64_t y) {
    const MergedRow &a = m.rows[std::size_t(x)], &b = m.rows[std::size_t(y)];
    if (a.lost() != b.lost()) return a.lost();
    if (a.rms < b.rms || a.rms > b.rms) return a.rms > b.rms;
    return x < y;
  };
  const std::size_t shown = std::min<std::size_t>(10, m.rows.size());
  std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(shown), order.end(), worse);
  const std::string file = m.shards.front().file.empty() ? "CAMPAIGN.toml" : m.shards.front().file;
  std::ostringstream worst, summary;
  worst << "flight,point";
  for (const std::string& n : m.value_names) worst << "," << n;
  worst << ",rms_position,max_tilt,outcome,replay\n";
  summary << "  worst flights (replay one alone with its command):\n";
  for (std::size_t i = 0; i < shown; ++i) {
    const std::int64_t j = order[i];
    const MergedRow& r = m.rows[std::size_t(j)];
    const std::string replay =
        "quad_sim campaign " + file + " --flight " + std::to_string(j) + " --out flight_" + std::to_string(j) + ".csv";
    worst << j << "," << r.point;
    for (const double v : r.values) worst << "," << num(v);
    worst << "," << num(r.rms) << "," << num(r.tilt) << "," << outcome_name(r.outcome) << "," << replay << "\n";
    summary << "    flight " << j << ": " << outcome_name(r.outcome) << ", RMS " << num(r.rms) << " m: " << replay
            << "\n";
  }
  return {worst.str(), summary.str()};
}

// The uncertain parameter the error follows most: Spearman's rank correlation over every flight,
// a lost one (diverged, tracking lost) ranking above every flown error.
void most_influential(const MergedCampaign& m, MergeReport& r) {
  std::vector<double> rms_all;
  for (const MergedRow& row : m.rows) rms_all.push_back(row.lost() ? std::numeric_limits<double>::infinity() : row.rms);
  r.influential = m.value_names.size();
  r.rho = 0;
  for (std::size_t v = m.swept; v < m.value_names.size(); ++v) {
    std::vector<double> values;
    for (const MergedRow& row : m.rows) values.push_back(row.values[v]);
    const double rho = spearman(values, rms_all);
    if (std::fabs(rho) > std::fabs(r.rho)) {
      r.rho = rho;
      r.influential = v;
    }
  }
}

void write_file(const std::string& path, const std::string& text) { write_whole_file(path, text, "--report"); }

// The CDF of the RMS error over the flown flights (a lost one keeps the curve below 1); its
// figure needs an error above 0 for the logarithmic axis. Returns whether it was drawn.
bool write_cdf(const MergedCampaign& m, const std::string& dir) {
  std::vector<double> sorted;
  for (const MergedRow& r : m.rows) {
    if (!r.lost()) sorted.push_back(r.rms);
  }
  std::sort(sorted.begin(), sorted.end());
  std::ostringstream cdf;
  cdf << "rms_position,fraction\n";
  const std::size_t step = std::max<std::size_t>(1, sorted.size() / 2000);
  for (std::size_t i = 0; i < sorted.size(); i += step)
    cdf << num(sorted[i]) << "," << num(double(i + 1) / double(m.rows.size())) << "\n";
  if (!sorted.empty()) cdf << num(sorted.back()) << "," << num(double(sorted.size()) / double(m.rows.size())) << "\n";
  write_file(dir + "/cdf.csv", cdf.str());
  if (sorted.empty() || !(sorted.back() > 0)) {
    std::fprintf(stderr,
                 "  no flight has an RMS error above 0 (do the flights end before settle_time?): no cdf_rms.png\n");
    return false;
  }
  run_plot_script("campaign_cdf.gp", {{"csv", dir + "/cdf.csv"}, {"png", dir + "/cdf_rms.png"}});
  return true;
}

void write_influence(const MergedCampaign& m, const MergeReport& r, const std::string& dir) {
  std::ostringstream scatter;
  scatter << m.value_names[r.influential] << ",rms_position\n";
  const std::size_t every = std::max<std::size_t>(1, m.rows.size() / 5000);
  for (std::size_t j = 0; j < m.rows.size(); j += every) {  // lost flights drawn at the top of the axis
    scatter << num(m.rows[j].values[r.influential]) << "," << (m.rows[j].lost() ? "lost" : num(m.rows[j].rms)) << "\n";
  }
  write_file(dir + "/influence.csv", scatter.str());
  run_plot_script("campaign_influence.gp", {{"csv", dir + "/influence.csv"},
                                            {"png", dir + "/error_vs_parameter.png"},
                                            {"parameter", m.value_names[r.influential]},
                                            {"rho", num(std::round(r.rho * 1000) / 1000)}});
}

// Two sweeps: a cell per grid point, at the ranks of its two swept values, so that the cells fill
// the grid whatever the spacing of the values; the ticks name the values.
void write_failure_map(const MergedCampaign& m, const std::vector<PointStatistics>& stats, const std::string& dir) {
  std::vector<double> xs, ys;
  for (const PointStatistics& s : stats) {
    xs.push_back(s.values[0]);
    ys.push_back(s.values[1]);
  }
  const auto distinct = [](std::vector<double>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  distinct(xs);
  distinct(ys);
  const auto rank = [](const std::vector<double>& v, double x) {
    return std::lower_bound(v.begin(), v.end(), x) - v.begin();
  };
  std::ostringstream map;
  map << "x_cell,y_cell," << m.value_names[0] << "," << m.value_names[1] << ",failure_rate\n";
  for (const PointStatistics& s : stats) {
    map << rank(xs, s.values[0]) << "," << rank(ys, s.values[1]) << "," << num(s.values[0]) << "," << num(s.values[1])
        << "," << num(double(s.failures) / double(s.flights)) << "\n";
  }
  write_file(dir + "/heatmap.csv", map.str());
  run_plot_script("campaign_heatmap.gp", {{"csv", dir + "/heatmap.csv"},
                                          {"png", dir + "/failure_map.png"},
                                          {"xname", m.value_names[0]},
                                          {"yname", m.value_names[1]},
                                          {"xcells", std::to_string(xs.size())},
                                          {"ycells", std::to_string(ys.size())}});
}

}  // namespace

MergeReport merge_report(const MergedCampaign& m) {
  MergeReport r;
  const std::vector<PointStatistics> stats = point_statistics(m);
  r.points_csv = points_table(m, stats);
  const auto [worst_csv, worst_lines] = worst_flights(m);
  r.worst_csv = worst_csv;
  most_influential(m, r);
  r.summary = points_summary(m, stats) + worst_lines;
  if (r.influential < m.value_names.size()) {
    r.summary += "  most influential uncertain parameter: " + m.value_names[r.influential] + " (Spearman rho " +
                 num(std::round(r.rho * 1000) / 1000) + " with the RMS error)\n";
  }
  return r;
}

std::vector<std::string> write_report(const MergedCampaign& m, const MergeReport& r, const std::string& dir) {
  make_plot_directory(dir, "--report");
  write_file(dir + "/points.csv", r.points_csv);
  write_file(dir + "/worst.csv", r.worst_csv);
  write_file(dir + "/summary.txt", r.summary);
  std::vector<std::string> figures;
  if (write_cdf(m, dir)) figures.push_back(dir + "/cdf_rms.png");
  if (r.influential < m.value_names.size()) {
    write_influence(m, r, dir);
    figures.push_back(dir + "/error_vs_parameter.png");
  }
  if (m.swept == 2) {
    write_failure_map(m, point_statistics(m), dir);
    figures.push_back(dir + "/failure_map.png");
  }
  return figures;
}

}  // namespace quadsmc::sim
