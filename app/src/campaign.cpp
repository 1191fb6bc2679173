// runCampaign: resolved settings (campaign.toml), samples.csv, runs/NNNN/ (J runs at once, each in
// its own TBB arena of T / J threads), campaign.h5, analysis/ and report.md (campaign_report.cpp).
#include "rubble/app/campaign.hpp"

#include "rubble/analysis/damage_state.hpp"
#include "rubble/app/campaign_files.hpp"
#include "rubble/app/campaign_presets.hpp"
#include "rubble/app/campaign_ranks.hpp"
#include "rubble/app/embedded_scenes.hpp"
#include "rubble/app/parallel_jobs.hpp"
#include "rubble/app/run_command.hpp"
#include "rubble/app/sample_files.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/subcommand.hpp"
#include "rubble/app/toml_reader.hpp"
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/number_text.hpp"
#include "rubble/engine/simulation.hpp"
#include "rubble/sampling/sampler.hpp"

#include <tbb/info.h>


#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>

namespace rubble::app {

namespace {

namespace fs = std::filesystem;

/// What fixes a campaign's results (jobs and threads do not: every run is bitwise the same on any
/// thread count).
struct Resolved {
    std::string preset, method;
    int samples = 0;
    std::uint64_t seed = 1;
    std::vector<std::string> sets;  ///< the preset's resolution, then the user's
};

Resolved resolve(const CampaignOptions& o) {
    const CampaignPreset* preset = findCampaignPreset(o.preset);
    if (!preset) {
        std::string names;
        for (const CampaignPreset& p : campaignPresets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
        throw sceneError("campaign", "--preset", o.preset, "unknown preset (one of " + names + ")");
    }
    if (o.method != "gf" && o.method != "lhs" && o.method != "mcs")
        throw sceneError("campaign", "--method", o.method, "one of gf, lhs, mcs");
    Resolved r{std::string(preset->name), o.method, o.samples.value_or(preset->samples), o.seed, preset->resolution};
    if (r.samples < 2) throw sceneError("campaign", "--samples", std::to_string(r.samples), "needs at least 2 samples");
    if (o.jobs < 1) throw sceneError("campaign", "--jobs", std::to_string(o.jobs), "needs at least 1 job");
    for (const std::string& s : o.sets) {
        if (s.rfind("sample.", 0) == 0)
            throw sceneError("campaign", "--set", s, "the samples set sample.v, sample.h and sample.rho of every run");
        r.sets.push_back(s);
    }
    return r;
}

toml::table settingsTable(const Resolved& r) {
    toml::array sets;
    for (const std::string& s : r.sets) sets.push_back(s);
    return toml::table{{"preset", r.preset},
                       {"samples", r.samples},
                       {"method", r.method},
                       {"seed", static_cast<std::int64_t>(r.seed)},
                       {"scene", "scene.toml"},
                       {"sets", sets}};
}

std::string settingsText(const Resolved& r) {
    std::ostringstream s;
    s << "# rubble campaign: the settings that fix its results (jobs and threads do not)\n" << settingsTable(r) << "\n";
    return s.str();
}

/// A new campaign in an empty (or absent) directory, or --resume of the same settings.
void claimDirectory(const fs::path& out, const Resolved& r, bool resume) {
    const fs::path file = out / "campaign.toml";
    if (!fs::exists(file)) {
        if (resume) throw sceneError("campaign", "--resume", out.string(), "holds no campaign to resume (no campaign.toml)");
        if (fs::exists(out) && !fs::is_empty(out))
            throw sceneError("campaign", "--out", out.string(), "is not empty and holds no campaign: choose another directory");
        return;
    }
    if (!resume)
        throw sceneError("campaign", "--out", out.string(), "holds another campaign (campaign.toml): --resume to continue it, or another --out");
    const toml::table stored = readTomlFile(file.string());
    std::ostringstream a, b;
    a << stored;
    b << settingsTable(r);
    if (a.str() != b.str())
        throw sceneError(file.string(), "--resume", out.string(),
                         "the campaign there has other settings (preset, samples, method, seed or --set): resume it with the same ones");
}

/// 17 significant digits: the --set value reads back as the same double.
std::string exactNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
}

std::vector<std::string> runOverrides(const Resolved& r, const CampaignSample& s) {
    std::vector<std::string> sets = r.sets;
    sets.insert(sets.end(), {"sample.v=" + exactNumber(s.v), "sample.h=" + exactNumber(s.h), "sample.rho=" + exactNumber(s.rho)});
    return sets;
}

struct DrawnSamples {
    std::vector<CampaignSample> samples;
    std::string csv;  ///< samples.csv
};

DrawnSamples drawSamples(const Resolved& r) {
    const sampling::RandomVector x = sampling::studyVariables();
    sampling::SampleRequest request;
    request.method = sampling::methodFromName(r.method);
    request.n = r.samples;
    request.seed = r.seed;
    const sampling::Sample s = sampling::drawSample(x, request);
    const auto column = [&](const char* name) {
        for (std::size_t j = 0; j < x.size(); ++j)
            if (x[j].name() == name) return static_cast<Eigen::Index>(j);
        throw std::logic_error(std::string("the study's variables have no ") + name);
    };
    const Eigen::Index v = column("v"), h = column("h"), rho = column("rho");
    std::vector<CampaignSample> samples(static_cast<std::size_t>(r.samples));
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const auto i = static_cast<Eigen::Index>(k);
        samples[k] = {s.points(i, v), s.points(i, h), s.points(i, rho), s.probability(i)};
    }
    return {samples, pointsCsv(x, s.points, s.probability)};
}

std::string minutes(double seconds) {
    const int s = static_cast<int>(seconds + 0.5);
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%02d:%02d", s / 60, s % 60);
    return buffer;
}

/// One line per finished sample, and on a terminal the campaign's bar with its ETA below them (stderr).
class CampaignProgress {
public:
    CampaignProgress(int total, int done, bool quiet, bool bar)
        : total_(total), done_(done), quiet_(quiet), bar_(bar && showProgress(quiet)) {}
    void finished(std::size_t k, const CampaignSample& s, const RunRecord& run) {
        std::lock_guard lock(mutex_);
        ++done_;
        ++ran_;
        if (quiet_) return;
        std::ostringstream line;
        char head[160];
        std::snprintf(head, sizeof head, "sample %zu (runs/%04zu): v %.2f m/s, h %.2f m, rho %.0f kg/m3 -> ", k + 1, k, s.v, s.h,
                      s.rho);
        line << head;
        if (run.stable) {
            char body[200];
            std::snprintf(body, sizeof body, "drift %.4g, D_wall %.3g m, D_column %.3g m, %s (V %.2f), %.1f s", run.drift_ratio_rear,
                          run.d_wall, run.d_column, std::string(analysis::stateName(run.state)).c_str(), run.vulnerability,
                          run.wall_seconds);
            line << body;
        } else {
            line << "no result: " << run.failure << " (" << numberText(run.wall_seconds) << " s)";
        }
        std::cerr << (bar_ ? "\r\033[K" : "") << line.str() << "\n";
        if (bar_) drawBar();
        std::cerr << std::flush;
    }
    void start() {
        std::lock_guard lock(mutex_);
        if (bar_) drawBar();
        std::cerr << std::flush;
    }
    void finish() {
        if (bar_) std::cerr << "\n" << std::flush;
    }

private:
    void drawBar() {
        constexpr int width = 30;
        const double fraction = total_ > 0 ? static_cast<double>(done_) / total_ : 1.0;
        std::string bar(width, ' ');
        for (int k = 0; k < static_cast<int>(fraction * width); ++k) bar[static_cast<std::size_t>(k)] = '=';
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const int left = total_ - done_;
        std::cerr << "\r[" << bar << "] " << done_ << "/" << total_ << " samples";
        if (ran_ > 0) std::cerr << ", ETA " << minutes(elapsed / ran_ * left);
    }
    std::mutex mutex_;
    int total_, done_, ran_ = 0;
    bool quiet_, bar_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Runs sample k into its directory (cleared first: a killed run's partial files go). A sample the
/// scene cannot be built for (e.g. its block does not pack at this particle size) or refuses to run
/// leaves refused.txt with the reason instead of summary.json; the campaign goes on.
void runSample(const fs::path& scene, const Resolved& r, const CampaignSample& s, const fs::path& dir) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::optional<LoadedScene> loaded;
    try {
        loaded.emplace(loadScene(scene, runOverrides(r, s)));
    } catch (const std::exception& e) {
        io::writeFileAtomically(dir / "refused.txt", std::string("the scene could not be built: ") + e.what() + "\n");
        return;
    }
    try {
        RunOptions options;
        options.out_dir = dir;
        options.threads = 0;  // the arena's
        runScene(*loaded, options);
    } catch (const SceneRefused& e) {
        io::writeFileAtomically(dir / "refused.txt", std::string(e.what()) + "\n");
    }
}

}  // namespace

CampaignResult runCampaign(const CampaignOptions& o, CampaignRanks& ranks) {
    const auto start = std::chrono::steady_clock::now();
    Resolved r;
    DrawnSamples drawn;
    const fs::path scene = o.out / "scene.toml";
    // Rank 0 checks everything and prepares the directory before any rank runs anything.
    ranks.onFirstRank([&] {
        r = resolve(o);
        claimDirectory(o.out, r, o.resume);
        drawn = drawSamples(r);
        // Every override must be one the runs accept: the first sample's scene loads before anything
        // is written (a resumed campaign keeps the scene it started with).
        try {
            if (fs::exists(scene))
                loadScene(scene, runOverrides(r, drawn.samples.front()));
            else
                loadSceneText(kBuildingImpactScene, scene, runOverrides(r, drawn.samples.front()));
        } catch (const SceneError&) {
            throw;
        } catch (const std::exception&) {
            // the settings are valid but this sample cannot be built (its block does not pack):
            // its run directory will say so, as any other sample's
        }
        fs::create_directories(o.out / "runs");
        if (!fs::exists(scene)) io::writeFileAtomically(scene, kBuildingImpactScene);
        io::writeFileAtomically(o.out / "samples.csv", drawn.csv);
        if (!o.resume) io::writeFileAtomically(o.out / "campaign.toml", settingsText(r));
    });
    if (ranks.rank() != 0) {
        r = resolve(o);
        drawn = drawSamples(r);
    }
    const std::vector<CampaignSample>& samples = drawn.samples;

    std::vector<std::size_t> pending;
    for (std::size_t k = 0; k < samples.size(); ++k)
        if (!runComplete(runDirectory(o.out, k))) pending.push_back(k);
    ranks.barrier();  // every rank has its list before any run dir changes
    ranks.begin(pending.size());
    const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
    const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(pending.size(), 1))));
    if (!o.quiet && ranks.rank() == 0)
        std::cout << "rubble campaign: preset " << r.preset << ", " << r.samples << " " << r.method << " samples, "
                  << pending.size() << " to run, " << jobs << " at once on " << threads << " threads"
                  << (ranks.size() > 1 ? " on each of " + std::to_string(ranks.size()) + " ranks" : std::string()) << " -> "
                  << o.out.string() << "\n";
    CampaignProgress progress(r.samples, r.samples - static_cast<int>(pending.size()), o.quiet, ranks.size() == 1);
    progress.start();
    runParallelJobs(
        jobs, threads,
        [&]() -> std::optional<std::size_t> {
            const auto i = ranks.next();
            return i ? std::optional<std::size_t>(pending[*i]) : std::nullopt;
        },
        [&](std::size_t k) {
            runSample(scene, r, samples[k], runDirectory(o.out, k));
            progress.finished(k, samples[k], readRunRecord(runDirectory(o.out, k)));
        });
    progress.finish();
    ranks.barrier();

    CampaignResult result;
    result.samples = r.samples;
    result.ran = static_cast<int>(pending.size());
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ranks.rank() != 0) return result;
    std::vector<RunRecord> runs;
    for (std::size_t k = 0; k < samples.size(); ++k) runs.push_back(readRunRecord(runDirectory(o.out, k)));
    writeCampaignH5(o.out / "campaign.h5", samples, runs);
    for (const RunRecord& run : runs) result.unstable += run.stable ? 0 : 1;
    CampaignReportInput report{r.preset, r.method, r.samples, r.seed, r.sets, jobs, threads, ranks.size(), result.wall_seconds};
    result.report = writeCampaignAnalysis(o.out, report, samples, runs, o.plots);
    return result;
}

}  // namespace rubble::app
