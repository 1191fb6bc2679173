// The formats of rubble's files, declared once: each file names its format and version (the
// "format" field, e.g. "rubble-summary-1") beside the version and commit of the build that wrote it
// ("rubble_version", "rubble_commit"); a reader refuses a format it does not know (docs/outputs.md).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace rubble::io {

inline constexpr std::string_view kSummaryFormat = "rubble-summary-1";         ///< run directory summary.json
inline constexpr std::string_view kTimeseriesFormat = "rubble-timeseries-1";   ///< timeseries.h5
inline constexpr std::string_view kFieldsFormat = "rubble-fields-1";           ///< fields.h5
inline constexpr std::string_view kMeshFormat = "rubble-mesh-1";               ///< mesh.h5
inline constexpr std::string_view kMeshSummaryFormat = "rubble-mesh-summary-1";///< mesh_summary.json
inline constexpr std::string_view kAnalysisFormat = "rubble-analysis-1";       ///< analysis.json
inline constexpr std::string_view kCampaignFormat = "rubble-campaign-1";       ///< campaign.h5
inline constexpr std::string_view kFlumeFormat = "rubble-flume-1";             ///< flume.h5
inline constexpr std::string_view kConvergenceFormat = "rubble-convergence-1";///< convergence.json

/// Refuses a file whose format is not `expected`: throws std::runtime_error naming the file, the
/// format found (or that there is none) and the one this build reads, and the build that wrote it
/// (its `rubble_version` and `rubble_commit`) when the file names one.
void requireFormat(const std::filesystem::path& file, std::string_view found, std::string_view expected,
                   std::string_view version, std::string_view commit);

}  // namespace rubble::io
