#include "compare/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "campaign/statistics.hpp"
#include "quadsmc/sim/random.hpp"
#include "scenario/checks.hpp"
#include "engine/ordered_pool.hpp"
#include "flight/simulation.hpp"
#include "io/animation.hpp"
#include "io/errors.hpp"
#include "io/output_file.hpp"
#include "io/plot.hpp"
#include "io/text.hpp"

namespace quadsmc::sim {

namespace {

const std::vector<std::string> kCircle = {"--traj", "circle", "--rate", "1.2566370614359172", "--duration", "25"};

struct SuiteScenario {
  std::string name, what;
  bool random;                    // draws per flight: flown `flights` times; else once
  std::vector<std::string> args;  // quad_sim options
};

std::vector<std::string> with_circle(std::vector<std::string> args) {
  args.insert(args.begin(), kCircle.begin(), kCircle.end());
  return args;
}

// The suite, in its default order. Each flight starts in hover on the reference's first point.
const std::vector<SuiteScenario>& suite() {
  static const std::vector<SuiteScenario> s = {
      {"hover",
       "hover at (0, 0, 1) from offsets of up to 0.1 m per axis and 0.2 rad of roll, 10 s",
       true,
       {"--traj", "hover", "--center", "0,0,1", "--duration", "10"}},
      {"step",
       "a 1 m step in x at t = 1 s, 8 s: overshoot, and time after the step to stay within 5 cm",
       false,
       {"--traj", "step", "--center", "0,0,1", "--step-offset", "1,0,0", "--step-time", "1", "--duration", "8",
        "--settle-time", "1"}},
      {"circle", "the 1 m circle at 0.2 Hz from hover at its start, 25 s", false, kCircle},
      {"figure8",
       "a figure-8 of 1 m half-width at 0.1 Hz from hover at its start, 25 s",
       false,
       {"--traj", "figure8", "--rate", "0.6283185307179586", "--duration", "25"}},
      {"waypoints",
       "quad_sim's five waypoints, 4 s per segment, 20 s",
       false,
       {"--traj", "waypoints", "--duration", "20"}},
      {"wind", "the circle in a steady 2 m/s wind from a random horizontal direction", true, kCircle},
      {"mass", "the circle with the plant's mass off by a uniform draw in [-30 %, +30 %]", true, kCircle},
      {"inertia", "the circle with the plant's inertia off by a uniform draw in [-30 %, +30 %]", true, kCircle},
      {"noise",
       "the circle with measurement noise (standard deviations: 5 mm, 2 cm/s, 5 mrad, 0.05 rad/s), "
       "seeded per flight",
       true, kCircle},
      {"rotor-drag", "the circle with twice the rotor drag the controller assumes", false,
       with_circle({"--rotor-drag-error", "1"})},
      {"rotor-loss", "the circle with rotor 1 giving 20 % less thrust than the controller expects", false,
       with_circle({"--rotor-thrust-loss", "0.2,0,0,0"})},
  };
  return s;
}

struct SuiteController {
  std::string name;
  std::vector<std::string> args;
};
const std::vector<SuiteController>& controllers() {
  static const std::vector<SuiteController> c = {
      {"smc", {}},
      {"super-twisting", {"--law", "super-twisting"}},
      {"geometric", {"--controller", "geometric"}},
      {"pid", {"--controller", "pid"}},
  };
  return c;
}

const std::vector<std::string>& vehicle_names() {
  static const std::vector<std::string> v = {"crazyflie", "hummingbird"};
  return v;
}

template <class T>
std::size_t index_of(const std::vector<T>& list, const std::string& name) {
  for (std::size_t i = 0; i < list.size(); ++i) {
    if constexpr (std::is_same_v<T, std::string>) {
      if (list[i] == name) return i;
    } else {
      if (list[i].name == name) return i;
    }
  }
  return list.size();
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::vector<std::string> names_of_suite() {
  std::vector<std::string> n;
  for (const SuiteScenario& s : suite()) n.push_back(s.name);
  return n;
}

// A flight's random inputs: from the seed, the vehicle, the scenario and the flight only (the
// positions in the lists compare knows, not in the spec), so that every controller, and any
// subset of the suite, meets the same draws.
Random draws_of(const CompareSpec& spec, std::size_t vehicle, std::size_t scenario, std::int64_t flight) {
  const std::uint64_t stream = (std::uint64_t(vehicle) * 64u + std::uint64_t(scenario)) << 32 | std::uint64_t(flight);
  return Random(splitmix64(spec.seed, stream));
}

double step_time_of(const Scenario& s) { return s.trajectory == TrajectoryKind::step ? s.path.step_time : 0.0; }

CompareFlight fly(const Scenario& s) {
  const RunResult r = run_simulation(s, nullptr);
  CompareFlight f;
  f.lost = r.diverged || r.tracking_lost;
  const Summary& m = r.summary;
  f.rms = m.rms_position;
  f.max_error = m.max_position;
  f.overshoot = m.overshoot;
  f.settle = std::max(0.0, m.last_time_outside_5cm - step_time_of(s));
  f.chattering = m.thrust_variation_rate;
  f.effort = m.rms_torque;
  f.saturation = m.saturation_time;
  return f;
}

// The figures of a group's flights that were not lost.
struct GroupFigures {
  std::int64_t flights = 0, lost = 0;
  double lost_low = 0, lost_high = 0;
  std::vector<double> rms, max_error, overshoot, settle, chattering, effort;
  double saturation_mean = 0;
};

GroupFigures figures_of(const CompareGroup& g) {
  GroupFigures f;
  f.flights = std::int64_t(g.flights.size());
  double saturation = 0;
  for (const CompareFlight& c : g.flights) {
    if (c.lost) {
      ++f.lost;
      continue;
    }
    f.rms.push_back(c.rms);
    f.max_error.push_back(c.max_error);
    f.overshoot.push_back(c.overshoot);
    f.settle.push_back(c.settle);
    f.chattering.push_back(c.chattering);
    f.effort.push_back(c.effort);
    saturation += c.saturation;
  }
  for (std::vector<double>* v : {&f.rms, &f.max_error, &f.overshoot, &f.settle, &f.chattering, &f.effort})
    std::sort(v->begin(), v->end());
  const auto [low, high] = wilson_interval(f.lost, f.flights);
  f.lost_low = low;
  f.lost_high = high;
  const std::size_t flown = f.rms.size();
  f.saturation_mean = flown > 0 ? saturation / double(flown) : 0.0;
  return f;
}

// A percentile of the flown flights' values, or "" when none was flown.
std::string pct(const std::vector<double>& sorted, double p) {
  return sorted.empty() ? std::string() : format_number(percentile(sorted, p));
}

std::string fixed(double value, int decimals) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// A Markdown cell: the median of the flown flights, scaled, and with `with_max_and_lost` the
// largest in brackets and the lost flights with the Wilson interval of their rate.
std::string cell(const GroupFigures& f, const std::vector<double>& sorted, double scale, int decimals,
                 bool with_max_and_lost) {
  std::string c;
  if (!sorted.empty()) {
    c = fixed(percentile(sorted, 50) * scale, decimals);
    if (with_max_and_lost && sorted.size() > 1) c += " [" + fixed(sorted.back() * scale, decimals) + "]";
  }
  if (with_max_and_lost && f.lost > 0) {
    c += (c.empty() ? "" : ", ") + std::string("lost ") + std::to_string(f.lost) + "/" + std::to_string(f.flights) +
         " (" + fixed(100 * f.lost_low, 0) + "-" + fixed(100 * f.lost_high, 0) + " %)";
  }
  return c.empty() ? "-" : c;
}

std::string vehicle_title(const std::string& vehicle) {
  return vehicle == "crazyflie" ? "Crazyflie 2.x (27 g)" : vehicle == "hummingbird" ? "Hummingbird (0.68 kg)" : vehicle;
}

void write_text(const std::string& path, const std::string& text) { write_whole_file(path, text, "--report"); }

}  // namespace

const std::vector<std::string>& compare_controller_names() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> names;
    for (const SuiteController& c : controllers()) names.push_back(c.name);
    return names;
  }();
  return n;
}

