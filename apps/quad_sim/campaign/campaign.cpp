#include "campaign/campaign.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "scenario/option_table.hpp"
#include "flight/simulation.hpp"

namespace quadsmc::sim {

namespace {

constexpr std::size_t kMaxCampaignBytes = 1 << 20;

[[noreturn]] void refuse(const std::string& where, const std::string& what) { throw UsageError(where + what); }

const Option* option_of(const std::string& section, const std::string& key) {
  for (const Option* o = option_table_begin(); o != option_table_end(); ++o) {
    if (section == o->section && key == o->key) return o;
  }
  return nullptr;
}

// "section.key" or "section.key[i]"
CampaignParameter parameter_of(const std::string& text, const std::string& where) {
  CampaignParameter p;
  std::string name = text;
  if (const auto open = name.find('['); open != std::string::npos) {
    const auto close = name.find(']', open);
    if (close != name.size() - 1) refuse(where, "expected section.key or section.key[index], got " + echo(text));
    try {
      std::size_t used = 0;
      p.index = std::stoi(name.substr(open + 1, close - open - 1), &used);
      if (used != close - open - 1) throw std::invalid_argument("index");
    } catch (const std::exception&) {
      refuse(where, "expected a whole index in " + echo(text));
    }
    name = name.substr(0, open);
  }
  const auto dot = name.find('.');
  if (dot == std::string::npos) refuse(where, "expected section.key (for example plant.mass_error), got " + echo(text));
  p.section = name.substr(0, dot);
  p.key = name.substr(dot + 1);
  const Option* o = option_of(p.section, p.key);
  if (o == nullptr) refuse(where, echo(text) + " is not a quad_sim parameter (see quad_sim --help for the keys)");
  if (o->kind != ValueKind::number && o->kind != ValueKind::numbers) {
    refuse(where, echo(text) + " is not a number or a vector of numbers");
  }
  if (o->set_value == nullptr) {  // a batch's spreads, or how to run
    refuse(where, echo(text) + " is not a parameter of a flight: a campaign draws and sweeps what one flight flies");
  }
  if ((o->kind == ValueKind::numbers) != (p.index >= 0)) {
    refuse(where, o->kind == ValueKind::numbers
                      ? echo(text) + " is a vector: give a component, " + p.section + "." + p.key + "[i]"
                      : echo(text) + " is a number: no [index]");
  }
  return p;
}

// Sets one parameter to `value` through the option table (so the option's own range applies).
// Throws std::invalid_argument with the range.
void set_parameter(Scenario& s, const CampaignParameter& p, double value) {
  const Option* o = option_of(p.section, p.key);
  o->set_value(s, p.index, value, *o);
}

double number_at(const toml::table& t, const char* key, const std::string& where) {
  const toml::node* n = t.get(key);
  if (n == nullptr) refuse(where, std::string("missing ") + key);
  if (!n->is_number()) refuse(where, std::string(key) + " must be a number");
  const double v = n->is_integer() ? double(n->as_integer()->get()) : n->as_floating_point()->get();
  if (!std::isfinite(v)) refuse(where, std::string(key) + " must be finite");
  return v;
}

std::string line_of(const std::string& path, const toml::node& n) {
  return "campaign: " + path + ":" + std::to_string(n.source().begin.line) + ": ";
}

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buffer[20];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(v));
  return buffer;
}

}  // namespace

std::string CampaignParameter::name() const {
  return section + "." + key + (index >= 0 ? "[" + std::to_string(index) + "]" : "");
}

std::string SweptParameter::name() const {
  if (!label.empty()) return label;
  std::string n;
  for (const CampaignParameter& t : targets) n += (n.empty() ? "" : "+") + t.name();
  return n;
}

std::int64_t Campaign::points() const {
  std::int64_t n = 1;
  for (const SweptParameter& s : sweep) n *= std::int64_t(s.values.size());
  return n;
}

std::vector<double> Campaign::point_values(std::int64_t point) const {
  std::vector<double> v(sweep.size());
  for (std::size_t i = sweep.size(); i-- > 0;) {
    const std::int64_t n = std::int64_t(sweep[i].values.size());
    v[i] = sweep[i].values[std::size_t(point % n)];
    point /= n;
  }
  return v;
}

