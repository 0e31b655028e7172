// quad_sim compare [options]: the controllers side by side through one suite of scenarios
// (compare/compare.hpp).
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/run_command.hpp"
#include "compare/compare.hpp"
#include "io/arguments.hpp"
#include "io/text.hpp"

namespace quadsmc::sim {

namespace {

const OptionSyntax kCompareOptions[] = {
    {"controllers", false, "LIST"}, {"vehicles", false, "LIST"}, {"scenarios", false, "LIST"},
    {"flights", false, "N"},        {"seed", false, "N"},        {"control-rate", false, "HZ"},
    {"threads", false, "N"},        {"report", false, "DIR"},    {"animate", false, "SPEED"},
    {nullptr, false, ""},
};

std::string compare_help() {
  return "usage: quad_sim compare [--controllers LIST] [--vehicles LIST] [--scenarios LIST] [--flights N]\n"
         "                        [--seed N] [--control-rate HZ] [--threads N] [--report DIR] [--animate SPEED]\n"
         "Flies each controller, its gains designed from the vehicle, through the same scenarios on each vehicle\n"
         "(quadsmc's rigid body with first-order motors, rotor drag and inflow), and writes the report into DIR:\n"
         "compare.md and compare.csv (per vehicle, scenario and controller: RMS and largest error, overshoot and\n"
         "settling, chattering, effort, saturation, lost flights with their Wilson interval), flights.csv, and the\n"
         "figures rms_VEHICLE.png and circle_VEHICLE.png (docs/quad_sim.md). The report is the same bytes on\n"
         "every thread count.\n"
         "  --controllers LIST  comma-separated, of smc, super-twisting, geometric, pid (default: all four)\n"
         "  --vehicles LIST     of crazyflie, hummingbird (default: both)\n"
         "  --scenarios LIST    of the suite below (default: all)\n"
         "  --flights N         flights of each scenario with random inputs [1, 100000] (default 20)\n"
         "  --seed N            the draws' seed, an integer in [0, 2^64) (default 1)\n"
         "  --control-rate HZ   the controllers' rate; 1000 Hz must be a whole multiple of it (default 500)\n"
         "  --threads N         worker threads, 0 for every core [0, 1024] (default 0)\n"
         "  --report DIR        where the report goes, created if needed (default compare)\n"
         "  --animate SPEED     also circle_VEHICLE.gif: the circle of every controller, SPEED flight seconds per\n"
         "                      second of playback, 25 frames per second, in (0, 1000]\n"
         "  --help              this text\n"
         "The suite:\n" +
         compare_scenario_descriptions();
}

std::vector<std::string> list_of(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  for (char ch : text + ",") {
    if (ch == ',') {
      items.push_back(item);
      item.clear();
    } else {
      item += ch;
    }
  }
  return items;
}

}  // namespace

int compare_command(const std::vector<std::string>& args) {
  return run_command("quad_sim compare", [&] {
    const CommandLine line = parse_command_line(args, "quad_sim compare", kCompareOptions);
    if (line.help) return write_to_stdout("quad_sim compare", compare_help());
    if (!line.positional.empty()) throw UsageError("unexpected argument " + echo(line.positional[0]));
    CompareSpec spec;
    spec.controllers = compare_controller_names();
    spec.vehicles = {"crazyflie", "hummingbird"};
    spec.scenarios = compare_scenario_names();
    std::string report = "compare";
    for (const Argument& a : line.options) {
      std::int64_t whole = 0;
      double number = 0;
      if (a.name == "controllers") {
        spec.controllers = list_of(a.value);
      } else if (a.name == "vehicles") {
        spec.vehicles = list_of(a.value);
      } else if (a.name == "scenarios") {
        spec.scenarios = list_of(a.value);
      } else if (a.name == "flights") {
        if (!written_whole(a.value, 1, 100000, whole))
          throw UsageError("--flights: expected a whole number in [1, 100000], got " + echo(a.value));
        spec.flights = whole;
      } else if (a.name == "seed") {
        std::uint64_t seed = 0;
        std::size_t used = 0;
        const bool digits = !a.value.empty() && a.value.find_first_not_of("0123456789") == std::string::npos;
        try {
          seed = digits ? std::stoull(a.value, &used) : 0;
        } catch (const std::exception&) {
          used = 0;
        }
        if (!digits || used != a.value.size())
          throw UsageError("--seed: expected an integer in [0, 2^64), got " + echo(a.value));
        spec.seed = seed;
      } else if (a.name == "control-rate") {
        if (!written_number(a.value, 1, 1000, number))
          throw UsageError("--control-rate: expected a number in [1, 1000] (Hz), got " + echo(a.value));
        spec.control_rate = number;
      } else if (a.name == "threads") {
        if (!written_whole(a.value, 0, 1024, whole))
          throw UsageError("--threads: expected a whole number in [0, 1024], got " + echo(a.value));
        spec.threads = unsigned(whole);
      } else if (a.name == "animate") {
        if (!written_number(a.value, 0, 1000, number) || !(number > 0))
          throw UsageError("--animate: expected the playback speed in (0, 1000] (flight seconds per second), got " +
                           echo(a.value));
        spec.animate_speed = number;
      } else if (a.name == "report") {
        if (a.value.empty()) throw UsageError("--report: expected a directory, got an empty string");
        report = a.value;
      }
    }
    check_compare_spec(spec);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<CompareGroup> groups = run_compare(spec);
    std::size_t flights = 0;
    for (const CompareGroup& g : groups) flights += g.flights.size();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "quad_sim compare: flew %zu flights in %s s\n", flights,
                 format_number(double(std::int64_t(seconds * 10 + 0.5)) / 10).c_str());
    for (const std::string& figure : write_compare_report(spec, groups, report))
      std::fprintf(stderr, "  plotted %s\n", figure.c_str());
    std::fprintf(stderr, "  wrote %s/compare.md, compare.csv, flights.csv\n", report.c_str());
    return write_to_stdout("quad_sim compare", compare_markdown(spec, groups));
  });
}

}  // namespace quadsmc::sim
