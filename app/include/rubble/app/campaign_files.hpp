// Files of `rubble campaign --out DIR` (DESIGN.md "Contracts"): a run directory per sample
// (runs/NNNN/, complete once summary.json or refused.txt is there), campaign.h5 (every sample, its
// response and its run, one row each), analysis/ and report.md.
#pragma once

#include "rubble/analysis/damage_state.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rubble::app {

struct CampaignSample {
    double v = 0.0, h = 0.0, rho = 0.0;
    double probability = 0.0;  ///< assigned by the sampler (GF: Voronoi cell mass)
};

/// What a run directory holds, for campaign.h5 and the report.
struct RunRecord {
    bool stable = false;
    std::string failure;  ///< why there is no result: the instability, or the refusal
    double drift_ratio_rear = 0.0, d_wall = 0.0, d_column = 0.0, peak_impact_force = 0.0;
    double eroded_elements = 0.0;
    double wall_seconds = 0.0;  ///< relaxation and run
    double steps = 0.0;
    std::uint64_t digest = 0;   ///< summary.json state_digest
    analysis::DamageState state = analysis::DamageState::L1;
    double vulnerability = 0.0;
};

/// DIR/runs/NNNN (four digits, from 0).
std::filesystem::path runDirectory(const std::filesystem::path& campaign, std::size_t k);

/// summary.json or refused.txt is there (each is written last, under a temporary name first).
bool runComplete(const std::filesystem::path& run);

/// Reads a complete run directory; throws std::runtime_error naming the file when it is not one.
RunRecord readRunRecord(const std::filesystem::path& run);

/// campaign.h5: one row per sample of sample/{v, h, rho, probability}, response/{drift_ratio_rear,
/// d_wall, d_column, eroded_elements, peak_impact_force}, damage/{state (1-5), vulnerability} and
/// run/{stable, steps, wall_seconds, digest_high, digest_low} (no result: NaN responses, state 0).
void writeCampaignH5(const std::filesystem::path& file, const std::vector<CampaignSample>& samples,
                     const std::vector<RunRecord>& runs);

/// What report.md states besides the runs: the settings that fixed the results and how it ran.
struct CampaignReportInput {
    std::string preset, method;
    int samples = 0;
    std::uint64_t seed = 1;
    std::vector<std::string> sets;
    int jobs = 1, threads = 1, ranks = 1;
    double wall_seconds = 0.0;
};

/// The analysis of the runs with a result (analysis/: the files of `rubble analyze` and, with
/// `plots`, Fig. 11-13) and report.md; returns report.md's path.
std::filesystem::path writeCampaignAnalysis(const std::filesystem::path& campaign, const CampaignReportInput& input,
                                            const std::vector<CampaignSample>& samples, const std::vector<RunRecord>& runs,
                                            bool plots);

}  // namespace rubble::app
