// Scene files: TOML -> validated Scene (walls, particles, contact table, settings) with --set
// overrides of any key by its dotted path; the resolved table is kept to be written back.
#pragma once

#include "rubble/app/fem_scene.hpp"
#include "rubble/app/flume_scene.hpp"
#include "rubble/app/impact_scene.hpp"
#include "rubble/engine/scene.hpp"

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rubble::app {

struct OutputSettings {
    bool fields = true;             ///< fields.h5 + fields.xdmf snapshots
    double fields_interval = 0.0;   ///< 0 = ten output intervals
    bool final_particles = false;   ///< particles_final.csv (id,x,y,z,r,vx,vy,vz,wx,wy,wz)
    // Extras of the fields snapshots, each off unless asked for (fields_writer.hpp has the datasets):
    bool particle_forces = false;   ///< contact force and torque per particle
    bool contact_network = false;   ///< particle–particle contact pairs with their normal force
    bool wall_meshes = false;       ///< the walls as triangle surfaces
    bool eroded_elements = false;   ///< the eroded flag per element and a grid of the eroded elements
};

struct LoadedScene {
    Scene scene;
    OutputSettings output;
    toml::table resolved;           ///< the scene with overrides applied
    double generated_solid_fraction = 0.0;  ///< of the particle region, when generated
    double generated_bulk_density = 0.0;
    std::string file;
    std::vector<NodeMonitor> monitors;      ///< FE nodes sampled into timeseries.h5 / summary.json
    ImpactSample sample;                    ///< [sample] (building impacts)
    RelaxationSettings relaxation;          ///< [relaxation]: the building settles under gravity first
    /// The [building]'s node sets and floor levels; empty sets without a building.
    BuildingMonitors building;
    /// The flume (particles.source = "flume") as its recorder needs it.
    std::optional<FlumeLayout> flume;
    /// Every key the loader read, with its resolved value (`rubble run SCENE --keys`).
    std::vector<std::pair<std::string, std::string>> keys;
};

/// Applies "a.b.c=value" (value parsed as TOML, else taken as a string; numeric segments index arrays).
void applyOverride(toml::table& root, const std::string& assignment, const std::string& file);

/// Loads, overrides, validates and builds. Throws SceneError (one line: file, key, value, why).
LoadedScene loadScene(const std::filesystem::path& path, const std::vector<std::string>& overrides);

/// The same for a scene given as TOML text; `path` names it in messages and anchors relative paths.
LoadedScene loadSceneText(std::string_view text, const std::filesystem::path& path, const std::vector<std::string>& overrides);

}  // namespace rubble::app
