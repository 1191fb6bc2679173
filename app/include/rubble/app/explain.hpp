// `rubble run --explain`: what a scene gets (stages, engines, workspaces, critical steps) and what
// each engine costs per step, from a short trial of the scene and from its last run when one exists.
#pragma once

#include "rubble/app/scene_loader.hpp"

#include <filesystem>
#include <ostream>

namespace rubble::app {

/// Prints the scene's pipeline by stage, the state it keeps and leaves out, the engines' critical
/// steps and the chosen dt; then runs `trial_steps` steps (0: none) from the initial state, with no
/// output, and prints each engine's wall time per step; then the same from `last_run`/summary.json
/// when that exists. Leaves the scene advanced by the trial. Throws SceneRefused like a run.
void explainScene(LoadedScene& loaded, int trial_steps, const std::filesystem::path& last_run, std::ostream& out);

}  // namespace rubble::app
