// quad_sim's pieces: every trajectory tracks, numbers round-trip whatever the locale, and a
// CSV written by the program parses back and agrees with the model it logged.
#include <catch2/catch.hpp>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "scenario/options.hpp"
#include "support.hpp"
#include "flight/simulation.hpp"

using namespace quadsmc::sim;

namespace {

RunResult fly(const std::vector<std::string>& args) { return run_simulation(parse_options(args).scenario, nullptr); }

struct Csv {
  std::vector<std::string> comments;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::string last_line;
  double at(std::size_t row, const std::string& column) const {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (columns[c] == column) return rows[row][c];
    }
    FAIL("no column " << column);
    return 0;
  }
};

Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  REQUIRE(in.good());
  std::string line;
  while (std::getline(in, line)) {
    csv.last_line = line;
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (csv.columns.empty()) csv.comments.push_back(line);
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (csv.columns.empty()) {
      csv.columns = cells;
      continue;
    }
    REQUIRE(cells.size() == csv.columns.size());
    std::vector<double> values;
    for (const std::string& c : cells) values.push_back(parse_number(c));
    csv.rows.push_back(values);
  }
  return csv;
}

int run_quad_sim(const std::string& args) {
  const std::string command = std::string(QUAD_SIM_EXE) + " " + args + " 2>/dev/null";
  const int status = std::system(command.c_str());
  return WEXITSTATUS(status);
}

}  // namespace

TEST_CASE("Every trajectory ends with the tracking figures the core promises", "[sim]") {
  // DC rotors, paper plant, 20 s; RMS position error over t >= 5 s (6 s for the step at 1 s).
  // Bounds about twice what was measured (in the comment), so that a regression shows.
  struct Case {
    const char* traj;
    double rms_bound;      // m
    double yaw_rms_bound;  // rad
    std::vector<std::string> extra;
  };
  const std::vector<Case> cases = {
      {"hover", 6e-6, 1e-8, {}},                                                                // 2.7e-6 m, 0 rad
      {"step", 2e-5, 1e-8, {"--settle-time", "6"}},                                             // 9.2e-6 m, 1e-9 rad
      {"circle", 0.6e-3, 1.3e-7, {}},                                                           // 0.31 mm, 6.3e-8 rad
      {"helix", 0.6e-3, 1.3e-7, {}},                                                            // 0.31 mm, 6.3e-8 rad
      {"figure8", 1.8e-3, 5.5e-7, {}},                                                          // 0.87 mm, 2.7e-7 rad
      {"waypoints", 1.4e-3, 5e-6, {}},                                                          // 0.69 mm, 2.4e-6 rad
      {"circle", 4.5e-3, 3e-5, {"--plant", "rigid", "--yaw", "sinusoid"}},                      // 2.2 mm, 1.5e-5 rad
      {"circle", 0.6e-3, 1e-8, {"--rotors", "ideal"}},                                          // 0.31 mm, 1e-9 rad
      {"helix", 5e-3, 7.5e-6, {"--plant", "rigid", "--yaw", "ramp", "--control-rate", "500"}},  // 2.5 mm, 3.6e-6 rad
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"--traj", c.traj};
    args.insert(args.end(), c.extra.begin(), c.extra.end());
    const RunResult r = fly(args);
    INFO(c.traj << ": RMS " << r.summary.rms_position << " m, max " << r.summary.max_position << " m, yaw RMS "
                << r.summary.rms_yaw);
    CHECK_FALSE(r.diverged);
    CHECK(r.summary.steps == 20000);
    CHECK(r.summary.rms_position <= c.rms_bound);
    CHECK(r.summary.rms_yaw <= c.yaw_rms_bound);
  }
}

