// quad_sim campaign FILE ...: one shard of a campaign, streamed to disk in flight order, resumable;
// or one flight of it alone.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <sstream>

#include "campaign/campaign.hpp"
#include "cli/commands.hpp"
#include "cli/flight_output.hpp"
#include "cli/row_stream.hpp"
#include "cli/run_command.hpp"
#include "io/arguments.hpp"
#include "flight/observers.hpp"
#include "scenario/option_table.hpp"
#include "engine/ordered_pool.hpp"
#include "io/output_file.hpp"
#include "io/plot.hpp"
#include "flight/simulation.hpp"

namespace quadsmc::sim {

namespace {

bool whole(const std::string& text, std::int64_t& out) {
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && ec == std::errc() && ptr == text.data() + text.size();
}

std::int64_t whole_option(const std::string& name, const std::string& text, std::int64_t lo, std::int64_t hi) {
  std::int64_t v = 0;
  if (!whole(text, v) || v < lo || v > hi) {
    throw UsageError(name + ": expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got " + echo(text));
  }
  return v;
}

std::string read_all(std::FILE* f) {
  std::string content;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) content.append(buffer, n);
  return content;
}

struct CampaignArgs {
  std::string file, out;
  std::int64_t shard = 0, shards = 1, threads = 0, flight = -1;
  bool resume = false, progress = false, help = false;
  Engine engine = Engine::automatic;
};

const OptionSyntax kCampaignOptions[] = {
    {"shard", false, "I/K"},
    {"threads", false, "N"},
    {"out", false, "PATH"},
    {"flight", false, "J"},
    {"resume", true, ""},
    {"progress", true, ""},
    {"engine", false, "auto|scalar|sse2|avx2"},
    {nullptr, false, ""},
};

const char kCampaignHelp[] =
    "usage: quad_sim campaign FILE [options]\n"
    "Flies a campaign file (a quad_sim parameter file with a [campaign] table; docs/campaigns.md), or one shard of it,\n"
    "one row per flight, in flight order; quad_sim merge combines the shards.\n"
    "  --shard I/K       the I-th of K contiguous blocks of flights (0 <= I < K <= 1000000; default 0/1)\n"
    "  --out PATH        the shard's CSV (default FILE's stem .csv, or .shardIofK.csv; - for standard output)\n"
    "  --threads N       worker threads, 0 for every core (0 to 1024; default 0)\n"
    "  --engine E        auto, scalar, sse2 or avx2: how the flights are integrated (the rows do not depend on it)\n"
    "  --resume          complete a killed shard from its temporary PATH.partial\n"
    "  --progress        show progress even when standard error is not a terminal\n"
    "  --flight J        fly flight J alone and write its whole trajectory (no --shard, --resume)\n"
    "  --help            this text\n";

// Options are read by the grammar of io/arguments.hpp; `bare` flags take no value.
bool bare_flag(const CommandLine& line, const char* name) {
  const Argument* a = line.find(name);
  if (a != nullptr && a->has_value)
    throw UsageError(std::string("--") + name + ": takes no value, got " + echo(a->value));
  return a != nullptr;
}

CampaignArgs parse_campaign_args(const std::vector<std::string>& args) {
  const CommandLine line = parse_command_line(args, "quad_sim campaign", kCampaignOptions);
  CampaignArgs a;
  a.help = line.help;
  if (a.help) return a;
  if (const Argument* shard = line.find("shard")) {
    const std::string& v = shard->value;
    const auto slash = v.find('/');
    std::int64_t index = 0, count = 0;
    if (slash == std::string::npos || !whole(v.substr(0, slash), index) || !whole(v.substr(slash + 1), count) ||
        count < 1 || count > 1000000 || index < 0 || index >= count) {
      throw UsageError("--shard: expected I/K with K in [1, 1000000] and 0 <= I < K, got " + echo(v));
    }
    a.shard = index;
    a.shards = count;
  }
  if (const Argument* threads = line.find("threads")) a.threads = whole_option("--threads", threads->value, 0, 1024);
  if (const Argument* out = line.find("out")) {
    a.out = out->value;
    if (a.out.empty()) throw UsageError("--out: expected a file path or -, got an empty string");
  }
  if (const Argument* flight = line.find("flight"))
    a.flight = whole_option("--flight", flight->value, 0, 999999999999LL);
  a.resume = bare_flag(line, "resume");
  a.progress = bare_flag(line, "progress");
  if (const Argument* engine = line.find("engine")) {
    try {
      a.engine = engine_named(engine->value);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--engine: ") + e.what());
    }
  }
  if (line.positional.empty()) throw UsageError("expected a campaign file (quad_sim campaign FILE [options])");
  if (line.positional.size() > 1)
    throw UsageError("unexpected argument " + echo(line.positional[1]) + " (one campaign file)");
  a.file = line.positional.front();
  if (a.flight >= 0 && (a.resume || a.shards != 1))
    throw UsageError("--flight: flies one flight alone (no --shard, --resume)");
  return a;
}

std::string stem_of(const std::string& path) {
  std::string name = path.substr(path.rfind('/') == std::string::npos ? 0 : path.rfind('/') + 1);
  if (const auto dot = name.rfind('.'); dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name;
}

std::vector<std::string> shard_header(const Campaign& c, const CampaignArgs& a, std::int64_t begin, std::int64_t end) {
  std::vector<std::string> lines = campaign_header(c);
  lines.push_back("# shard " + std::to_string(a.shard) + "/" + std::to_string(a.shards) + ": flights " +
                  std::to_string(begin) + " to " + std::to_string(end - 1));
  lines.push_back("# file: " + a.file);
  return lines;
}

// The rows a killed shard wrote: checks its header, keeps its complete rows in order, cuts a
// row the kill left half-written. Returns the next flight to fly.
// Whether `row` is one flight `index` of the campaign could have: its point, swept and drawn
// values recomputed (they depend on the campaign and the index only) and equal to the
// character, its outcome fields in range and in quad_sim's form. Names the first field that is not.
std::string bad_campaign_field(const Campaign& c, std::int64_t index, const std::string& row) {
  const std::vector<std::string> f = split_fields(row);
  const CampaignColumns col = columns_of(c);
  if (f.size() != col.count()) return "the number of fields";
  if (f[col.flight] != std::to_string(index)) return "flight";
  const CampaignFlight expected = campaign_flight(c, index);
  if (f[col.point] != std::to_string(expected.point)) return "point";
  for (std::size_t i = 0; i < col.swept; ++i) {
    if (f[col.first_value + i] != format_number(expected.swept[i])) return c.sweep[i].name();
  }
  for (std::size_t i = 0; i < col.drawn; ++i) {
    if (f[col.first_value + col.swept + i] != format_number(expected.drawn[i])) return c.uncertain[i].target.name();
  }
  const auto flight_steps = std::int64_t(std::round(expected.scenario.duration / expected.scenario.dt));
  const char* bad = bad_measured_field(f, col, flight_steps);
  return bad != nullptr ? bad : "";
}

std::int64_t resume_shard(std::FILE* f, const std::string& path, const std::string& expected_header, const Campaign& c,
                          std::int64_t begin, std::int64_t end_flight) {
  std::rewind(f);
  const std::string content = read_all(f);
  if (rewrite_cut_header(f, path, content, expected_header, "# file: ")) return begin;
  // the "# file:" line's path may differ (a relative path from elsewhere): everything before it
  // is compared, and the line must be one
  const std::size_t file_line = expected_header.find("\n# file: ");
  if (content.compare(0, file_line, expected_header, 0, file_line) != 0 ||
      content.compare(file_line, 9, "\n# file: ") != 0) {
    throw UsageError("--resume: " + path +
                     " is not this shard of this campaign (its header differs); remove it to start again");
  }
  std::size_t at = content.find('\n', file_line + 1);  // the end of the "# file:" line
  const std::size_t columns_end = at == std::string::npos ? at : content.find('\n', at + 1);
  if (columns_end == std::string::npos) {
    throw UsageError("--resume: " + path + " has no column line; remove it to start again");
  }
  // the header ends with the column line and its newline
  const std::size_t columns_begin = expected_header.rfind('\n', expected_header.size() - 2) + 1;
  const std::size_t columns_length = expected_header.size() - 1 - columns_begin;
  if (content.compare(at + 1, columns_end - at - 1, expected_header, columns_begin, columns_length) != 0) {
    throw UsageError("--resume: " + path + ": its column line is not this campaign's; remove it to start again");
  }
  at = columns_end;
  std::size_t kept = ++at;
  std::int64_t next = begin;
  std::int64_t line = std::count(content.begin(), content.begin() + std::ptrdiff_t(at), '\n') + 1;
  for (std::size_t end; (end = content.find('\n', at)) != std::string::npos; at = end + 1, ++line) {
    const std::string row = content.substr(at, end - at);
    const std::string where = "--resume: " + path + ":" + std::to_string(line) + ": ";
    if (next >= end_flight) {
      throw UsageError(where + "a row beyond the shard's last flight " + std::to_string(end_flight - 1) +
                       "; remove the file to start again");
    }
    const std::string bad = bad_campaign_field(c, next, row);
    if (!bad.empty()) {
      throw UsageError(where + "field " + bad + " of " + echo(row) + " is not what flight " + std::to_string(next) +
                       " of this campaign can have; remove the file to start again");
    }
    ++next;
    kept = end + 1;
  }
  if (std::fflush(f) != 0 || ::ftruncate(::fileno(f), static_cast<off_t>(kept)) != 0) {
    throw UsageError("--resume: cannot truncate " + path);
  }
  std::fseek(f, 0, SEEK_END);
  return next;
}

int fly_one(const Campaign& c, const CampaignArgs& a) {
  if (a.flight >= c.flights()) {
    throw UsageError("--flight: expected a flight in [0, " + std::to_string(c.flights() - 1) + "], got " +
                     std::to_string(a.flight));
  }
  CampaignFlight f = campaign_flight(c, a.flight);
  if (f.outcome == Outcome::refused) {
    throw UsageError("--flight " + std::to_string(a.flight) + ": its draws leave an option's range: not a flight");
  }
  SimOptions o = c.base;  // the file's settings (rows every log_every steps) with the flight's scenario
  o.scenario = f.scenario;
  o.batch.flights = 0;
  o.run.plot_dir.clear();
  o.run.animate_gif.clear();
  o.run.no_output = false;
  o.run.out = a.out.empty() ? "flight_" + std::to_string(a.flight) + ".csv" : a.out;
  return write_flight(o, "quad_sim campaign " + a.file + " --flight " + std::to_string(a.flight), "quad_sim campaign");
}

// The shard's CSV: --out, else the campaign file's stem .csv (or .shardIofK.csv).
std::string shard_path(const CampaignArgs& a) {
  if (!a.out.empty()) return a.out;
  if (a.shards == 1) return stem_of(a.file) + ".csv";
  return stem_of(a.file) + ".shard" + std::to_string(a.shard) + "of" + std::to_string(a.shards) + ".csv";
}

// Opens the shard's output with its header, or (--resume) the killed run's temporary, checked;
// returns the first flight still to fly. The temporary is kept on a signal: it resumes.
std::int64_t open_shard(OutputFile& output, const Campaign& c, const CampaignArgs& a, std::int64_t begin,
                        std::int64_t end) {
  std::string header;
  for (const std::string& l : shard_header(c, a, begin, end)) header += l + "\n";
  header += campaign_columns(c);
  output.open(shard_path(a), "--out", a.resume);
  output.keep_when_failed();  // its finished flights resume
  std::int64_t next = begin;
  if (a.resume) {
    next = resume_shard(output.file(), output.written_path(), header, c, begin, end);
  } else {
    output.write(header);
  }
  if (output.is_replaced_atomically()) remove_on_signal(output.written_path(), true);
  return next;
}

int run_shard(const Campaign& c, const CampaignArgs& a) {
  const std::int64_t flights = c.flights();
  const std::int64_t begin = shard_begin(flights, a.shard, a.shards), end = shard_begin(flights, a.shard + 1, a.shards);
  const EngineKernels kernels = engine_kernels(a.engine);  // refused before any file is opened
  OutputFile output;
  const std::int64_t next = open_shard(output, c, a, begin, end);
  RowStream rows(output, a.progress || ::isatty(2));
  std::int64_t done = 0, failed = 0;
  const std::int64_t todo = end - next;
  std::atomic<std::int64_t> in_lanes{0};
  const auto write_row = [&](const CampaignFlight& f) {
    if (!rows.write(campaign_row(f))) return;
    ++done;
    failed += f.failed();
    rows.progress(done == todo, [&] {
      const double seconds = rows.seconds(), rate = seconds > 0 ? double(done) / seconds : 0;
      char line[200];
      std::snprintf(line, sizeof line,
                    "campaign shard %" PRId64 "/%" PRId64 ": %" PRId64 " / %" PRId64
                    " flights, %.0f flights/s, %.0f s left   ",
                    a.shard, a.shards, done, todo, rate, rate > 0 ? double(todo - done) / rate : 0.0);
      return std::string(line);
    });
  };
  std::atomic<bool>& stop = *rows.cancel();
  ordered_parallel_for_blocks(
      next, end, kernels.width(c.base.scenario.precision), unsigned(a.threads),
      [&](std::int64_t first, std::int64_t last) {
        std::vector<CampaignFlight> packet;
        if (stop) return packet;
        for (std::int64_t j = first; j < last; ++j) packet.push_back(campaign_flight(c, j));
        in_lanes += fly_campaign_packet(c, packet, kernels);
        return packet;
      },
      [&](std::vector<CampaignFlight>&& packet) {
        for (const CampaignFlight& f : packet) write_row(f);
      });
  rows.finish(end - begin);
  const double seconds = rows.seconds();
  std::fprintf(stderr,
               "quad_sim campaign: shard %" PRId64 "/%" PRId64 ", flights %" PRId64 " to %" PRId64 ": %" PRId64
               " flown (%" PRId64 " failed the criteria) in %.1f s; wrote %s\n",
               a.shard, a.shards, begin, end - 1, done, failed, seconds, output.target().c_str());
  std::fprintf(stderr, "  engine: %s (%" PRId64 " of %" PRId64 " flights flown in lanes)\n",
               engine_name(kernels, c.base.scenario.precision).c_str(), std::int64_t(in_lanes), done);
  return kExitDone;
}

}  // namespace

int campaign_command(const std::vector<std::string>& args) {
  return run_command("quad_sim campaign", [&] {
    const CampaignArgs a = parse_campaign_args(args);
    if (a.help) return write_to_stdout("quad_sim campaign", kCampaignHelp);
    const Campaign c = read_campaign(a.file);
    return a.flight >= 0 ? fly_one(c, a) : run_shard(c, a);
  });
}

}  // namespace quadsmc::sim
