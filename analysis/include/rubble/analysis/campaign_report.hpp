// report.md of `rubble analyze`: the fitted curves, surface and exceedance thresholds next to the
// study's published values (PAPER.md §10), with the published pairs that contradict themselves flagged.
#pragma once

#include "rubble/analysis/campaign_analysis.hpp"

#include <string>
#include <vector>

namespace rubble::analysis {

/// The report as Markdown; `input` names what was analysed (a path), `notes` are its own remarks (a
/// CSV's comment lines, e.g. that the data are synthetic), quoted at the top.
std::string campaignReport(const CampaignAnalysis& analysis, const std::string& input,
                           const std::vector<std::string>& notes = {});

}  // namespace rubble::analysis