const std::vector<std::string>& compare_scenario_names() {
  static const std::vector<std::string> n = names_of_suite();
  return n;
}

std::string compare_scenario_descriptions() {
  std::string text;
  for (const SuiteScenario& s : suite()) {
    text += "    " + s.name + std::string(12 - std::min<std::size_t>(11, s.name.size()), ' ') + s.what +
            (s.random ? " (--flights draws)" : "") + "\n";
  }
  return text;
}

void check_compare_spec(const CompareSpec& spec) {
  const auto check = [](const std::vector<std::string>& given, const std::vector<std::string>& known,
                        const char* option) {
    if (given.empty()) throw UsageError(std::string("--") + option + ": expected at least one of " + joined(known));
    for (std::size_t i = 0; i < given.size(); ++i) {
      if (index_of(known, given[i]) == known.size())
        throw UsageError(std::string("--") + option + ": " + echo(given[i]) + " is not one of " + joined(known));
      for (std::size_t j = 0; j < i; ++j) {
        if (given[j] == given[i]) throw UsageError(std::string("--") + option + ": " + given[i] + " is named twice");
      }
    }
  };
  check(spec.controllers, compare_controller_names(), "controllers");
  check(spec.vehicles, vehicle_names(), "vehicles");
  check(spec.scenarios, compare_scenario_names(), "scenarios");
  if (spec.flights < 1 || spec.flights > 100000) throw UsageError("--flights: expected a whole number in [1, 100000]");
}

