// `rubble campaign [--preset quick|paper] [--samples N] [--method gf|lhs|mcs] [--set key=value]...
// [--out DIR] [--resume] [--jobs J] [--threads T]`: the study end to end (campaign.hpp).
#include "rubble/app/campaign.hpp"
#include "rubble/app/campaign_presets.hpp"
#include "rubble/app/campaign_ranks.hpp"
#include "rubble/app/subcommand.hpp"

#include <iostream>
#include <memory>

namespace rubble::app {

namespace {

struct CampaignArguments {
    CampaignOptions options;
    std::string out = "out/campaign";
    bool no_plots = false;
};

int campaignCommand(CampaignArguments& a) {
    a.options.out = a.out;
    a.options.plots = !a.no_plots;
    CampaignRanks ranks;
    const CampaignResult r = runCampaign(a.options, ranks);
    if (!a.options.quiet && ranks.rank() == 0)
        std::cout << "rubble campaign: " << r.samples << " samples (" << r.ran << " run now, " << r.unstable
                  << " without a result) in " << static_cast<int>(r.wall_seconds + 0.5) << " s -> report " << r.report.string()
                  << "\n";
    return 0;
}

}  // namespace

Subcommand addCampaignCommand(CLI::App& app) {
    auto a = std::make_shared<CampaignArguments>();
    CLI::App* c = app.add_subcommand("campaign", "the study end to end: samples, one building-impact run each, analysis and report");
    std::string presets;
    for (const CampaignPreset& p : campaignPresets()) presets += (presets.empty() ? "" : "; ") + std::string(p.name) + ": " + std::string(p.purpose);
    c->add_option("--preset", a->options.preset, "quick | paper (" + presets + ")")->capture_default_str();
    c->add_option("--samples", a->options.samples, "number of samples (default: the preset's, quick 16, paper 134)");
    c->add_option("--method", a->options.method, "gf | lhs | mcs")->capture_default_str();
    c->add_option("--seed", a->options.seed, "seed of LHS and MCS")->capture_default_str();
    c->add_option("--set", a->options.sets, "key=value override of every run (after the preset's resolution)");
    c->add_option("-o,--out", a->out, "campaign directory")->capture_default_str();
    c->add_flag("--resume", a->options.resume, "continue a killed campaign: run only the samples without a complete run directory");
    c->add_option("-j,--jobs", a->options.jobs, "runs at once, each with its share of the threads")->capture_default_str();
    c->add_option("-t,--threads", a->options.threads, "threads in all (default: every core)")->check(CLI::Range(1, 4096));
    c->add_flag("-q,--quiet", a->options.quiet, "no progress");
    addNoPlotsFlag(c, a->no_plots, "no Fig. 11-13 plots");
    return {c, [a] { return campaignCommand(*a); }};
}

}  // namespace rubble::app
