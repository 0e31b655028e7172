#include "scenario/options.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <toml++/toml.h>

#include "io/arguments.hpp"
#include "scenario/option_table.hpp"

namespace quadsmc::sim {

namespace {

constexpr std::size_t kMaxConfigBytes = 1 << 20;

const Option* find_option(const std::string& name) {
  for (const Option* o = option_table_begin(); o != option_table_end(); ++o) {
    if (name == o->name) return o;
  }
  return nullptr;
}

const Option* find_key(const std::string& section, const std::string& key) {
  for (const Option* o = option_table_begin(); o != option_table_end(); ++o) {
    if (section == o->section && key == o->key) return o;
  }
  return nullptr;
}

void apply(SimOptions& s, const Option& o, const std::string& value, const std::string& where) {
  try {
    o.set(s, value, o);
  } catch (const std::invalid_argument& e) {
    throw UsageError(where + e.what());
  }
}

// The TOML type a value has, as a message names it.
const char* type_name(const toml::node& node) {
  if (node.is_string()) return "a string";
  if (node.is_integer()) return "an integer";
  if (node.is_floating_point()) return "a floating-point number";
  if (node.is_boolean()) return "a boolean";
  if (node.is_array()) return "an array";
  if (node.is_table()) return "a table";
  return "a date or time";
}

bool numbers_only(const toml::array& a) {
  for (const toml::node& e : a) {
    if (!e.is_number()) return false;
  }
  return true;
}

// Every value must have its option's type: a number is not "1.0", a flag is not "false", a
// vector is an array, not "0,0,2".
void check_type(const Option& o, const toml::node& node, const std::string& where) {
  bool ok = false;
  std::string expected;
  switch (o.kind) {
    case ValueKind::number:
      ok = node.is_number();
      expected = "a number";
      break;
    case ValueKind::integer:
      ok = node.is_integer();
      expected = "a whole number (an integer)";
      break;
    case ValueKind::boolean:
      ok = node.is_boolean();
      expected = "true or false (a boolean)";
      break;
    case ValueKind::text:
      ok = node.is_string();
      expected = std::string("a string (") + o.metavar + ")";
      break;
    case ValueKind::numbers:
      ok = node.is_array() && numbers_only(*node.as_array());
      expected = std::string("an array of numbers [") + o.metavar + "]";
      break;
    case ValueKind::points:
      ok = node.is_array() && node.as_array()->size() > 0;
      if (ok) {
        for (const toml::node& p : *node.as_array()) ok = ok && p.is_array() && numbers_only(*p.as_array());
      }
      expected = "an array of points [[x, y, z], ...]";
      break;
  }
  if (!ok) throw UsageError(where + "expected " + expected + ", got " + type_name(node));
}

// TOML scalar or array as the text the command line would give.
std::string toml_text(const toml::node& node, const std::string& where) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) return f->get() > 0 ? "inf" : (f->get() < 0 ? "-inf" : "nan");
    return format_number(f->get());
  }
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = node.as_array()) {
    std::string text;
    for (const toml::node& element : *a) {
      if (element.is_array()) {  // waypoints as [[x, y, z], ...]
        text += (text.empty() ? "" : ";") + toml_text(element, where);
      } else {
        text += (text.empty() ? "" : ",") + toml_text(element, where);
      }
    }
    return text;
  }
  throw UsageError(where + "unsupported value type");
}

void read_config_file(SimOptions& s, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("--config: cannot read " + path + ": " + std::strerror(errno));
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw UsageError("--config: cannot read " + path);
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes) {
    throw UsageError("--config: " + path + " is larger than " + std::to_string(kMaxConfigBytes) +
                     " bytes: not a parameter file");
  }
  apply_config_text(s, text, path);
}

// The file named by --config (given once, wherever it stands), read first so that the command
// line overrides it.
// The command line's grammar (io/arguments.hpp): the option table's options, --config and
// --version.
const OptionSyntax* command_line_syntax() {
  static const std::vector<OptionSyntax> syntax = [] {
    std::vector<OptionSyntax> all;
    for (const Option* o = option_table_begin(); o != option_table_end(); ++o)
      all.push_back({o->name, o->flag, o->metavar});
    all.push_back({"config", false, "FILE"});
    all.push_back({"version", true, ""});
    all.push_back({nullptr, false, ""});
    return all;
  }();
  return syntax.data();
}

}  // namespace

