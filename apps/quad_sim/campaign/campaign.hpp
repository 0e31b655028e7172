// Robustness campaigns: a quad_sim scenario with uncertain parameters drawn per flight, swept
// over a grid, judged by pass/fail criteria. Flight j's inputs depend only on the campaign and j,
// so any split of the flights into shards gives the same rows, and merged shards are the bytes of
// a single run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/lanes_engine.hpp"
#include "scenario/options.hpp"

namespace quadsmc::sim {

/// A number of the scenario that a campaign sets: a quad_sim key, and a component for vectors.
struct CampaignParameter {
  std::string section, key;  // as in a parameter file: [section] key
  int index = -1;            // component of a vector option; -1 for a number
  std::string name() const;  // section.key or section.key[index]
};

enum class Distribution { uniform, normal };

struct UncertainParameter {
  CampaignParameter target;
  Distribution distribution = Distribution::uniform;
  double a = 0, b = 0;  // uniform: low, high; normal: mean, standard deviation
};

struct SweptParameter {
  std::vector<CampaignParameter> targets;  // set together (e.g. lambda of x, y and z)
  std::vector<double> values;
  std::string label;  // its column's name; empty: the keys joined by '+'
  std::string name() const;
};

/// What fails a flight. Diverging and leaving the controller's tracking envelope always do.
struct Criteria {
  double max_rms_position = 1e9;     // m, over t >= settle_time
  double max_tilt = 1e9;             // rad, over t >= settle_time
  double max_saturation_time = 1e9;  // s with the mixer saturated
};

struct Campaign {
  SimOptions base;  // the campaign file as quad_sim options: the scenario every flight starts from, the budgets
  std::vector<UncertainParameter> uncertain;
  std::vector<SweptParameter> sweep;  // the grid: their Cartesian product, the last varying fastest
  std::int64_t flights_per_point = 1;
  std::uint64_t seed = 1;
  Criteria criteria;
  std::string canonical;  // the campaign as TOML, written in a fixed form: its identity
  std::uint64_t id = 0;   // FNV-1a of `canonical`

  std::int64_t points() const;
  std::int64_t flights() const { return points() * flights_per_point; }
  /// The grid values of point p, in sweep order.
  std::vector<double> point_values(std::int64_t point) const;
};

/// Reads a campaign file: a quad_sim parameter file with a [campaign] table. Throws UsageError
/// naming the file, line and key.
Campaign read_campaign(const std::string& path);
Campaign parse_campaign(const std::string& text, const std::string& path);

/// How a campaign's flight ended, as its row's last field names it.
enum class Outcome : std::uint8_t { ok, rms, tilt, saturation, tracking_lost, diverged, refused };
/// The row's spelling: "ok", "rms", "tilt", "saturation", "tracking_lost", "diverged", "refused".
const char* outcome_name(Outcome o);
/// The outcome `name` spells; false for a name quad_sim campaign does not write.
bool outcome_named(const std::string& name, Outcome& out);
/// Lost: diverged, left the tracking envelope, or refused (no error measured).
bool is_lost(Outcome o);

/// The columns of a campaign's CSV, the one schema of its writer and of its readers (resume,
/// merge): flight, point, the swept values, the drawn values, then what the flight measured.
struct CampaignColumns {
  std::size_t swept = 0, drawn = 0;
  static constexpr std::size_t flight = 0, point = 1, first_value = 2;
  static constexpr const char* measured_names[] = {"rms_position",    "max_position", "max_tilt",
                                                   "saturation_time", "steps",        "outcome"};
  std::size_t rms_position() const { return first_value + swept + drawn; }
  std::size_t max_position() const { return rms_position() + 1; }
  std::size_t max_tilt() const { return rms_position() + 2; }
  std::size_t saturation_time() const { return rms_position() + 3; }
  std::size_t steps() const { return rms_position() + 4; }
  std::size_t outcome() const { return rms_position() + 5; }
  std::size_t count() const { return rms_position() + 6; }
};

/// One flight's inputs and outcome.
struct CampaignFlight {
  std::int64_t index = 0, point = 0;
  std::vector<double> swept, drawn;  // grid values, uncertain draws
  Scenario scenario;
  // outcome
  double rms_position = 0, max_position = 0, max_tilt = 0, saturation_time = 0;
  std::int64_t steps = 0;
  Outcome outcome = Outcome::ok;
  bool failed() const { return outcome != Outcome::ok; }
};

/// The inputs of flight j: a pure function of (campaign, j).
CampaignFlight campaign_flight(const Campaign& c, std::int64_t index);
/// Flies flights and judges each: together in the kernel's lanes, or one by one when it is
/// nullptr, with the same results. Returns how many flew in lanes.
std::int64_t fly_campaign_packet(const Campaign& c, std::vector<CampaignFlight>& flights, const EngineKernels& kernels);

/// The schema of campaign `c`'s CSV.
CampaignColumns columns_of(const Campaign& c);
/// The first of a row's measured fields (rms_position to outcome) that quad_sim campaign could not
/// have written for flights of at most `max_steps` steps (numbers finite, >= 0 and in quad_sim's
/// form, a known outcome), or nullptr. The shard readers (--resume, merge) share it.
const char* bad_measured_field(const std::vector<std::string>& fields, const CampaignColumns& col,
                               std::int64_t max_steps);
/// The CSV of a campaign's flights: the column line and one row per flight.
std::string campaign_columns(const Campaign& c);
std::string campaign_row(const CampaignFlight& f);

/// The first flight and one past the last of shard `shard` of `shards` (contiguous blocks).
std::int64_t shard_begin(std::int64_t flights, std::int64_t shard, std::int64_t shards);

/// Header lines of a shard's file (and, without the shard line, of the merged file).
std::vector<std::string> campaign_header(const Campaign& c);

}  // namespace quadsmc::sim
