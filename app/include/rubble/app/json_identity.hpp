// A JSON output's identity (engine/io/file_format.hpp): the keys "format", "rubble_version" and
// "rubble_commit" that summary.json, mesh_summary.json and analysis.json carry, and their check.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

namespace rubble::app {

/// Adds "format" = `format` and the writing build's "rubble_version" and "rubble_commit".
void stampIdentity(nlohmann::json& document, std::string_view format);

/// Refuses (SceneError, exit 2) a document whose "format" is not `expected`, naming the file, the
/// format found and the build that wrote it.
void requireFormat(const nlohmann::json& document, std::string_view expected, const std::filesystem::path& file);

}  // namespace rubble::app
