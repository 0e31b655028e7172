// Renders a run's PNG figures with the gnuplot scripts of data/plots.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "io/errors.hpp"

namespace quadsmc::sim {

/// Folder of the gnuplot scripts: $QUADSMC_PLOT_DIR, else the one built in.
std::string plot_script_dir();

/// What the single-run figures say about the run they draw.
struct RunFigureLabels {
  std::string title;           ///< e.g. "Crazyflie 2.x, circle, rigid body, 500 Hz": each figure's title names it
  bool voltages = false;       ///< the rotors are DC motors: draw their voltages, else each rotor's thrust share
  double rotor_speed_max = 0;  ///< rad/s, for the thrust share (w / w_max)^2 of rotors without voltages
  double thrust_coeff = 0;     ///< kf (N s^2): rotor thrust kf w^2 where no maximum speed is known
};

/// Runs each single-run script on `csv`, writing PNGs into `out_dir` (created if needed).
/// Returns the PNG paths; throws OutputError naming what failed.
std::vector<std::string> render_plots(const std::string& csv, const std::string& out_dir,
                                      const RunFigureLabels& labels);

/// Creates `dir` and its parents; throws OutputError naming `option`.
void make_plot_directory(const std::string& dir, const std::string& option);
/// Runs the script `name` of plot_script_dir() with the gnuplot string variables `variables`
/// (png among them); throws OutputError naming what failed.
void run_plot_script(const std::string& name, const std::vector<std::pair<std::string, std::string>>& variables);

}  // namespace quadsmc::sim
