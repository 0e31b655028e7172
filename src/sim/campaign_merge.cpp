// quad_sim merge: a campaign's shards checked for completeness, combined in flight order (the
// bytes of a single run) and reported: failure rates with Wilson intervals, percentiles, the worst
// flights with the command that replays each alone, and figures.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>

#include <sys/stat.h>

#include "campaign.hpp"
#include "option_table.hpp"
#include "output_file.hpp"
#include "plot.hpp"

namespace quadsmc::sim {

namespace {

constexpr int kExitDone = 0, kExitError = 1, kExitUsage = 2;

struct Row {
  std::int64_t point = 0;
  std::vector<double> values;  // swept, then uncertain
  double rms = 0, tilt = 0;
  std::string outcome;
  std::string text;            // the row as written, newline included
  bool failed() const { return outcome != "ok"; }
  bool lost() const { return outcome == "diverged" || outcome == "tracking_lost" || outcome == "refused"; }
};

struct Shard {
  std::string path, identity, campaign_line, file;  // identity: the header up to the shard line
  std::string version = "an unknown version";       // "quadsmc X.Y.Z", from the first header line
  std::vector<std::string> head;                    // the campaign's header lines
  std::string columns;
  std::int64_t begin = 0, end = 0, flights = 0;
};

double number(const char* begin, const char* end) {
  double v = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (ec != std::errc() || ptr != end) {
    const std::string t(begin, end);
    if (t == "inf") return std::numeric_limits<double>::infinity();
    if (t == "-inf") return -std::numeric_limits<double>::infinity();
    if (t == "nan") return std::numeric_limits<double>::quiet_NaN();
    throw std::invalid_argument(t);
  }
  return v;
}

// The first field of a shard's row that quad_sim campaign could not have written, or "": the
// flight inside the shard's range, the grid point inside the grid, every number finite and in
// quad_sim's own form, the outcome one of the criteria's.
std::string bad_row_field(const std::string& line, const std::vector<std::string>& names, const Shard& s,
                          std::int64_t points) {
  const std::vector<std::string> f = split_fields(line);
  const std::size_t n = names.size();
  if (f.size() != n) return "the number of fields (" + std::to_string(f.size()) + ", expected " + std::to_string(n) + ")";
  const auto whole = [](const std::string& t, std::int64_t low, std::int64_t high) {
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && ptr == t.data() + t.size() && std::to_string(v) == t && v >= low && v <= high;
  };
  if (!whole(f[0], s.begin, s.end - 1)) return names[0];
  if (!whole(f[1], 0, points - 1)) return names[1];
  double value = 0;
  for (std::size_t i = 2; i + 6 < n; ++i) {
    if (!written_number(f[i], -1e300, 1e300, value)) return names[i];
  }
  for (std::size_t i = n - 6; i < n - 2; ++i) {
    if (!written_number(f[i], 0.0, 1e300, value)) return names[i];
  }
  if (!whole(f[n - 2], 0, std::numeric_limits<std::int64_t>::max())) return names[n - 2];
  for (const char* known : {"ok", "rms", "tilt", "saturation", "tracking_lost", "diverged", "refused"}) {
    if (f[n - 1] == known) return "";
  }
  return names[n - 1];
}

// Reads one shard: its header, and its rows into `rows` (by flight). Throws UsageError.
Shard read_shard(const std::string& path, std::vector<Row>& rows, std::vector<std::int32_t>& owner, int shard_number,
                 const std::vector<std::string>& paths, std::int64_t& read, const std::string& first_columns) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("merge: cannot read " + path + ": " + std::strerror(errno));
  Shard s;
  s.path = path;
  std::string line, identity;
  bool complete = false;
  std::int64_t rows_read = 0, rows_declared = -1;
  std::size_t fields = 0;
  std::vector<std::string> names;
  std::int64_t points = 0, line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (complete) throw UsageError("merge: " + path + ": lines after '# complete': not a campaign shard");
    if (line.rfind("# complete: ", 0) == 0) {
      complete = true;
      rows_declared = std::strtoll(line.c_str() + 12, nullptr, 10);
      continue;
    }
    if (!line.empty() && line[0] == '#') {
      if (line.rfind("# shard ", 0) == 0) {
        long long shard = 0, shards = 0, b = 0, e = 0;
        if (std::sscanf(line.c_str(), "# shard %lld/%lld: flights %lld to %lld", &shard, &shards, &b, &e) != 4) {
          throw UsageError("merge: " + path + ": a bad shard line: " + echo(line));
        }
        s.begin = b;
        s.end = e + 1;
      } else if (line.rfind("# file: ", 0) == 0) {
        s.file = line.substr(8);
      } else {
        s.head.push_back(line);
        identity += line + "\n";
        const std::string writer = "(quadsmc ";
        if (const auto at = line.find(writer); line.rfind("# quad_sim ", 0) == 0 && at != std::string::npos) {
          // "quadsmc X.Y.Z" up to the ')'; untrusted: kept only when made of a version's characters
          const auto close = line.find(')', at);
          const std::string named = close == std::string::npos ? "" : line.substr(at + 1, close - at - 1);
          const bool plain = named.size() > 8 && named.size() <= 40 &&
                             std::all_of(named.begin() + 8, named.end(), [](char c) {
                               return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
                             });
          if (plain) s.version = named;
        }
        if (line.rfind("# campaign ", 0) == 0) {
          s.campaign_line = line;
          long long flights = 0;
          const auto colon = line.find(": ");
          if (colon == std::string::npos) throw UsageError("merge: " + path + ": a bad campaign line");
          flights = std::strtoll(line.c_str() + colon + 2, nullptr, 10);
          s.flights = flights;
          const std::size_t grid = line.find(" flights, ");
          if (grid != std::string::npos) points = std::strtoll(line.c_str() + grid + 10, nullptr, 10);
        }
      }
      continue;
    }
    if (s.columns.empty()) {
      s.columns = line;
      fields = std::size_t(std::count(line.begin(), line.end(), ',')) + 1;
      if (line.rfind("flight,point", 0) != 0) throw UsageError("merge: " + path + " is not a campaign shard (no flight column)");
      if (!first_columns.empty() && line != first_columns) {
        throw UsageError("merge: " + path + ":" + std::to_string(line_number) + ": its columns are not those of " +
                         paths[0] + ": a shard of another campaign or version (this shard: " + s.version +
                         "; this merge: quadsmc " QUADSMC_VERSION_STRING ")");
      }
      names = split_fields(line);
      if (names.size() < 8) throw UsageError("merge: " + path + " is not a campaign shard (too few columns)");
      if (s.end <= s.begin || points < 1) throw UsageError("merge: " + path + " is not a campaign shard (no shard or campaign line)");
      continue;
    }
    if (const std::string bad = bad_row_field(line, names, s, points); !bad.empty()) {
      throw UsageError("merge: " + path + ":" + std::to_string(line_number) + ": field " + bad + " of " + echo(line) +
                       " is not what quad_sim campaign writes for this shard");
    }
    // flight,point,values...,rms_position,max_position,max_tilt,saturation_time,steps,outcome
    std::vector<const char*> cuts;
    cuts.reserve(fields + 1);
    cuts.push_back(line.data() - 1);
    for (const char* p = line.data(); p != line.data() + line.size(); ++p) {
      if (*p == ',') cuts.push_back(p);
    }
    cuts.push_back(line.data() + line.size());
    if (cuts.size() != fields + 1) throw UsageError("merge: " + path + ": a row of " + std::to_string(cuts.size() - 1) + " fields, expected " + std::to_string(fields));
    const auto cell = [&](std::size_t i) { return std::make_pair(cuts[i] + 1, cuts[i + 1]); };
    Row r;
    std::int64_t flight = -1;
    try {
      auto [b0, e0] = cell(0);
      if (std::from_chars(b0, e0, flight).ptr != e0) throw std::invalid_argument("flight");
      auto [b1, e1] = cell(1);
      if (std::from_chars(b1, e1, r.point).ptr != e1) throw std::invalid_argument("point");
      for (std::size_t i = 2; i + 6 < fields; ++i) {
        auto [b, e] = cell(i);
        r.values.push_back(number(b, e));
      }
      auto [br, er] = cell(fields - 6);
      r.rms = number(br, er);
      auto [bt, et] = cell(fields - 4);
      r.tilt = number(bt, et);
      auto [bo, eo] = cell(fields - 1);
      r.outcome.assign(bo, eo);
    } catch (const std::invalid_argument&) {
      throw UsageError("merge: " + path + ": row " + std::to_string(rows_read) + " is not a campaign row");
    }
    if (flight < 0 || flight >= std::int64_t(rows.size())) {
      throw UsageError("merge: " + path + ": flight " + std::to_string(flight) + " is not in the campaign (0 to " +
                       std::to_string(rows.size() - 1) + ")");
    }
    if (owner[std::size_t(flight)] >= 0) {
      throw UsageError("merge: flight " + std::to_string(flight) + " appears twice: in " +
                       paths[std::size_t(owner[std::size_t(flight)])] + " and in " + path + " (a shard given twice?)");
    }
    owner[std::size_t(flight)] = shard_number;
    r.text = line + "\n";
    rows[std::size_t(flight)] = std::move(r);
    ++rows_read;
    ++read;
  }
  if (!complete) {
    throw UsageError("merge: " + path + " is incomplete (a shard still running, or killed: 'quad_sim campaign FILE --shard I/K "
                     "--resume' completes it)");
  }
  if (rows_declared != rows_read) throw UsageError("merge: " + path + ": " + std::to_string(rows_read) + " rows, its last line says " + std::to_string(rows_declared));
  s.identity = identity;
  return s;
}