void apply_config_text(SimOptions& s, const std::string& text, const std::string& path) {
  apply_config_text(s, text, path, "");
}

void apply_config_text(SimOptions& s, const std::string& text, const std::string& path,
                       const std::string& skip_section) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& begin = e.source().begin;
    std::ostringstream m;
    m << "--config: " << path;
    if (begin.line > 0) m << ":" << begin.line << ":" << begin.column;
    m << ": " << e.description();
    throw UsageError(m.str());
  }
  // the vehicle preset first, so that the vehicle's fields override it wherever they stand
  if (const toml::node* preset = root.at_path("vehicle.preset").node()) {
    const Option* option = find_key("vehicle", "preset");
    const std::string where =
        "--config: " + path + ":" + std::to_string(preset->source().begin.line) + ": vehicle.preset: ";
    check_type(*option, *preset, where);
    apply(s, *option, toml_text(*preset, where), where);
  }
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (!skip_section.empty() && section == skip_section) continue;
    const auto line_of = [&](const toml::node& n) {
      return path + ":" + std::to_string(n.source().begin.line) + ":" + std::to_string(n.source().begin.column) + ": ";
    };
    const toml::table* table = section_node.as_table();
    if (table == nullptr) {
      throw UsageError("--config: " + line_of(section_node) + "'" + section +
                       "' must be a table ([scenario], [plant], [vehicle], [gains], [controller], [noise], [output])");
    }
    for (const auto& [key, node] : *table) {
      const Option* option = find_key(section, std::string(key.str()));
      const std::string where = "--config: " + line_of(node) + section + "." + std::string(key.str()) + ": ";
      if (option == nullptr) throw UsageError(where + "unknown key (see quad_sim --help for the keys)");
      if (section == "vehicle" && key.str() == "preset") continue;  // applied above
      check_type(*option, node, where);
      apply(s, *option, toml_text(node, where), where);
    }
  }
}

std::string default_output_path(const SimOptions& o) {
  if (!o.run.out.empty()) return o.run.out;
  return "quad_sim_" + trajectory_name(o.scenario.trajectory) + (o.batch.flights > 0 ? "_batch.csv" : ".csv");
}

SimOptions parse_options(const std::vector<std::string>& args) {
  const CommandLine line = parse_command_line(args, "quad_sim", command_line_syntax());
  if (!line.positional.empty()) {
    throw UsageError("unexpected argument " + echo(line.positional.front()) +
                     " (options start with --; see quad_sim --help)");
  }
  SimOptions s;
  s.run.help = line.help;
  // the parameter file first, then the vehicle preset, so that the vehicle's fields and every
  // other option override them wherever they stand
  if (const Argument* config = line.find("config")) {
    if (config->value.empty()) throw UsageError("--config: expected a file path, got an empty string");
    s.run.config_file = config->value;
    read_config_file(s, s.run.config_file);
  }
  if (const Argument* vehicle = line.find("vehicle")) apply(s, *find_option("vehicle"), vehicle->value, "--vehicle: ");
  for (const Argument& a : line.options) {
    if (a.name == "config" || a.name == "vehicle") continue;  // applied above
    if (a.name == "version") {
      s.run.version = true;
      continue;
    }
    const Option& o = *find_option(a.name);
    apply(s, o, o.flag && !a.has_value ? "true" : a.value, "--" + a.name + ": ");
  }
  finish_scenario(s.scenario);
  return s;
}

