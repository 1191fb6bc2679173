// Reads the cases of `rubble analyze` (issue "Analysis", item 1): run directories' summary.json
// (DESIGN.md "Run directory": sample {v, h, rho[, probability]}, response {drift_ratio_rear, d_wall, d_column}) or a CSV.
#include "rubble/app/analyze_input.hpp"

#include "rubble/analysis/case_table_csv.hpp"
#include "rubble/analysis/input_error.hpp"
#include "rubble/app/json_identity.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/engine/io/file_format.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <optional>

namespace rubble::app {

namespace {

namespace fs = std::filesystem;
using analysis::ImpactCase;

/// The summary.json files of RESULTS/*/ and RESULTS/runs/*/, with their directories relative to RESULTS,
/// sorted by that name.
std::vector<std::pair<std::string, fs::path>> findRunSummaries(const fs::path& results) {
    std::vector<std::pair<std::string, fs::path>> found;
    for (const fs::path& parent : {results, results / "runs"}) {
        std::error_code ec;
        if (!fs::is_directory(parent, ec)) continue;
        for (const auto& entry : fs::directory_iterator(parent, ec)) {
            const fs::path summary = entry.path() / "summary.json";
            if (entry.is_directory() && fs::is_regular_file(summary))
                found.emplace_back(fs::relative(entry.path(), results).generic_string(), summary);
        }
    }
    std::sort(found.begin(), found.end());
    return found;
}

/// The number at `object[key]`; JSON null (how a non-finite number is written) reads as NaN so that the
/// check names it; a missing key or a non-number is refused here.
double numberAt(const nlohmann::json& object, const char* key, const std::string& file, const std::string& name) {
    if (!object.contains(key)) throw sceneError(file, name, "", "missing");
    const nlohmann::json& value = object[key];
    if (value.is_null())
        throw sceneError(file, name, "null",
                         "not a finite number (the run's response is missing or it diverged; rerun or drop the run)");
    if (!value.is_number()) throw sceneError(file, name, value.dump(), "not a number");
    return value.get<double>();
}

const nlohmann::json& objectAt(const nlohmann::json& summary, const char* key, const std::string& file) {
    if (!summary.contains(key) || !summary[key].is_object())
        throw sceneError(file, key, "", std::string("missing (need ") +
                                            (std::string(key) == "sample" ? "sample.v, sample.h, sample.rho"
                                                                          : "response.drift_ratio_rear, response.d_wall, response.d_column") +
                                            ")");
    return summary[key];
}

ImpactCase readRunSummary(const fs::path& file, const std::string& id, std::optional<bool>& with_probability) {
    const std::string name = file.string();
    std::ifstream in(file, std::ios::binary);
    if (!in) throw SceneError(name + ": cannot open the file");
    nlohmann::json summary;
    try {
        summary = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw SceneError(name + ": not valid JSON (" + e.what() + ")");
    }
    requireFormat(summary, io::kSummaryFormat, file);
    if (summary.contains("stable") && summary["stable"] == false)
        throw sceneError(name, "stable", "false", "the run did not finish stably, so its response is no result; rerun it or move it out");
    const nlohmann::json& sample = objectAt(summary, "sample", name);
    const nlohmann::json& response = objectAt(summary, "response", name);
    ImpactCase c;
    c.source = name;
    c.id = id;
    c.v = numberAt(sample, "v", name, "sample.v");
    c.h = numberAt(sample, "h", name, "sample.h");
    c.rho = numberAt(sample, "rho", name, "sample.rho");
    c.drift_ratio_rear = numberAt(response, "drift_ratio_rear", name, "response.drift_ratio_rear");
    c.d_wall = numberAt(response, "d_wall", name, "response.d_wall");
    c.d_column = numberAt(response, "d_column", name, "response.d_column");
    const bool has = sample.contains("probability");
    if (with_probability && *with_probability != has)
        throw sceneError(name, "sample.probability", "",
                         has ? "present here but missing in the runs before it" : "missing here but present in the runs before it");
    with_probability = has;
    if (has) c.probability = numberAt(sample, "probability", name, "sample.probability");
    return c;
}

}  // namespace

AnalyzeInput loadAnalyzeInput(const fs::path& results, const analysis::SampledRange& range) {
    std::error_code ec;
    const fs::file_status status = fs::status(results, ec);
    if (!fs::exists(status)) throw SceneError(results.string() + ": no such file or directory");
    AnalyzeInput input;
    try {
        if (fs::is_directory(status)) {
            const auto runs = findRunSummaries(results);
            if (runs.empty())
                throw SceneError(results.string() + ": no runs: no summary.json in " + (results / "*").string() +
                                 " or " + (results / "runs" / "*").string() + " (or give a CSV case table)");
            std::optional<bool> with_probability;
            for (const auto& [id, file] : runs) {
                ImpactCase c = readRunSummary(file, id, with_probability);
                analysis::validateImpactCase(c, range, analysis::FieldNaming::summary_json);
                input.cases.push_back(std::move(c));
            }
            input.has_probability = with_probability.value_or(false);
            input.default_out = results / "analysis";
        } else {
            analysis::CaseTable table = analysis::readCaseTableCsv(results, range);
            input.cases = std::move(table.cases);
            input.has_probability = table.has_probability;
            input.notes = std::move(table.notes);
            input.default_out = results.parent_path() / "analysis";
        }
    } catch (const analysis::InputError& e) {
        throw SceneError(e.what());
    }
    return input;
}

}  // namespace rubble::app