// nearest-rank percentile of sorted values
double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t rank = std::size_t(std::ceil(p / 100.0 * double(sorted.size())));
  return sorted[std::min(sorted.size(), std::max<std::size_t>(rank, 1)) - 1];
}

// Wilson score interval of k failures in n, 95 %
std::pair<double, double> wilson(std::int64_t k, std::int64_t n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, p = double(k) / double(n), nn = double(n);
  const double denominator = 1 + z * z / nn;
  const double centre = (p + z * z / (2 * nn)) / denominator;
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / denominator;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && !(v[order[j + 1]] > v[order[i]])) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * double(i + j);  // ties share their mean rank
    i = j + 1;
  }
  return r;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  if (a.size() < 3) return 0;
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0;
}

std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return format_number(std::round(v * 1e9) / 1e9);
}

struct MergeArgs {
  std::string out, report;
  std::vector<std::string> shards;
};

void write_file(const std::string& path, const std::string& text) {
  OutputFile f;
  f.open(path, "--report");
  if (std::fwrite(text.data(), 1, text.size(), f.file()) != text.size()) throw OutputError(path + ": write failed");
  f.commit(f.target());
}

}  // namespace

int merge_main(const std::vector<std::string>& args) {
  try {
    MergeArgs a;
    for (std::size_t i = 0; i < args.size(); ++i) {
      if (args[i] == "--out" || args[i] == "--report") {
        if (i + 1 >= args.size() || args[i + 1].empty()) throw UsageError(args[i] + ": missing value");
        std::string& target = args[i] == "--out" ? a.out : a.report;
        target = args[i + 1];
        ++i;
      } else if (args[i].rfind("--", 0) == 0) {
        throw UsageError(args[i] + ": unknown option of quad_sim merge (--out MERGED.csv, --report DIR)");
      } else {
        a.shards.push_back(args[i]);
      }
    }
    if (a.shards.empty()) throw UsageError("expected the shard files (quad_sim merge [--out F] [--report DIR] SHARD...)");
    // the merged file is a new one: never one of the shards it is made of
    struct stat out_stat {};
    if (!a.out.empty() && ::stat(a.out.c_str(), &out_stat) == 0) {
      for (const std::string& shard : a.shards) {
        struct stat shard_stat {};
        if (::stat(shard.c_str(), &shard_stat) == 0 && shard_stat.st_dev == out_stat.st_dev &&
            shard_stat.st_ino == out_stat.st_ino) {
          throw UsageError("--out: " + a.out + " is the shard " + shard + ": the merge writes a new file and never "
                           "replaces its inputs");
        }
      }
    }
    const auto start = std::chrono::steady_clock::now();
    // the first shard says how many flights the campaign has
    std::vector<Row> rows;
    std::vector<std::int32_t> owner;
    std::vector<Shard> shards;
    std::int64_t read = 0;
    for (std::size_t i = 0; i < a.shards.size(); ++i) {
      if (i == 0) {  // a first pass over its header for the flight count
        std::ifstream in(a.shards[0]);
        if (!in) throw UsageError("merge: cannot read " + a.shards[0] + ": " + std::strerror(errno));
        std::string line;
        std::int64_t flights = -1;
        while (std::getline(in, line) && !line.empty() && line[0] == '#') {
          if (line.rfind("# campaign ", 0) == 0 && line.find(": ") != std::string::npos) {
            flights = std::strtoll(line.c_str() + line.find(": ") + 2, nullptr, 10);
          }
        }
        if (flights < 1 || flights > 1000000000000LL) {
          throw UsageError("merge: " + a.shards[0] + " is not a campaign shard (no campaign line of 1 to 1e12 flights)");
        }
        // the flights the shards say they hold, from their headers: a gap is refused before the
        // campaign's rows are allocated
        std::vector<std::pair<std::int64_t, std::int64_t>> ranges;
        for (const std::string& path : a.shards) {
          std::ifstream shard(path);
          if (!shard) throw UsageError("merge: cannot read " + path + ": " + std::strerror(errno));
          std::string l;
          long long b = -1, e = -2, k = 0, n = 0;
          while (std::getline(shard, l) && !l.empty() && l[0] == '#') {
            if (l.rfind("# shard ", 0) == 0 && std::sscanf(l.c_str(), "# shard %lld/%lld: flights %lld to %lld", &k, &n, &b, &e) != 4) {
              throw UsageError("merge: " + path + ": a bad shard line: " + echo(l));
            }
          }
          if (b < 0 || e < b || e >= flights) {
            throw UsageError("merge: " + path + " is not a shard of this campaign's " + std::to_string(flights) + " flights (its shard line)");
          }
          ranges.emplace_back(b, e + 1);
        }
        std::sort(ranges.begin(), ranges.end());
        std::int64_t covered_to = 0, missing = 0;
        std::vector<std::string> gaps;
        const auto gap = [&](std::int64_t from, std::int64_t to) {
          missing += to - from;
          if (gaps.size() < 5) gaps.push_back(to - from == 1 ? std::to_string(from) : std::to_string(from) + " to " + std::to_string(to - 1));
        };
        for (const auto& [b, e] : ranges) {
          if (b > covered_to) gap(covered_to, b);
          covered_to = std::max(covered_to, e);
        }
        if (covered_to < flights) gap(covered_to, flights);
        if (missing > 0) {
          std::string list;
          for (const std::string& g : gaps) list += (list.empty() ? "" : ", ") + g;
          throw UsageError("merge: " + std::to_string(missing) + " of " + std::to_string(flights) + " flights missing: " + list +
                           (gaps.size() == 5 ? ", ..." : "") + " (a shard not given?)");
        }
        rows.resize(std::size_t(flights));
        owner.assign(std::size_t(flights), -1);
      }
      shards.push_back(read_shard(a.shards[i], rows, owner, int(i), a.shards, read, i == 0 ? "" : shards[0].columns));
      if (shards.back().identity != shards.front().identity) {
        throw UsageError("merge: " + a.shards[i] + " is a shard of another campaign (" + shards.back().campaign_line.substr(2) +
                         ", written by " + shards.back().version + ") than " + a.shards[0] + " (" +
                         shards.front().campaign_line.substr(2) + ", written by " + shards.front().version + ")");
      }
    }
    // completeness: every flight once
    std::vector<std::string> gaps;
    std::int64_t missing = 0;
    for (std::int64_t j = 0; j < std::int64_t(rows.size());) {
      if (owner[std::size_t(j)] >= 0) {
        ++j;
        continue;
      }
      std::int64_t k = j;
      while (k < std::int64_t(rows.size()) && owner[std::size_t(k)] < 0) ++k;
      missing += k - j;
      if (gaps.size() < 5) gaps.push_back(k - j == 1 ? std::to_string(j) : std::to_string(j) + " to " + std::to_string(k - 1));
      j = k;
    }
    if (missing > 0) {
      std::string list;
      for (const std::string& g : gaps) list += (list.empty() ? "" : ", ") + g;
      throw UsageError("merge: " + std::to_string(missing) + " of " + std::to_string(rows.size()) + " flights missing: " + list +
                       (gaps.size() == 5 ? ", ..." : "") + " (a shard not given?)");
    }
    const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Shard& first = shards.front();
    // the merged file: the campaign's header, the rows in flight order
    if (!a.out.empty()) {
      OutputFile out;
      out.open(a.out, "--out");
      remove_on_signal(out.written_path(), false);
      std::string text;
      for (const std::string& l : first.head) text += l + "\n";
      text += first.columns + "\n";
      std::fwrite(text.data(), 1, text.size(), out.file());
      for (const Row& r : rows) std::fwrite(r.text.data(), 1, r.text.size(), out.file());
      std::fprintf(out.file(), "# complete: %zu rows\n", rows.size());
      out.commit(out.target());
      forget_on_signal();
    }
    // the report
    std::vector<std::string> names;  // swept, then uncertain
    {
      std::string cell;
      std::istringstream cols(first.columns);
      while (std::getline(cols, cell, ',')) names.push_back(cell);
      names.erase(names.begin(), names.begin() + 2);
      names.resize(names.size() - 6);
    }
    std::int64_t points = 0;
    for (const Row& r : rows) points = std::max(points, r.point + 1);
    // how many of the values are swept: those constant within a point
    std::size_t swept = 0;
    for (std::size_t v = 0; v < names.size(); ++v) {
      bool constant = true;
      for (std::size_t j = 1; j < rows.size() && constant; ++j) {
        const double x = rows[j].values[v], y = rows[j - 1].values[v];
        if (rows[j].point == rows[j - 1].point && (x < y || x > y)) constant = false;
      }
      if (!constant) break;
      swept = v + 1;
    }
    struct Point {
      std::vector<double> values, rms, tilt;
      std::int64_t flights = 0, failures = 0, lost = 0;
    };
    std::vector<Point> stats(static_cast<std::size_t>(points));
    for (const Row& r : rows) {
      Point& p = stats[std::size_t(r.point)];
      if (p.flights == 0) p.values.assign(r.values.begin(), r.values.begin() + std::ptrdiff_t(swept));
      ++p.flights;
      p.failures += r.failed();
      p.lost += r.lost();
      const double inf = std::numeric_limits<double>::infinity();
      p.rms.push_back(r.lost() ? inf : r.rms);
      p.tilt.push_back(r.lost() ? inf : r.tilt);
    }
    std::ostringstream table, summary;
    table << "point";
    for (std::size_t v = 0; v < swept; ++v) table << "," << names[v];
    table << ",flights,failures,failure_rate,wilson_low,wilson_high,lost,rms_p50,rms_p90,rms_p99,rms_max,tilt_p50,tilt_p90,tilt_p99,tilt_max\n";
    std::int64_t failures = 0;
    for (std::size_t p = 0; p < stats.size(); ++p) {
      Point& s = stats[p];
      std::sort(s.rms.begin(), s.rms.end());
      std::sort(s.tilt.begin(), s.tilt.end());
      const auto [low, high] = wilson(s.failures, s.flights);
      failures += s.failures;
      table << p;
      for (const double v : s.values) table << "," << num(v);
      table << "," << s.flights << "," << s.failures << "," << num(double(s.failures) / double(s.flights)) << "," << num(low)
            << "," << num(high) << "," << s.lost;
      for (const double q : {50.0, 90.0, 99.0, 100.0}) table << "," << num(percentile(s.rms, q));
      for (const double q : {50.0, 90.0, 99.0, 100.0}) table << "," << num(percentile(s.tilt, q));
      table << "\n";
    }
    summary << "quad_sim merge: " << rows.size() << " flights of " << first.campaign_line.substr(2) << ", from "
            << shards.size() << " shard" << (shards.size() == 1 ? "" : "s") << "; read in " << num(read_seconds) << " s ("
            << num(std::round(double(read) / std::max(read_seconds, 1e-9))) << " flights/s)\n";
    summary << "  failed the criteria: " << failures << " (" << num(std::round(1e4 * double(failures) / double(rows.size())) / 100)
            << " %)\n";
    summary << "  per grid point: failure rate [95 % Wilson interval], RMS position error p50 / p90 / p99 / max (m)\n";
    for (std::size_t p = 0; p < stats.size(); ++p) {
      const Point& s = stats[p];
      const auto [low, high] = wilson(s.failures, s.flights);
      summary << "   ";
      for (std::size_t v = 0; v < swept; ++v) summary << " " << names[v] << "=" << num(s.values[v]);
      char line[256];
      std::snprintf(line, sizeof line, "  %5.1f %% [%5.1f, %5.1f]  %.4g / %.4g / %.4g / %.4g\n", 100.0 * double(s.failures) / double(s.flights),
                    100 * low, 100 * high, percentile(s.rms, 50), percentile(s.rms, 90), percentile(s.rms, 99), percentile(s.rms, 100));
      summary << line;
    }
    // worst flights: lost first, then by RMS
    std::vector<std::int64_t> order(rows.size());
    std::iota(order.begin(), order.end(), 0);
    const auto worse = [&](std::int64_t x, std::int64_t y) {
      const Row &a_ = rows[std::size_t(x)], &b_ = rows[std::size_t(y)];
      if (a_.lost() != b_.lost()) return a_.lost();
      if (a_.rms < b_.rms || a_.rms > b_.rms) return a_.rms > b_.rms;
      return x < y;
    };
    const std::size_t shown = std::min<std::size_t>(10, rows.size());
    std::partial_sort(order.begin(), order.begin() + std::ptrdiff_t(shown), order.end(), worse);
    const std::string file = first.file.empty() ? "CAMPAIGN.toml" : first.file;
    std::ostringstream worst;
    worst << "flight,point";
    for (const std::string& n : names) worst << "," << n;
    worst << ",rms_position,max_tilt,outcome,replay\n";
    summary << "  worst flights (replay one alone with its command):\n";
    for (std::size_t i = 0; i < shown; ++i) {
      const std::int64_t j = order[i];
      const Row& r = rows[std::size_t(j)];
      const std::string replay = "quad_sim campaign " + file + " --flight " + std::to_string(j) + " --out flight_" + std::to_string(j) + ".csv";
      worst << j << "," << r.point;
      for (const double v : r.values) worst << "," << num(v);
      worst << "," << num(r.rms) << "," << num(r.tilt) << "," << r.outcome << "," << replay << "\n";
      summary << "    flight " << j << ": " << r.outcome << ", RMS " << num(r.rms) << " m: " << replay << "\n";
    }
    // the uncertain parameter the error follows most: Spearman's rank correlation over every flight,
    // a lost one (diverged, tracking lost) ranking above every flown error
    std::size_t influential = names.size();
    double best_rho = 0;
    std::vector<double> rms_of_flown, rms_all;
    for (const Row& r : rows) {
      if (!r.lost()) rms_of_flown.push_back(r.rms);
      rms_all.push_back(r.lost() ? std::numeric_limits<double>::infinity() : r.rms);
    }
    const std::vector<double> rms_ranks = ranks(rms_all);
    for (std::size_t v = swept; v < names.size(); ++v) {
      std::vector<double> values;
      for (const Row& r : rows) values.push_back(r.values[v]);
      const double rho = correlation(ranks(values), rms_ranks);
      if (std::fabs(rho) > std::fabs(best_rho)) {
        best_rho = rho;
        influential = v;
      }
    }
    if (influential < names.size()) {
      summary << "  most influential uncertain parameter: " << names[influential] << " (Spearman rho " << num(std::round(best_rho * 1000) / 1000)
              << " with the RMS error)\n";
    }
    std::fputs(summary.str().c_str(), stdout);
    if (!a.report.empty()) {
      make_plot_directory(a.report, "--report");
      write_file(a.report + "/points.csv", table.str());
      write_file(a.report + "/worst.csv", worst.str());
      write_file(a.report + "/summary.txt", summary.str());
      // figure data: the CDF of the RMS error, error against the influential parameter, failure map
      std::vector<double> sorted = rms_of_flown;
      std::sort(sorted.begin(), sorted.end());
      std::ostringstream cdf;
      cdf << "rms_position,fraction\n";
      const std::size_t step = std::max<std::size_t>(1, sorted.size() / 2000);
      for (std::size_t i = 0; i < sorted.size(); i += step) cdf << num(sorted[i]) << "," << num(double(i + 1) / double(rows.size())) << "\n";
      if (!sorted.empty()) cdf << num(sorted.back()) << "," << num(double(sorted.size()) / double(rows.size())) << "\n";
      write_file(a.report + "/cdf.csv", cdf.str());
      std::vector<std::pair<std::string, std::string>> cdf_vars = {{"csv", a.report + "/cdf.csv"}, {"png", a.report + "/cdf_rms.png"}};
      run_plot_script("campaign_cdf.gp", cdf_vars);
      std::vector<std::string> written = {a.report + "/cdf_rms.png"};
      if (influential < names.size()) {
        std::ostringstream scatter;
        scatter << names[influential] << ",rms_position\n";
        const std::size_t every = std::max<std::size_t>(1, rows.size() / 5000);
        for (std::size_t j = 0; j < rows.size(); j += every) {  // lost flights drawn at the top of the axis
          scatter << num(rows[j].values[influential]) << "," << (rows[j].lost() ? "lost" : num(rows[j].rms)) << "\n";
        }
        write_file(a.report + "/influence.csv", scatter.str());
        run_plot_script("campaign_influence.gp", {{"csv", a.report + "/influence.csv"}, {"png", a.report + "/error_vs_parameter.png"},
                                                  {"parameter", names[influential]},
                                                  {"rho", num(std::round(best_rho * 1000) / 1000)}});
        written.push_back(a.report + "/error_vs_parameter.png");
      }
      if (swept == 2) {
        // a cell per grid point, at the ranks of its two swept values, so that the cells fill the
        // grid whatever the spacing of the values; the ticks name the values
        std::vector<double> xs, ys;
        for (const Point& s : stats) {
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
        map << "x_cell,y_cell," << names[0] << "," << names[1] << ",failure_rate\n";
        for (const Point& s : stats) {
          map << rank(xs, s.values[0]) << "," << rank(ys, s.values[1]) << "," << num(s.values[0]) << ","
              << num(s.values[1]) << "," << num(double(s.failures) / double(s.flights)) << "\n";
        }
        write_file(a.report + "/heatmap.csv", map.str());
        run_plot_script("campaign_heatmap.gp", {{"csv", a.report + "/heatmap.csv"}, {"png", a.report + "/failure_map.png"},
                                                {"xname", names[0]}, {"yname", names[1]},
                                                {"xcells", std::to_string(xs.size())}, {"ycells", std::to_string(ys.size())}});
        written.push_back(a.report + "/failure_map.png");
      }
      for (const std::string& w : written) std::fprintf(stderr, "  plotted %s\n", w.c_str());
      std::fprintf(stderr, "  wrote %s/points.csv, worst.csv, summary.txt\n", a.report.c_str());
    }
    return kExitDone;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "quad_sim merge: %s\n", e.what());
    return kExitUsage;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "quad_sim merge: %s\n", e.what());
    return kExitError;
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "quad_sim merge: %s\n", e.what());
    return kExitError;
  }
}

}  // namespace quadsmc::sim
