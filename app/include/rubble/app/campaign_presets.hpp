// The campaign presets (`rubble campaign --preset NAME`): how many GF samples and the resolution
// every run of the building impact takes (element size with particles of about its size, dt
// safety, end time), as the --set overrides that fix it. Declared once; the CLI, campaign.toml and
// the report read this list.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace rubble::app {

struct CampaignPreset {
    std::string_view name;
    std::string_view purpose;
    int samples;                          ///< GF samples unless --samples says otherwise
    std::vector<std::string> resolution;  ///< --set overrides applied to every run, before the user's
};

/// quick: 16 GF samples (enough for the LOESS surface at span 0.5; 12 are not) at the coarse
/// resolution (0.3 m elements, 0.25-0.35 m spheres), within 15 minutes on 2 cores; paper: the study's 134 GF samples at 0.1 m elements and
/// 0.075-0.125 m spheres (the accuracy issue has not yet measured a better choice).
inline const std::array<CampaignPreset, 2>& campaignPresets() {
    static const std::array<CampaignPreset, 2> presets{{
        {"quick", "reduced GF set, coarse resolution (0.3 m elements): within 15 minutes on 2 cores", 16,
         {"mesh.element_size=0.3", "particles.d_min=0.25", "particles.d_max=0.35", "simulation.dt_safety=0.2",
          "simulation.end_time=0.15", "output.fields_interval=0.05"}},
        {"paper", "the study's 134 GF samples at 0.1 m elements", 134,
         {"mesh.element_size=0.1", "particles.d_min=0.075", "particles.d_max=0.125", "simulation.dt_safety=0.2",
          "simulation.end_time=0.15", "output.fields_interval=0.01"}},
    }};
    return presets;
}

/// The preset of that name, or nullptr.
inline const CampaignPreset* findCampaignPreset(std::string_view name) {
    for (const CampaignPreset& p : campaignPresets())
        if (p.name == name) return &p;
    return nullptr;
}

}  // namespace rubble::app
