// Files of `rubble analyze --out DIR` (DESIGN.md "Contracts"): analysis.json, a CSV per curve and per
// exceedance measure, cases.csv, surface.csv; each written to a temporary name and renamed.
#pragma once

#include "rubble/analysis/campaign_analysis.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rubble::app {

/// What was analysed: its path and its own remarks (a CSV's comment lines), carried into the outputs.
struct AnalysisInputLabel {
    std::string path;
    std::vector<std::string> notes;
};

/// analysis.json: input, input_notes, options, cases, curves, exceedance, exceedance_intervals, surface
/// (the keys of DESIGN.md and more).
std::string analysisJson(const analysis::CampaignAnalysis& a, const AnalysisInputLabel& input);

/// Writes analysis.json, cases.csv, curves/MEASURE_KIND.csv, exceedance/MEASURE.csv, surface.csv and
/// report.md under `dir` (created if needed).
void writeAnalysisFiles(const std::filesystem::path& dir, const analysis::CampaignAnalysis& a,
                        const AnalysisInputLabel& input);

}  // namespace rubble::app