namespace {

// [campaign]'s own keys, its flights per grid point and its seed.
void read_counts(const toml::table& campaign, const std::string& path, Campaign& c) {
  const std::string where = "campaign: " + path + ": [campaign] ";
  for (const auto& [key, node] : campaign) {
    const std::string k(key.str());
    if (k != "flights" && k != "seed" && k != "criteria" && k != "uncertain" && k != "sweep") {
      refuse(line_of(path, node), "campaign." + k + ": unknown key (flights, seed, criteria, uncertain, sweep)");
    }
  }
  // flights per grid point
  const toml::node* flights = campaign.get("flights");
  if (flights == nullptr || !flights->is_integer())
    refuse(where, "flights: expected a whole number of flights per grid point");
  c.flights_per_point = flights->as_integer()->get();
  if (c.flights_per_point < 1 || c.flights_per_point > 100000000) {
    refuse(line_of(path, *flights),
           "campaign.flights: expected a whole number in [1, 100000000], got " + std::to_string(c.flights_per_point));
  }
  if (const toml::node* seed = campaign.get("seed")) {
    if (!seed->is_integer() || seed->as_integer()->get() < 0)
      refuse(line_of(path, *seed), "campaign.seed: expected a whole number >= 0");
    c.seed = std::uint64_t(seed->as_integer()->get());
  }
}

// One [[campaign.uncertain]] table: every draw of a uniform one must be a valid value of its
// option (checked at the bounds on `base`).
UncertainParameter read_uncertain(const toml::node& entry, const std::string& path, const Scenario& base) {
  const toml::table* t = entry.as_table();
  const std::string at = line_of(path, entry) + "campaign.uncertain: ";
  if (t == nullptr) refuse(at, "expected a table with key, distribution and its parameters");
  UncertainParameter p;
  const auto* key_node = t->get_as<std::string>("key");
  if (key_node == nullptr) refuse(at, "missing key (the parameter, e.g. \"plant.mass_error\")");
  p.target = parameter_of(key_node->get(), at);
  const auto* dist = t->get_as<std::string>("distribution");
  const std::string d = dist ? dist->get() : "";
  if (d == "uniform") {
    p.distribution = Distribution::uniform;
    p.a = number_at(*t, "low", at);
    p.b = number_at(*t, "high", at);
    if (!(p.a <= p.b)) refuse(at, "uniform: low must not exceed high");
    for (const double bound : {p.a, p.b}) {  // every draw must be a valid value of the option
      Scenario probe = base;
      try {
        set_parameter(probe, p.target, bound);
      } catch (const std::invalid_argument& e) {
        refuse(at,
               p.target.name() + ": the bound " + format_number(bound) + " is outside the option's range: " + e.what());
      }
    }
  } else if (d == "normal") {
    p.distribution = Distribution::normal;
    p.a = number_at(*t, "mean", at);
    p.b = number_at(*t, "sigma", at);
    if (!(p.b >= 0)) refuse(at, "normal: sigma must be >= 0");
  } else {
    refuse(at, "distribution: expected \"uniform\" (low, high) or \"normal\" (mean, sigma), got " + echo(d));
  }
  for (const auto& [k, n] : *t) {
    const std::string name(k.str());
    const bool known = name == "key" || name == "distribution" ||
                       (p.distribution == Distribution::uniform ? (name == "low" || name == "high")
                                                                : (name == "mean" || name == "sigma"));
    if (!known) refuse(line_of(path, n) + "campaign.uncertain: ", name + ": unknown key for this distribution");
  }
  return p;
}

// One [[campaign.sweep]] table: every value must be valid for each of its keys.
SweptParameter read_sweep(const toml::node& entry, const std::string& path, const Scenario& base) {
  const toml::table* t = entry.as_table();
  const std::string at = line_of(path, entry) + "campaign.sweep: ";
  if (t == nullptr) refuse(at, "expected a table with keys and values");
  SweptParameter p;
  const toml::array* keys = t->get_as<toml::array>("keys");
  if (keys == nullptr || keys->empty())
    refuse(at, "keys: expected a non-empty array of parameters, e.g. [\"gains.k[0]\"]");
  for (const toml::node& k : *keys) {
    if (!k.is_string()) refuse(at, "keys: expected strings");
    p.targets.push_back(parameter_of(k.as_string()->get(), at));
  }
  const toml::array* values = t->get_as<toml::array>("values");
  if (values == nullptr || values->empty())
    refuse(at, "values: expected a non-empty array of numbers (an empty grid flies nothing)");
  for (const toml::node& v : *values) {
    if (!v.is_number()) refuse(at, "values: expected numbers");
    p.values.push_back(v.is_integer() ? double(v.as_integer()->get()) : v.as_floating_point()->get());
  }
  for (const double v : p.values) {
    Scenario probe = base;
    for (const CampaignParameter& target : p.targets) {
      try {
        set_parameter(probe, target, v);
      } catch (const std::invalid_argument& e) {
        refuse(at, target.name() + " = " + format_number(v) + ": " + e.what());
      }
    }
  }
  if (const toml::node* label = t->get("name")) {
    if (!label->is_string() || label->as_string()->get().empty() ||
        label->as_string()->get().find_first_of(",\n\"") != std::string::npos) {
      refuse(at, "name: expected a non-empty string without commas or quotes (the column's name)");
    }
    p.label = label->as_string()->get();
  }
  for (const auto& [k, n] : *t) {
    if (k.str() != "keys" && k.str() != "values" && k.str() != "name") {
      refuse(line_of(path, n) + "campaign.sweep: ", std::string(k.str()) + ": unknown key (keys, values, name)");
    }
  }
  return p;
}

// The tables of an array of tables `key` ([[campaign.KEY]]), read by `read`.
template <class Read>
void for_each_table(const toml::table& campaign, const char* key, const std::string& path, Read&& read) {
  const toml::node* node = campaign.get(key);
  if (node == nullptr) return;
  const toml::array* list = node->as_array();
  if (list == nullptr)
    refuse(line_of(path, *node), std::string("campaign.") + key + ": expected [[campaign." + key + "]] tables");
  for (const toml::node& entry : *list) read(entry);
}

// The grid's size without overflow, each parameter drawn or swept once, and the budgets of a
// --batch for the whole campaign, before anything flies.
void check_campaign_size(const Campaign& c, const std::string& where) {
  // the grid's size, multiplied without overflow: at most 1e12 flights
  constexpr std::int64_t kMaxFlights = 1000000000000LL;
  std::int64_t flight_count = c.flights_per_point;
  for (const SweptParameter& s : c.sweep) {
    const std::int64_t n = std::int64_t(s.values.size());
    if (flight_count > kMaxFlights / n) {
      refuse(where,
             "the grid (" + std::to_string(c.sweep.size()) + " sweeps) times flights gives more than 1e12 flights");
    }
    flight_count *= n;
  }
  // a parameter is drawn or swept once: a second setting would silently override the first
  std::map<std::string, std::string> set_by;
  const auto claim = [&](const std::string& name, const std::string& by) {
    const auto [it, fresh] = set_by.emplace(name, by);
    if (!fresh)
      refuse(where, name + " is " + by + " and also " + it->second + ": each parameter is drawn or swept once");
  };
  for (const UncertainParameter& u : c.uncertain) claim(u.target.name(), "drawn (campaign.uncertain)");
  for (const SweptParameter& s : c.sweep) {
    for (const CampaignParameter& t : s.targets) claim(t.name(), "swept (campaign.sweep " + s.name() + ")");
  }
  const Scenario& s = c.base.scenario;
  const double steps = double(flight_count) * std::round(s.duration / s.dt);
  if (steps > double(c.base.run.max_steps)) {
    refuse(where, "the campaign needs " + format_number(steps) + " physics steps (" + std::to_string(flight_count) +
                      " flights of " + format_number(s.duration) + " s at dt " + format_number(s.dt) +
                      " s), more than max_steps " + std::to_string(c.base.run.max_steps) +
                      " ([output] max_steps raises it)");
  }
  const double columns = 10.0 + double(c.sweep.size() + c.uncertain.size());
  const double bytes = 16384.0 + double(flight_count) * columns * 25.0;
  if (bytes > double(c.base.run.max_output)) {
    refuse(where, "the campaign's CSV could reach " + format_number(std::ceil(bytes)) + " bytes (" +
                      std::to_string(flight_count) + " rows), more than max_output " +
                      std::to_string(c.base.run.max_output) + " ([output] max_output raises it)");
  }
}

void read_criteria(const toml::node& criteria, const std::string& path, Criteria& out) {
  const toml::table* t = criteria.as_table();
  const std::string at = line_of(path, criteria) + "campaign.criteria: ";
  if (t == nullptr) refuse(at, "expected a table");
  for (const auto& [k, n] : *t) {
    const std::string name(k.str());
    double* field = name == "max_rms_position"      ? &out.max_rms_position
                    : name == "max_tilt"            ? &out.max_tilt
                    : name == "max_saturation_time" ? &out.max_saturation_time
                                                    : nullptr;
    if (field == nullptr)
      refuse(
          at,
          name +
              ": unknown criterion (max_rms_position, max_tilt, max_saturation_time; tracking lost and divergence always fail)");
    *field = number_at(*t, name.c_str(), at);
    if (!(*field > 0)) refuse(at, name + " must be > 0");
  }
}

// The identity: every scenario parameter and the campaign, in a fixed form.
std::string canonical_text(const Campaign& c) {
  std::ostringstream canon;
  for (const std::string& l : describe_options(c.base)) canon << l << "\n";
  canon << "[campaign]\nflights = " << c.flights_per_point << "\nseed = " << c.seed << "\n";
  for (const UncertainParameter& u : c.uncertain) {
    canon << "uncertain = " << u.target.name() << " "
          << (u.distribution == Distribution::uniform ? "uniform " : "normal ") << format_number(u.a) << " "
          << format_number(u.b) << "\n";
  }
  for (const SweptParameter& s : c.sweep) {
    canon << "sweep = " << s.name() << " =";
    for (const CampaignParameter& t : s.targets) canon << " " << t.name();
    canon << " :";
    for (const double v : s.values) canon << " " << format_number(v);
    canon << "\n";
  }
  canon << "criteria = " << format_number(c.criteria.max_rms_position) << " " << format_number(c.criteria.max_tilt)
        << " " << format_number(c.criteria.max_saturation_time) << "\n";
  return canon.str();
}

}  // namespace

