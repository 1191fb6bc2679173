// Runs one of scripts/plots/*.py (matplotlib) with Debian's python3, for the subcommands that
// draw figures. RUBBLE_PLOTS_DIR and RUBBLE_PLOT_PYTHON override the built-in locations.
#pragma once

#include <string>
#include <vector>

namespace rubble::app {

/// Runs `python3 scripts/plots/SCRIPT ARGS...`; throws std::runtime_error naming the script if it fails.
void runPlotScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace rubble::app