void finish_scenario(Scenario& s) {
  if (!(s.control_rate > 0)) s.control_rate = 1.0 / s.dt;
  const bool paper_vehicle = s.vehicle_preset == "paper";
  if (!s.plant_set) s.plant = paper_vehicle ? PlantModel::paper : PlantModel::rigid_body;
  if (!s.rotors_set) s.rotors = s.vehicle.rotor.model;
  if (s.design_gains) {
    DesignSpec<double> spec;
    spec.control_rate = s.control_rate;
    spec.budget = s.budget;
    spec.algorithm = s.controller.gains.algorithm;  // --law: the gains are designed for it
    // a vehicle that is not valid is named by check_scenario; one that is gets the design's rules
    if (validate(s.vehicle) == nullptr) {
      if (const char* e = design_problem(s.vehicle, spec)) throw UsageError(std::string("--design-gains: ") + e);
    }
    const SmcLimits<double> limits = s.controller.limits;
    const double max_integral = s.controller.limits.max_integral_accel;
    const bool jerk_feedforward = s.geometric.jerk_feedforward;
    s.geometric = design_geometric(s.vehicle, spec);
    s.pid = design_pid(s.vehicle, spec).gains;
    s.geometric.jerk_feedforward = jerk_feedforward;
    s.controller = design_config(s.vehicle, spec);
    const double designed_integral = s.controller.limits.max_integral_accel;
    s.controller.limits = limits;  // the safety limits stay the user's, the integral bound is the design's
    s.controller.limits.max_integral_accel = designed_integral > max_integral ? designed_integral : max_integral;
  } else if (!paper_vehicle && !s.extraction_set) {
    s.controller.extraction = AttitudeExtraction::rigid_body;
  }
  if (!s.extraction_set && !s.design_gains) s.controller.extraction = extraction_for(s.plant);
}

std::vector<std::string> describe_options(const SimOptions& s) {
  std::vector<std::string> lines;
  std::string section;
  for (const Option* o = option_table_begin(); o != option_table_end(); ++o) {
    if (o->section != section) {
      section = o->section;
      lines.push_back("[" + section + "]");
    }
    const std::string value = o->get(s, *o);
    // unset options (--plot) and how-to-run ones (--threads) are left out
    if (!value.empty() && o->recorded) lines.push_back(std::string(o->key) + " = " + value);
  }
  return lines;
}

std::string help_text() {
  std::ostringstream h;
  h << "usage: quad_sim [--traj circle] [options]\n"
       "       quad_sim campaign FILE [--shard I/K] [--threads N] [--out PATH] [--resume] [--progress] [--flight J]\n"
       "       quad_sim merge [--out MERGED.csv] [--report DIR] SHARD...\n"
       "       quad_sim compare [--controllers LIST] [--vehicles LIST] [--scenarios LIST] [--report DIR] ...\n"
       "Simulates the sliding-mode control of a quadrotor (Zeghlache's controller; the paper's vehicle\n"
       "by default) and writes the trajectory as CSV. Numbers use '.' as decimal point whatever the\n"
       "locale. A campaign file is a parameter file with a [campaign] table (docs/campaigns.md);\n"
       "quad_sim compare --help says how the controllers are compared.\n\n"
       "  --help                 this text\n"
       "  --version              program and library version\n"
       "  --config FILE          TOML parameter file ([section] key = value, keys below);\n"
       "                         options on the command line override it\n";
  const SimOptions defaults = parse_options({});
  std::string section;
  for (const Option* o = option_table_begin(); o != option_table_end(); ++o) {
    if (o->section != section) {
      section = o->section;
      h << "\n [" << section << "]\n";
    }
    std::string left = std::string("  --") + o->name + (o->flag ? "" : std::string(" ") + o->metavar);
    if (left.size() < 25)
      left.resize(25, ' ');
    else
      left += "\n" + std::string(25, ' ');
    h << left << o->help;
    if (o->range != nullptr) {
      const bool vector = std::strchr(o->metavar, ',') != nullptr;
      h << (vector ? ", each in " : " ") << range_text(*o->range);
    }
    if (*o->unit) h << " (" << o->unit << ")";
    const std::string value = o->get(defaults, *o);
    h << "\n"
      << std::string(25, ' ') << "default " << (value.empty() ? "none" : value) << "; file key " << o->section << "."
      << o->key << "\n";
  }
  h << "\nEach option at most once; options on the command line override the --config file.\n"
       "Output: a regular file is written as OUT.partial and renamed when complete; a device, FIFO or\n"
       "/dev/stdout is written directly; a symbolic link is followed; a read-only file is refused.\n"
       "Exit status: 0 done, 2 bad input, 3 the flight diverged (rows kept in *.FAILED.csv), 1 other\n"
       "errors (writing the output), 128 + N after signal N (INT, TERM, HUP, PIPE: the temporary is\n"
       "removed; a batch keeps its finished flights in OUT.partial for --resume).\n";
  return h.str();
}

}  // namespace quadsmc::sim