Campaign parse_campaign(const std::string& text, const std::string& path) {
  Campaign c;
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw UsageError("campaign: " + path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  const toml::table* campaign = root["campaign"].as_table();
  if (campaign == nullptr)
    throw UsageError("campaign: " + path + ": no [campaign] table (what to draw, sweep and judge)");
  apply_config_text(c.base, text, path, "campaign");
  finish_scenario(c.base.scenario);
  check_run(c.base);
  read_counts(*campaign, path, c);
  for_each_table(*campaign, "uncertain", path,
                 [&](const toml::node& t) { c.uncertain.push_back(read_uncertain(t, path, c.base.scenario)); });
  for_each_table(*campaign, "sweep", path,
                 [&](const toml::node& t) { c.sweep.push_back(read_sweep(t, path, c.base.scenario)); });
  check_campaign_size(c, "campaign: " + path + ": [campaign] ");
  if (const toml::node* criteria = campaign->get("criteria")) read_criteria(*criteria, path, c.criteria);
  c.canonical = canonical_text(c);
  c.id = fnv1a(c.canonical);
  return c;
}

Campaign read_campaign(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("campaign: cannot read " + path + ": " + std::strerror(errno));
  std::string text(kMaxCampaignBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxCampaignBytes)
    throw UsageError("campaign: " + path + " is larger than 1 MiB: not a campaign file");
  return parse_campaign(text, path);
}

CampaignFlight campaign_flight(const Campaign& c, std::int64_t index) {
  CampaignFlight f;
  f.index = index;
  f.point = index / c.flights_per_point;
  f.scenario = c.base.scenario;
  f.swept = c.point_values(f.point);
  for (std::size_t i = 0; i < c.sweep.size(); ++i) {
    for (const CampaignParameter& t : c.sweep[i].targets) set_parameter(f.scenario, t, f.swept[i]);  // checked at load
  }
  Random draw(splitmix64(c.seed, std::uint64_t(index)));
  bool refused = false;
  for (const UncertainParameter& u : c.uncertain) {
    const double v = u.distribution == Distribution::uniform ? u.a + (u.b - u.a) * draw.uniform(0.0, 1.0)
                                                             : u.a + u.b * draw.normal();
    f.drawn.push_back(v);
    try {
      set_parameter(f.scenario, u.target, v);
    } catch (const std::invalid_argument&) {
      refused = true;  // a normal draw beyond the option's range: not a flight
    }
  }
  f.scenario.seed = splitmix64(c.seed ^ 0x9e3779b97f4a7c15ULL, std::uint64_t(index));  // the flight's noise
  if (refused) f.outcome = Outcome::refused;
  return f;
}

namespace {
void judge(const Campaign& c, CampaignFlight& f, const RunResult& r) {
  f.rms_position = r.summary.rms_position;
  f.max_position = r.summary.max_position;
  f.max_tilt = r.summary.max_tilt;
  f.saturation_time = r.summary.saturation_time;
  f.steps = r.summary.steps;
  const Criteria& k = c.criteria;
  if (r.diverged) {
    f.outcome = r.tracking_lost ? Outcome::tracking_lost : Outcome::diverged;
  } else if (!(f.rms_position <= k.max_rms_position)) {
    f.outcome = Outcome::rms;
  } else if (!(f.max_tilt <= k.max_tilt)) {
    f.outcome = Outcome::tilt;
  } else if (!(f.saturation_time <= k.max_saturation_time)) {
    f.outcome = Outcome::saturation;
  } else {
    f.outcome = Outcome::ok;
  }
}
}  // namespace

std::int64_t fly_campaign_packet(const Campaign& c, std::vector<CampaignFlight>& flights,
                                 const EngineKernels& kernels) {
  std::vector<Scenario> scenarios;
  std::vector<CampaignFlight*> flying;
  for (CampaignFlight& f : flights) {
    if (f.outcome == Outcome::refused) continue;
    scenarios.push_back(f.scenario);
    flying.push_back(&f);
  }
  std::int64_t in_lanes = 0;
  const std::vector<PacketFlight> flown = fly_packet(kernels, scenarios, in_lanes);
  for (std::size_t i = 0; i < flying.size(); ++i) {
    if (flown[i].refused) {
      flying[i]->outcome = Outcome::refused;  // a draw that made the scenario invalid (a plant that cannot fly)
    } else {
      judge(c, *flying[i], flown[i].result);
    }
  }
  return in_lanes;
}

namespace {
constexpr const char* kOutcomeNames[] = {"ok", "rms", "tilt", "saturation", "tracking_lost", "diverged", "refused"};
}  // namespace

const char* outcome_name(Outcome o) { return kOutcomeNames[static_cast<int>(o)]; }

bool outcome_named(const std::string& name, Outcome& out) {
  for (int i = 0; i <= static_cast<int>(Outcome::refused); ++i) {
    if (name == kOutcomeNames[i]) {
      out = static_cast<Outcome>(i);
      return true;
    }
  }
  return false;
}

bool is_lost(Outcome o) { return o == Outcome::diverged || o == Outcome::tracking_lost || o == Outcome::refused; }

CampaignColumns columns_of(const Campaign& c) {
  CampaignColumns columns;
  columns.swept = c.sweep.size();
  columns.drawn = c.uncertain.size();
  return columns;
}

const char* bad_measured_field(const std::vector<std::string>& f, const CampaignColumns& col, std::int64_t max_steps) {
  double value = 0;
  for (const std::size_t i : {col.rms_position(), col.max_position(), col.max_tilt(), col.saturation_time()}) {
    if (!written_number(f[i], 0.0, 1e300, value)) return CampaignColumns::measured_names[i - col.rms_position()];
  }
  std::int64_t steps = 0;
  if (!written_whole(f[col.steps()], 0, max_steps, steps)) return "steps";
  Outcome outcome = Outcome::ok;
  return outcome_named(f[col.outcome()], outcome) ? nullptr : "outcome";
}

std::string campaign_columns(const Campaign& c) {
  std::string line = "flight,point";
  for (const SweptParameter& s : c.sweep) line += "," + s.name();
  for (const UncertainParameter& u : c.uncertain) line += "," + u.target.name();
  for (const char* name : CampaignColumns::measured_names) line += std::string(",") + name;
  return line + "\n";
}

std::string campaign_row(const CampaignFlight& f) {
  std::string row = std::to_string(f.index) + "," + std::to_string(f.point);
  for (const double v : f.swept) row += "," + format_number(v);
  for (const double v : f.drawn) row += "," + format_number(v);
  for (const double v : {f.rms_position, f.max_position, f.max_tilt, f.saturation_time}) row += "," + format_number(v);
  return row + "," + std::to_string(f.steps) + "," + outcome_name(f.outcome) + "\n";
}

std::int64_t shard_begin(std::int64_t flights, std::int64_t shard, std::int64_t shards) {
  // floor(flights * shard / shards) without overflow for flights < 2^62 and shards < 2^31
  return (flights / shards) * shard + (flights % shards) * shard / shards;
}

std::vector<std::string> campaign_header(const Campaign& c) {
  std::vector<std::string> lines;
  lines.push_back("# quad_sim campaign: one row per flight (quadsmc " QUADSMC_VERSION_STRING ")");
  lines.push_back("# campaign " + hex(c.id) + ": " + std::to_string(c.flights()) + " flights, " +
                  std::to_string(c.points()) + " grid points of " + std::to_string(c.flights_per_point));
  lines.push_back("# BEGIN campaign");
  std::istringstream in(c.canonical);
  for (std::string l; std::getline(in, l);) lines.push_back("# " + l);
  lines.push_back("# END campaign");
  return lines;
}

}  // namespace quadsmc::sim