TEST_CASE("A mass error leaves the boundary layer's predicted offset, the integral surface removes it", "[sim]") {
  // At paper gains and hover, a plant 10 % heavier settles where k sat(S/Phi) = 0.1 g:
  // e_z = Phi_3 * 0.1 g / (k_3 lambda_3).
  const RunResult offset = fly({"--traj", "hover", "--mass-error", "0.1", "--duration", "30", "--settle-time", "25"});
  const quadsmc::SmcGains<double> g = quadsmc::presets::paper_gains<double>();
  const double predicted = g.boundary_layer[2] * 0.1 * 9.81 / (g.k[2] * g.lambda[2]);
  INFO("hover offset " << offset.summary.rms_position << " m, predicted " << predicted << " m");
  CHECK(offset.summary.rms_position == Approx(predicted).epsilon(0.01));
  // robust_gains(): integral on z, k_3 = 4 (the flags below), on the rigid plant
  // measured 4.9, 4.7 and 8.8 mm RMS
  const std::pair<const char*, double> errors[] = {{"-0.2", 10e-3}, {"0.2", 10e-3}, {"0.4", 18e-3}};
  for (const auto& [error, bound] : errors) {
    const RunResult r =
        fly({"--plant", "rigid", "--mass-error", error, "--integral", "0,0,2,0,0,0", "--k", "2,2,4,4,16,16"});
    INFO("mass error " << error << ": RMS " << r.summary.rms_position << " m");
    CHECK_FALSE(r.diverged);
    CHECK(r.summary.rms_position <= bound);
  }
}

TEST_CASE("Wind, disturbance torque and noise degrade tracking without breaking it", "[sim]") {
  const RunResult nominal = fly({"--plant", "rigid"});
  const RunResult wind = fly({"--plant", "rigid", "--wind", "0.3,-0.2,0"});
  const RunResult torque = fly({"--plant", "rigid", "--disturbance-torque", "0.01,0.01,0.005"});
  const RunResult noisy = fly({"--plant", "rigid", "--noise-attitude", "0.01", "--seed", "3"});
  INFO("RMS nominal " << nominal.summary.rms_position << ", wind " << wind.summary.rms_position << ", torque "
                      << torque.summary.rms_position << ", noise " << noisy.summary.rms_position);
  // measured 2.2 mm nominal; 58 mm with wind, 4.5 mm with the torque, 24 mm with the noise
  const std::pair<const RunResult*, double> degraded[] = {{&wind, 0.12}, {&torque, 9e-3}, {&noisy, 50e-3}};
  for (const auto& [r, bound] : degraded) {
    CHECK_FALSE(r->diverged);
    CHECK(r->summary.rms_position > nominal.summary.rms_position);
    CHECK(r->summary.rms_position < bound);
  }
  // the noise shows in the chattering figure
  CHECK(noisy.summary.thrust_variation_rate > 10 * nominal.summary.thrust_variation_rate);
}

// Hidden from the default run: ctest runs it as sim_numbers_in_a_comma_locale, with LOCPATH
// naming the de_DE.UTF-8 locale the comma_locale fixture made (tests/CMakeLists.txt).
TEST_CASE("Numbers parse and print the same whatever the locale", "[.][locale]") {
  REQUIRE(std::setlocale(LC_ALL, "de_DE.UTF-8") != nullptr);
  // the locale is in force: the C library itself now writes a decimal comma
  char probe[16];
  std::snprintf(probe, sizeof probe, "%.1f", 0.5);
  REQUIRE(std::string(probe) == "0,5");
  for (const double v : {0.5, -1.25e-7, 3.0, 0.1, 1e300, 6.02214076e23}) {
    CHECK(quadsmc_test::same_bits(parse_number(format_number(v)), v));
  }
  CHECK(quadsmc_test::same_bits(parse_number("0.001"), 0.001));
  CHECK(format_number(0.5) == "0.5");
  CHECK(quadsmc_test::same_bits(parse_number("+2"), 2.0));
  for (const char* bad : {"", "abc", "1,5", "0.5x", "nan", "inf", "-inf", "1e999", " 1"}) {
    INFO("'" << bad << "'");
    CHECK_THROWS_AS(parse_number(bad), std::invalid_argument);
  }
  std::setlocale(LC_ALL, "C");
}

