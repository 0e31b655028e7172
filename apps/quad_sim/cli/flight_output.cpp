// One flight's CSV written as every quad_sim command writes it: the provenance, the rows, the
// last line; renamed NAME.FAILED.csv when the flight diverges; its figures with --plot.
#include "cli/flight_output.hpp"

#include <cstdio>
#include <cstring>
#include <string>

#include "cli/run_command.hpp"
#include "flight/simulation.hpp"
#include "io/animation.hpp"
#include "io/output_file.hpp"
#include "io/plot.hpp"

namespace quadsmc::sim {

namespace {

// The single-run figures' titles name the vehicle, the path, the plant and the control rate;
// the rotor panel shows voltages only where the rotors are DC motors.
RunFigureLabels figure_labels(const Scenario& o) {
  const std::string& preset = o.vehicle_preset;
  const std::string vehicle = preset == "crazyflie"     ? "Crazyflie 2.x"
                              : preset == "hummingbird" ? "0.68 kg X (Hummingbird)"
                                                        : "paper vehicle";
  const std::string plant = o.plant == quadsmc::PlantModel::paper ? "paper model" : "rigid body";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%g Hz", o.control_rate);
  RunFigureLabels labels;
  labels.title = vehicle + ", " + trajectory_name(o.trajectory) + ", " + plant + ", " + rate;
  labels.voltages = o.rotors == quadsmc::RotorModel::dc_motor;
  labels.rotor_speed_max = o.vehicle.rotor.speed_max;
  labels.thrust_coeff = o.vehicle.rotor.thrust_coeff;
  return labels;
}

// "dir/name.csv" -> "dir/name.FAILED.csv"; other names get ".FAILED" appended.
std::string failed_name(const std::string& path) {
  const std::string ext = ".csv";
  if (path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0) {
    return path.substr(0, path.size() - ext.size()) + ".FAILED.csv";
  }
  return path + ".FAILED";
}

}  // namespace

int write_flight(const SimOptions& options, const std::string& command_line, const std::string& program) {
  OutputFile output;
  if (!options.run.no_output) output.open(default_output_path(options), "--out");
  std::FILE* const csv = output.file();
  RunResult result;
  if (csv != nullptr) {
    result = write_flight_csv(options, command_line, csv);
  } else {
    result = run_simulation(options.scenario, nullptr);
  }
  std::fputs(summary_text(options.scenario, result).c_str(), stderr);
  if (csv != nullptr) {
    const bool replaced = output.is_replaced_atomically();
    const std::string final_path = result.diverged && replaced ? failed_name(output.target()) : output.target();
    output.commit(final_path);
    if (!output.to_stdout()) {
      std::fprintf(stderr, "  %s %s (%lld rows)\n", result.diverged ? "rows up to the failure kept in" : "wrote",
                   final_path.c_str(), static_cast<long long>(result.summary.rows));
    }
  }
  if (result.diverged) {
    const bool lost = result.tracking_lost;
    std::fprintf(stderr, lost ? "%s: tracking lost at t = %s s: %s\n" : "%s: the flight diverged at t = %s s: %s\n",
                 program.c_str(), format_number(result.failure_time).c_str(),
                 result.failure.c_str() + (lost ? std::strlen(DivergenceMonitor<double>::tracking_lost_prefix) : 0));
    return kExitDiverged;
  }
  if (!options.run.plot_dir.empty()) {
    for (const std::string& png :
         render_plots(output.target(), options.run.plot_dir, figure_labels(options.scenario))) {
      std::fprintf(stderr, "  plotted %s\n", png.c_str());
    }
  }
  if (!options.run.animate_gif.empty()) {
    const long long frames =
        render_animation(output.target(), options.run.animate_gif, options.run.animate_speed,
                         animation_vehicle(options.scenario.vehicle, figure_labels(options.scenario).title));
    std::fprintf(stderr, "  animated %s (%lld frames)\n", options.run.animate_gif.c_str(), frames);
  }
  return kExitDone;
}

}  // namespace quadsmc::sim
