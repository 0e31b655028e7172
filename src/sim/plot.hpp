// Renders a run's PNG figures with the gnuplot scripts of data/plots.
#pragma once

#include <string>
#include <vector>

namespace quadsmc::sim {

/// Folder of the gnuplot scripts: $QUADSMC_PLOT_DIR, else the one built in.
std::string plot_script_dir();

/// Runs each single-run script on `csv`, writing PNGs into `out_dir` (created if needed).
/// Returns the PNG paths; throws std::runtime_error naming what failed.
std::vector<std::string> render_plots(const std::string& csv, const std::string& out_dir);

}  // namespace quadsmc::sim
