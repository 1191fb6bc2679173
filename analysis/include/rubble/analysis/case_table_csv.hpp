// The analysis input as a CSV table: a header naming v,h,rho,drift_ratio_rear,d_wall,d_column (any
// order; other columns ignored) and optionally probability; one case per row, '#' lines are comments.
#pragma once

#include "rubble/analysis/impact_case.hpp"

#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace rubble::analysis {

struct CaseTable {
    std::vector<ImpactCase> cases;  ///< in the order of the rows
    bool has_probability = false;   ///< the table has a probability column
    std::vector<std::string> notes; ///< the '#' comment lines above the header (e.g. "SYNTHETIC ..."), without '#'
};

/// Parses `in`, naming `file` in errors. Every row is checked by validateImpactCase; throws InputError
/// "FILE: row R (line L): COLUMN = VALUE: WHY" (or "FILE: line 1 (header): ...") on the first bad one.
CaseTable parseCaseTableCsv(std::istream& in, const std::string& file, const SampledRange& range = {});

/// Reads and parses a CSV file; throws InputError when it cannot be opened.
CaseTable readCaseTableCsv(const std::filesystem::path& file, const SampledRange& range = {});

}  // namespace rubble::analysis
