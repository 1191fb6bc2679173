// One `rubble` subcommand: its CLI11 parser and what it does once parsed (returns the exit code).
// Bad input is thrown as SceneError (exit 2); main() turns exceptions into exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace rubble::app {

struct Subcommand {
    CLI::App* cli;
    std::function<int()> execute;
};

Subcommand addRunCommand(CLI::App& app);      ///< rubble run SCENE.toml ...
Subcommand addSampleCommand(CLI::App& app);   ///< rubble sample --method ... --n N ...
Subcommand addAnalyzeCommand(CLI::App& app);  ///< rubble analyze RESULTS [--out DIR]
Subcommand addMaterialTestCommand(CLI::App& app);  ///< rubble material-test --material M --path P --out F.csv
Subcommand addMeshCommand(CLI::App& app);          ///< rubble mesh [--set building.KEY=V]... --out DIR
Subcommand addCampaignCommand(CLI::App& app);      ///< rubble campaign [--preset P] [--samples N] ... --out DIR
Subcommand addConvergenceCommand(CLI::App& app);   ///< rubble convergence SCENE --param KEY --values a,b,c ... --out DIR

/// Whether the progress bar is drawn (on stderr): stderr is a terminal, and not --quiet.
bool showProgress(bool quiet);

/// `--no-plots`, the one spelling every command uses; the old `--no-plot` is refused naming it.
void addNoPlotsFlag(CLI::App* command, bool& no_plots, const std::string& help);

}  // namespace rubble::app
