// `rubble campaign` (PAPER.md §1, §9-10): the study end to end in one directory. The samples (GF,
// LHS or MCS), one building-impact run per sample under runs/NNNN/, J runs at once each in its own
// TBB arena (and with MPI, on every rank), then campaign.h5, the analysis and report.md. Killed
// campaigns continue with --resume.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rubble::app {

class CampaignRanks;

struct CampaignOptions {
    std::string preset = "quick";
    std::optional<int> samples;          ///< default: the preset's
    std::string method = "gf";           ///< gf | lhs | mcs
    std::uint64_t seed = 1;              ///< of LHS and MCS
    std::vector<std::string> sets;       ///< the user's --set, applied to every run after the preset's
    std::filesystem::path out = "out/campaign";
    bool resume = false;
    int jobs = 1;                        ///< runs at once
    int threads = 0;                     ///< of this process (0: every core), shared evenly by its jobs
    bool quiet = false;
    bool plots = true;
};

/// What a finished campaign reports.
struct CampaignResult {
    int samples = 0;
    int ran = 0;         ///< runs this invocation computed (the rest were complete already)
    int unstable = 0;    ///< runs that stopped unstable or were refused (left out of the analysis)
    double wall_seconds = 0.0;
    std::filesystem::path report;
};

/// Runs (or, with resume, completes) the campaign. Throws SceneError (exit 2) before any run for an
/// unknown preset or method, samples < 2, jobs < 1, an output directory that holds another
/// campaign without resume (or, with resume, one of other settings), and overrides no run accepts.
/// With MPI ranks, every rank calls it: rank 0 prepares, writes campaign.h5 and the report.
CampaignResult runCampaign(const CampaignOptions& options, CampaignRanks& ranks);

}  // namespace rubble::app
