// What every subcommand shares: when the progress bar shows, and the --no-plots flag.
#include "rubble/app/subcommand.hpp"

#include <unistd.h>

namespace rubble::app {

bool showProgress(bool quiet) { return !quiet && isatty(STDERR_FILENO); }

void addNoPlotsFlag(CLI::App* command, bool& no_plots, const std::string& help) {
    command->add_flag("--no-plots", no_plots, help);
    command->add_flag_callback("--no-plot", [] { throw CLI::ValidationError("--no-plot", "is spelled --no-plots"); })
        ->group("");
}

}  // namespace rubble::app
