// Runs one of scripts/plots/*.py (matplotlib) with Debian's python3, for the subcommands that
// draw figures. The scripts: RUBBLE_PLOTS_DIR, else <exe dir>/../share/rubble/plots (installed), else
// the source tree's; RUBBLE_PLOT_PYTHON overrides the interpreter.
#pragma once

#include <string>
#include <vector>

namespace rubble::app {

/// Runs `python3 scripts/plots/SCRIPT ARGS...`; throws std::runtime_error naming the script if it fails.
void runPlotScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace rubble::app
