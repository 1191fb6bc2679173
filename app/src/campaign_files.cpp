// Run records, campaign.h5, and the campaign's analysis and report.md.
#include "rubble/app/campaign_files.hpp"

#include "rubble/analysis/campaign_analysis.hpp"
#include "rubble/analysis/fit_error.hpp"
#include "rubble/app/analyze_output.hpp"
#include "rubble/app/json_identity.hpp"
#include "rubble/app/plot_script.hpp"
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/file_format.hpp"
#include "rubble/engine/io/timeseries_writer.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rubble::app {

namespace fs = std::filesystem;

namespace {

std::string readWhole(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string format(const char* spec, double x) {
    if (!std::isfinite(x)) return "—";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, spec, x);
    return buffer;
}

}  // namespace

fs::path runDirectory(const fs::path& campaign, std::size_t k) {
    char name[16];
    std::snprintf(name, sizeof name, "%04zu", k);
    return campaign / "runs" / name;
}

bool runComplete(const fs::path& run) { return fs::exists(run / "summary.json") || fs::exists(run / "refused.txt"); }

RunRecord readRunRecord(const fs::path& run) {
    RunRecord r;
    if (fs::exists(run / "refused.txt")) {
        r.failure = "refused: " + readWhole(run / "refused.txt");
        while (!r.failure.empty() && r.failure.back() == '\n') r.failure.pop_back();
        return r;
    }
    const fs::path file = run / "summary.json";
    if (!fs::exists(file)) throw std::runtime_error(file.string() + ": missing (the run is not complete)");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(readWhole(file));
    } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
    }
    requireFormat(j, io::kSummaryFormat, file);
    try {
        r.stable = j.at("stable").get<bool>();
        if (!r.stable) r.failure = "unstable: " + j.value("instability", std::string("(no reason given)"));
        const auto& resp = j.at("response");
        r.drift_ratio_rear = resp.at("drift_ratio_rear").get<double>();
        r.d_wall = resp.at("d_wall").get<double>();
        r.d_column = resp.at("d_column").get<double>();
        r.eroded_elements = resp.at("eroded_elements").get<double>();
        r.peak_impact_force = resp.at("peak_impact_force").get<double>();
        r.steps = j.at("steps").get<double>();
        r.wall_seconds = j.at("wall_seconds").get<double>() + (j.contains("relaxation") ? j["relaxation"].at("wall_seconds").get<double>() : 0.0);
        r.digest = std::stoull(j.at("state_digest").get<std::string>(), nullptr, 16);
        if (r.stable) {
            const auto a = analysis::assessDamage(r.drift_ratio_rear, r.d_wall, r.d_column, j.at("sample").at("v").get<double>(),
                                                  j.at("sample").at("h").get<double>());
            r.state = a.state;
            r.vulnerability = a.vulnerability;
        }
    } catch (const std::exception& e) {
        throw std::runtime_error(file.string() + ": not a building-impact summary (" + e.what() + ")");
    }
    return r;
}

void writeCampaignH5(const fs::path& file, const std::vector<CampaignSample>& samples, const std::vector<RunRecord>& runs) {
    const std::vector<std::string> names = {"sample/v",        "sample/h",          "sample/rho",        "sample/probability",
                                            "response/drift_ratio_rear", "response/d_wall", "response/d_column",
                                            "response/eroded_elements",  "response/peak_impact_force", "damage/state",
                                            "damage/vulnerability",      "run/stable",      "run/steps",
                                            "run/wall_seconds",          "run/digest_high", "run/digest_low"};
    io::TimeseriesWriter h5(file, names, io::kCampaignFormat);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const CampaignSample& s = samples[k];
        const RunRecord& r = runs[k];
        const bool result = r.stable;
        const double row[] = {s.v,
                              s.h,
                              s.rho,
                              s.probability,
                              result ? r.drift_ratio_rear : nan,
                              result ? r.d_wall : nan,
                              result ? r.d_column : nan,
                              result ? r.eroded_elements : nan,
                              result ? r.peak_impact_force : nan,
                              result ? static_cast<double>(r.state) : 0.0,
                              result ? r.vulnerability : nan,
                              result ? 1.0 : 0.0,
                              r.steps,
                              r.wall_seconds,
                              static_cast<double>(r.digest >> 32),
                              static_cast<double>(r.digest & 0xffffffffu)};
        h5.append(row);
    }
    h5.describe("damage/state", "meaning", "Table 7 damage state 1-5 (L1 intact .. L5 complete); 0: no result");
    h5.describe("run/wall_seconds", "meaning", "relaxation and run, s (the one dataset that differs between equal campaigns)");
    h5.describe("run/digest_high", "meaning", "state_digest of summary.json, upper 32 bits");
    h5.describe("run/digest_low", "meaning", "state_digest of summary.json, lower 32 bits");
    h5.close();
}