TEST_CASE("A CSV written by quad_sim parses back and agrees with eq. (1)", "[sim][csv]") {
  const std::string path = "test_sim_circle.csv";
  std::remove(path.c_str());
  REQUIRE(run_quad_sim("--traj circle --duration 8 --out " + path) == 0);
  const Csv csv = read_csv(path);
  CHECK(csv.columns == csv_columns());
  REQUIRE(csv.rows.size() == 8001);
  CHECK(csv.last_line == "# complete: 8001 rows");
  bool has_version = false, has_command = false;
  for (const std::string& c : csv.comments) {
    has_version = has_version || c.find("quad_sim " QUADSMC_VERSION_STRING) != std::string::npos;
    has_command = has_command || c.find("# command: quad_sim --traj circle --duration 8") == 0;
  }
  CHECK(has_version);
  CHECK(has_command);

  const quadsmc::VehicleParams<double> v = quadsmc::presets::paper<double>();
  const double dt = 1e-3;
  double worst_accel = 0, worst_velocity = 0;
  for (std::size_t k = 1; k + 1 < csv.rows.size(); ++k) {
    // second difference of position against eq. (1) from the logged u and angles
    const double u = csv.at(k, "u"), theta = csv.at(k, "theta"), phi = csv.at(k, "phi");
    const double expected[3] = {-u * std::sin(theta) / v.mass, u * std::cos(theta) * std::sin(phi) / v.mass,
                                u * std::cos(theta) * std::cos(phi) / v.mass - v.gravity};
    const char* axes[3] = {"x", "y", "z"};
    const char* speeds[3] = {"vx", "vy", "vz"};
    for (int i = 0; i < 3; ++i) {
      const double fd = (csv.at(k + 1, axes[i]) - 2 * csv.at(k, axes[i]) + csv.at(k - 1, axes[i])) / (dt * dt);
      worst_accel = std::max(worst_accel, std::abs(fd - expected[i]));
      const double fv = (csv.at(k + 1, axes[i]) - csv.at(k - 1, axes[i])) / (2 * dt);
      worst_velocity = std::max(worst_velocity, std::abs(fv - csv.at(k, speeds[i])));
    }
  }
  INFO("worst acceleration mismatch " << worst_accel << " m/s^2, velocity " << worst_velocity << " m/s");
  // O(dt^2) of the differences; a wrong sign or a missing cos would show as ~0.1-10 m/s^2
  CHECK(worst_accel < 0.05);
  CHECK(worst_velocity < 1e-3);
  // the surface column is S = edot + lambda e with the logged reference (x channel, lambda_1 = 3),
  // at control ticks where the setpoint is fresh
  const double lambda_x = quadsmc::presets::paper_gains<double>().lambda[0];
  const double e = csv.at(4000, "x_ref") - csv.at(4000, "x");
  const quadsmc::Setpoint<double> sp = [] {
    quadsmc::Reference<double> r;
    return r(4.0);
  }();
  CHECK(csv.at(4000, "S_x") == Approx((sp.velocity[0] - csv.at(4000, "vx")) + lambda_x * e).margin(1e-9));
}

TEST_CASE("The header's parameters, fed back through --config, fly the same run", "[sim][csv]") {
  // the paper's vehicle with its DC motors, and the presets with first-order motors, whose DC
  // fields the header records as 0
  const std::string flights[] = {
      "--traj waypoints --plant rigid --yaw ramp --yaw-rate 0.2 --duration 3 --noise-attitude 0.002 --seed 9 "
      "--mass-error 0.1 --lambda 3,3,3,5,8,8",
      "--vehicle crazyflie --design-gains --control-rate 500 --duration 2 --mass-error 0.2",
      "--vehicle hummingbird --design-gains --control-rate 100 --traj step --duration 2"};
  const std::string flight = GENERATE_REF(from_range(std::begin(flights), std::end(flights)));
  INFO(flight);
  const std::string first = "test_sim_reproduce_a.csv", second = "test_sim_reproduce_b.csv";
  REQUIRE(run_quad_sim(flight + " --out " + first) == 0);
  const Csv a = read_csv(first);
  std::ofstream config("test_sim_reproduce.toml");
  bool inside = false;
  for (const std::string& c : a.comments) {
    if (c == "# END parameters") inside = false;
    if (inside) config << c.substr(2) << "\n";
    if (c == "# BEGIN parameters") inside = true;
  }
  config.close();
  REQUIRE(run_quad_sim("--config test_sim_reproduce.toml --out " + second) == 0);
  const Csv b = read_csv(second);
  REQUIRE(a.rows.size() == b.rows.size());
  CHECK(a.rows == b.rows);
}
