// Files of `rubble sample`: the point CSV (columns = variable names, then probability), the
// comparison table, the variables' description for the plot script, and the --json summary.
#pragma once

#include "rubble/sampling/comparison.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace rubble::app {

/// One row per point, 17 significant digits: the same points give the same bytes.
std::string pointsCsv(const sampling::RandomVector& x, const sampling::PointMatrix& points, const Eigen::VectorXd& probability);

std::string comparisonCsv(const std::vector<sampling::ComparisonRow>& rows);

/// [{name, family, describe, first, second, mean, sd}], what scripts/plots need to draw the true PDF and CDF.
nlohmann::json variablesJson(const sampling::RandomVector& x);

/// {method, n, d_gf, moment_errors{name: {mean, sd, skewness, excess_kurtosis}}, ...}: DESIGN.md's --json keys.
nlohmann::json sampleJson(const std::string& method, const sampling::RandomVector& x, const sampling::Sample& s);

}  // namespace rubble::app
