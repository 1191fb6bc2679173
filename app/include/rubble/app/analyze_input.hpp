// Input of `rubble analyze`: a results directory of runs (RESULTS/*/summary.json and
// RESULTS/runs/*/summary.json, by directory name) or a CSV case table; bad input is a SceneError (exit 2).
#pragma once

#include "rubble/analysis/impact_case.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rubble::app {

struct AnalyzeInput {
    std::vector<analysis::ImpactCase> cases;  ///< in input order
    bool has_probability = false;             ///< every case carries an assigned probability
    std::filesystem::path default_out;        ///< RESULTS/analysis, or "analysis" beside the CSV
    std::vector<std::string> notes;           ///< a CSV's comment lines above its header, kept for the outputs
};

/// Reads the cases; throws SceneError "FILE: [row R (line L): ]KEY = VALUE: WHY" for a missing file,
/// missing columns or keys, values that are not finite numbers, v or h outside the sampled range, and
/// runs that did not finish stably.
AnalyzeInput loadAnalyzeInput(const std::filesystem::path& results, const analysis::SampledRange& range = {});

}  // namespace rubble::app
