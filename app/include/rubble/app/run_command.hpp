// `rubble run`: a loaded scene to a run directory (summary.json, timeseries.h5, fields.h5/.xdmf,
// scene.toml, optionally particles_final.csv).
#pragma once

#include "rubble/app/scene_loader.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace rubble::app {

struct RunOptions {
    std::filesystem::path out_dir;
    int threads = 0;        ///< 0 = the current TBB arena's (all hardware threads outside any)
    bool progress = false;  ///< progress bar on stdout
    bool explain = false;   ///< print pipeline, time step and engine costs (explain.hpp), do not run
    int explain_steps = 20; ///< steps of --explain's trial (0: no trial)
};

/// Runs the scene; returns summary.json's content. Throws SceneRefused / SceneError for bad input.
nlohmann::json runScene(LoadedScene& loaded, const RunOptions& options);

/// 64-bit FNV-1a over particle positions, velocities and angular velocities in stable-id order,
/// then FE node positions and velocities in node order (a pure-DEM scene hashes its particles only).
std::uint64_t stateDigest(const Scene& scene);

}  // namespace rubble::app