fs::path writeCampaignAnalysis(const fs::path& campaign, const CampaignReportInput& in, const std::vector<CampaignSample>& samples,
                               const std::vector<RunRecord>& runs, bool plots) {
    std::vector<analysis::ImpactCase> cases;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        if (!runs[k].stable) continue;
        analysis::ImpactCase c;
        c.v = samples[k].v;
        c.h = samples[k].h;
        c.rho = samples[k].rho;
        c.drift_ratio_rear = runs[k].drift_ratio_rear;
        c.d_wall = runs[k].d_wall;
        c.d_column = runs[k].d_column;
        c.probability = samples[k].probability;
        c.id = fs::relative(runDirectory(campaign, k), campaign).string();
        c.source = c.id + "/summary.json";
        cases.push_back(c);
    }
    const fs::path dir = campaign / "analysis";
    std::string analysis_text, analysis_error;
    if (cases.empty()) {
        analysis_error = "no run has a result";
    } else {
        try {
            const analysis::CampaignAnalysis a = analysis::analyseCampaign(cases);
            writeAnalysisFiles(dir, a, {campaign.string(), {}});
            if (plots) runPlotScript("plot_analysis.py", {dir.string()});
            analysis_text = readWhole(dir / "report.md");
        } catch (const analysis::FitError& e) {
            analysis_error = e.what();
        }
    }

    std::ostringstream md;
    md << "# Campaign report\n\n";
    md << "Preset `" << in.preset << "`, " << in.samples << " " << in.method << " samples (seed " << in.seed << "), "
       << in.jobs << " job(s) on " << in.threads << " thread(s)" << (in.ranks > 1 ? " on each of " + std::to_string(in.ranks) + " MPI ranks" : "")
       << "; the whole campaign took "
       << format("%.0f", in.wall_seconds) << " s in this invocation.\n\n";
    md << "Resolution and overrides of every run (scene `scene.toml`, the building-impact scene):";
    for (const std::string& s : in.sets) md << " `" << s << "`";
    md << ".\n\nThe resolution's error against a finer one has not been measured yet (the accuracy issue); the"
          " responses are this resolution's.\n\n";
    md << "## Plots\n\n";
    if (!analysis_text.empty() && plots)
        md << "![Vulnerability curves](analysis/fig11_vulnerability_curves.png)\n\n"
              "![Vulnerability surface](analysis/fig12_vulnerability_surface.png)\n\n"
              "![Exceedance](analysis/fig13_exceedance.png)\n\n";
    else
        md << (analysis_error.empty() ? "(plots not drawn: --no-plots)" : "No analysis: " + analysis_error) << "\n\n";
    md << "## Runs\n\n| run | v (m/s) | h (m) | rho (kg/m³) | P | drift | D_wall (m) | D_column (m) | eroded | peak force (MN) | state | V | steps | wall time (s) |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    double total = 0.0;
    int without = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const CampaignSample& s = samples[k];
        const RunRecord& r = runs[k];
        total += r.wall_seconds;
        md << "| " << fs::relative(runDirectory(campaign, k), campaign).string() << " | " << format("%.2f", s.v) << " | "
           << format("%.2f", s.h) << " | " << format("%.0f", s.rho) << " | " << format("%.4f", s.probability) << " | ";
        if (r.stable) {
            md << format("%.4g", r.drift_ratio_rear) << " | " << format("%.3g", r.d_wall) << " | " << format("%.3g", r.d_column) << " | "
               << format("%.0f", r.eroded_elements) << " | " << format("%.2f", r.peak_impact_force / 1e6) << " | "
               << analysis::stateName(r.state) << " | " << format("%.3f", r.vulnerability);
        } else {
            ++without;
            md << "no result: " << r.failure << " | | | | | | ";
        }
        md << " | " << format("%.0f", r.steps) << " | " << format("%.1f", r.wall_seconds) << " |\n";
    }
    md << "\nRun time: " << format("%.0f", total) << " s summed over the runs, " << format("%.1f", total / samples.size())
       << " s per sample; " << without << " run(s) without a result, left out of the analysis.\n\n";
    if (!analysis_text.empty()) {
        md << "## Analysis (`analysis/`)\n\n";
        std::istringstream lines(analysis_text);
        for (std::string line; std::getline(lines, line);) md << (line.rfind('#', 0) == 0 ? "##" : "") << line << "\n";
    }
    const fs::path report = campaign / "report.md";
    io::writeFileAtomically(report, md.str());
    return report;
}

}  // namespace rubble::app
