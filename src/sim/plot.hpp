// Renders a run's PNG figures with the gnuplot scripts of data/plots.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace quadsmc::sim {

/// Folder of the gnuplot scripts: $QUADSMC_PLOT_DIR, else the one built in.
std::string plot_script_dir();

/// Runs each single-run script on `csv`, writing PNGs into `out_dir` (created if needed).
/// Returns the PNG paths; throws std::runtime_error naming what failed.
std::vector<std::string> render_plots(const std::string& csv, const std::string& out_dir);

/// Creates `dir` and its parents; throws std::runtime_error naming `option`.
void make_plot_directory(const std::string& dir, const std::string& option);
/// Runs the script `name` of plot_script_dir() with the gnuplot string variables `variables`
/// (png among them); throws std::runtime_error naming what failed.
void run_plot_script(const std::string& name, const std::vector<std::pair<std::string, std::string>>& variables);

}  // namespace quadsmc::sim