Scenario compare_scenario(const CompareSpec& spec, const std::string& vehicle, const std::string& controller,
                          const std::string& scenario, std::int64_t flight) {
  const std::size_t v = index_of(vehicle_names(), vehicle), c = index_of(controllers(), controller),
                    k = index_of(suite(), scenario);
  if (v == vehicle_names().size() || c == controllers().size() || k == suite().size())
    throw UsageError("compare: unknown vehicle, controller or scenario");
  std::vector<std::string> args = {
      "--vehicle", vehicle, "--plant", "rigid", "--control-rate", format_number(spec.control_rate), "--design-gains"};
  args.insert(args.end(), controllers()[c].args.begin(), controllers()[c].args.end());
  args.insert(args.end(), suite()[k].args.begin(), suite()[k].args.end());
  Scenario s = parse_options(args).scenario;
  s.initial_position = reference_at(s, 0.0).position;  // from hover on the reference's start
  if (!suite()[k].random) return s;
  Random draw = draws_of(spec, v, k, flight);
  if (scenario == "hover") {
    for (int i = 0; i < 3; ++i) s.initial_position[i] += draw.uniform(-0.1, 0.1);
    s.initial_attitude[2] = draw.uniform(-0.2, 0.2);  // roll
  } else if (scenario == "wind") {
    const double heading = draw.uniform(0.0, 6.283185307179586);
    s.wind_velocity = Vec3(2 * std::cos(heading), 2 * std::sin(heading), 0);
  } else if (scenario == "mass") {
    s.mass_error = draw.uniform(-0.3, 0.3);
  } else if (scenario == "inertia") {
    s.inertia_error = draw.uniform(-0.3, 0.3);
  } else if (scenario == "noise") {
    s.noise_position = 0.005;
    s.noise_velocity = 0.02;
    s.noise_attitude = 0.005;
    s.noise_rates = 0.05;
    s.seed = splitmix64(std::uint64_t(draw.uniform() * 0x1.0p53), 0);
  }
  return s;
}

std::vector<CompareGroup> run_compare(const CompareSpec& spec) {
  check_compare_spec(spec);
  struct Job {
    std::size_t group;
    std::int64_t flight;
  };
  std::vector<CompareGroup> groups;
  std::vector<Job> jobs;
  for (const std::string& vehicle : spec.vehicles) {
    for (const std::string& scenario : spec.scenarios) {
      const bool random = suite()[index_of(suite(), scenario)].random;
      for (const std::string& controller : spec.controllers) {
        for (std::int64_t j = 0; j < (random ? spec.flights : 1); ++j) jobs.push_back({groups.size(), j});
        groups.push_back({vehicle, scenario, controller, {}});
      }
    }
  }
  // every scenario checked before anything flies: a refusal names its group
  std::vector<Scenario> scenarios(jobs.size());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const CompareGroup& g = groups[jobs[i].group];
    try {
      scenarios[i] = compare_scenario(spec, g.vehicle, g.controller, g.scenario, jobs[i].flight);
      check_scenario(scenarios[i]);
    } catch (const UsageError& e) {
      throw UsageError(g.vehicle + ", " + g.scenario + ", " + g.controller + ": " + e.what());
    }
  }
  ordered_parallel_for(
      std::int64_t(0), std::int64_t(jobs.size()), spec.threads,
      [&](std::int64_t i) { return std::make_pair(jobs[std::size_t(i)].group, fly(scenarios[std::size_t(i)])); },
      [&](std::pair<std::size_t, CompareFlight> done) { groups[done.first].flights.push_back(done.second); });
  return groups;
}

std::string compare_csv(const std::vector<CompareGroup>& groups) {
  std::ostringstream out;
  out << "vehicle,scenario,controller,flights,lost,lost_low,lost_high,rms_median,rms_p90,rms_max,max_error_median,"
         "max_error_max,overshoot_median,settle_median,chattering_median,effort_median,saturation_mean\n";
  for (const CompareGroup& g : groups) {
    const GroupFigures f = figures_of(g);
    out << g.vehicle << ',' << g.scenario << ',' << g.controller << ',' << f.flights << ',' << f.lost << ','
        << format_number(f.lost_low) << ',' << format_number(f.lost_high) << ',' << pct(f.rms, 50) << ','
        << pct(f.rms, 90) << ',' << pct(f.rms, 100) << ',' << pct(f.max_error, 50) << ',' << pct(f.max_error, 100)
        << ',' << pct(f.overshoot, 50) << ',' << pct(f.settle, 50) << ',' << pct(f.chattering, 50) << ','
        << pct(f.effort, 50) << ',' << (f.rms.empty() ? std::string() : format_number(f.saturation_mean)) << '\n';
  }
  return out.str();
}

std::string compare_flights_csv(const std::vector<CompareGroup>& groups) {
  std::ostringstream out;
  out << "vehicle,scenario,controller,flight,rms_position,max_position,overshoot,settle,chattering,effort,"
         "saturation_time,lost\n";
  for (const CompareGroup& g : groups) {
    for (std::size_t j = 0; j < g.flights.size(); ++j) {
      const CompareFlight& c = g.flights[j];
      out << g.vehicle << ',' << g.scenario << ',' << g.controller << ',' << j << ',' << format_number(c.rms) << ','
          << format_number(c.max_error) << ',' << format_number(c.overshoot) << ',' << format_number(c.settle) << ','
          << format_number(c.chattering) << ',' << format_number(c.effort) << ',' << format_number(c.saturation) << ','
          << (c.lost ? "lost" : "ok") << '\n';
    }
  }
  return out.str();
}

std::string compare_markdown(const CompareSpec& spec, const std::vector<CompareGroup>& groups) {
  std::ostringstream md;
  md << "# quad_sim compare\n\n"
     << "Controllers " << joined(spec.controllers) << ", each with its gains designed from the vehicle for "
     << format_number(spec.control_rate) << " Hz; quadsmc's rigid body with first-order motors, rotor drag and "
     << "inflow; " << spec.flights << " flights per scenario with random inputs, seed " << spec.seed
     << ". Medians over the flights that were not lost, the largest in brackets; a lost flight (diverged or out of "
        "the tracking envelope) is counted with the 95 % Wilson interval of the rate.\n";
  const auto group_at = [&](const std::string& v, const std::string& s, const std::string& c) -> const CompareGroup& {
    for (const CompareGroup& g : groups) {
      if (g.vehicle == v && g.scenario == s && g.controller == c) return g;
    }
    throw std::logic_error("compare: group not flown");
  };
  const auto header = [&](const std::string& first) {
    md << "\n| " << first << " |";
    for (const std::string& c : spec.controllers) md << ' ' << c << " |";
    md << "\n| --- |";
    for (std::size_t i = 0; i < spec.controllers.size(); ++i) md << " --- |";
    md << '\n';
  };
  for (const std::string& v : spec.vehicles) {
    md << "\n## " << vehicle_title(v) << "\n\nRMS position error over t >= 5 s (mm):\n";
    header("scenario");
    for (const std::string& s : spec.scenarios) {
      if (s == "step") continue;
      md << "| " << s << " |";
      for (const std::string& c : spec.controllers) {
        const GroupFigures f = figures_of(group_at(v, s, c));
        md << ' ' << cell(f, f.rms, 1e3, 2, true) << " |";
      }
      md << '\n';
    }
    md << "\nLargest position error over t >= 5 s (mm) and total variation of the thrust per second "
          "(chattering, N/s), medians:\n";
    header("scenario");
    for (const std::string& s : spec.scenarios) {
      if (s == "step") continue;  // its largest error is the step
      md << "| " << s << " |";
      for (const std::string& c : spec.controllers) {
        const GroupFigures f = figures_of(group_at(v, s, c));
        md << ' ' << cell(f, f.max_error, 1e3, 1, false) << "; " << cell(f, f.chattering, 1, 3, false) << " |";
      }
      md << '\n';
    }
    if (std::find(spec.scenarios.begin(), spec.scenarios.end(), "step") != spec.scenarios.end()) {
      md << "\nThe 1 m step: overshoot (mm); time after the step to stay within 5 cm (s); RMS torque (mN m); "
            "chattering (N/s):\n";
      header("");
      md << "| step |";
      for (const std::string& c : spec.controllers) {
        const GroupFigures f = figures_of(group_at(v, "step", c));
        md << ' ' << cell(f, f.overshoot, 1e3, 1, false) << "; " << cell(f, f.settle, 1, 2, false) << "; "
           << cell(f, f.effort, 1e3, 3, false) << "; " << cell(f, f.chattering, 1, 3, false) << " |";
      }
      md << '\n';
    }
  }
  md << "\nThe scenarios:\n\n";
  for (const std::string& s : spec.scenarios) {
    const SuiteScenario& d = suite()[index_of(suite(), s)];
    md << "- " << d.name << ": " << d.what << (d.random ? "" : " (one flight)") << "\n";
  }
  return md.str();
}

std::vector<std::string> write_compare_report(const CompareSpec& spec, const std::vector<CompareGroup>& groups,
                                              const std::string& dir) {
  make_plot_directory(dir, "--report");
  write_text(dir + "/compare.csv", compare_csv(groups));
  write_text(dir + "/flights.csv", compare_flights_csv(groups));
  write_text(dir + "/compare.md", compare_markdown(spec, groups));
  std::vector<std::string> figures;
  for (const std::string& v : spec.vehicles) {
    // median RMS error (mm) per scenario and controller; a group with every flight lost has none
    std::ostringstream bars;
    bars << "scenario";
    for (const std::string& c : spec.controllers) bars << ',' << c;
    bars << '\n';
    for (const std::string& s : spec.scenarios) {
      if (s == "step") continue;
      bars << s;
      for (const std::string& c : spec.controllers) {
        for (const CompareGroup& g : groups) {
          if (g.vehicle != v || g.scenario != s || g.controller != c) continue;
          const GroupFigures f = figures_of(g);
          bars << ',' << (f.rms.empty() ? std::string("NaN") : format_number(percentile(f.rms, 50) * 1e3));
        }
      }
      bars << '\n';
    }
    write_text(dir + "/bars_" + v + ".csv", bars.str());
    run_plot_script("compare_bars.gp", {{"csv", dir + "/bars_" + v + ".csv"},
                                        {"png", dir + "/rms_" + v + ".png"},
                                        {"vehicle", vehicle_title(v)},
                                        {"controllers", std::to_string(spec.controllers.size())}});
    figures.push_back(dir + "/rms_" + v + ".png");
    // the circle of every controller, overlaid
    std::string files, titles;
    for (const std::string& c : spec.controllers) {
      const std::string path = dir + "/circle_" + v + "_" + c + ".csv";
      OutputFile f;
      f.open(path, "--report");
      std::string columns;
      for (const std::string& name : csv_columns()) columns += (columns.empty() ? "" : ",") + name;
      f.write(columns + "\n");
      run_simulation(compare_scenario(spec, v, c, "circle", 0), f.file(), 10);
      f.commit(f.target());
      files += (files.empty() ? "" : " ") + path;
      titles += (titles.empty() ? "" : " ") + c;
    }
    run_plot_script(
        "compare_overlay.gp",
        {{"files", files}, {"titles", titles}, {"png", dir + "/circle_" + v + ".png"}, {"vehicle", vehicle_title(v)}});
    figures.push_back(dir + "/circle_" + v + ".png");
    if (spec.animate_speed > 0) {
      const Scenario s = compare_scenario(spec, v, spec.controllers.front(), "circle", 0);
      const AnimationVehicle drawn =
          animation_vehicle(s.vehicle, vehicle_title(v) + ", the circle from hover at its start, every controller");
      std::vector<std::string> csvs;
      for (const std::string& c : spec.controllers) csvs.push_back(dir + "/circle_" + v + "_" + c + ".csv");
      render_comparison_animation(csvs, spec.controllers, dir + "/circle_" + v + ".gif", spec.animate_speed, drawn);
      figures.push_back(dir + "/circle_" + v + ".gif");
    }
  }
  return figures;
}

}  // namespace quadsmc::sim
