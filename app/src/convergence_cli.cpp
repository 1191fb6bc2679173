// `rubble convergence SCENE.toml --param KEY --values a,b,c [--quantity NAME]... [--set key=value]...
// [--reference VALUE | --reference-run DIR] [--finer smaller|larger] [--budget E] [--jobs J] --out DIR`
// (convergence.hpp).
#include "rubble/app/convergence.hpp"
#include "rubble/app/subcommand.hpp"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace rubble::app {

namespace {

struct ConvergenceArguments {
    ConvergenceOptions options;
    std::string scene, out = "out/convergence", reference_run, finer = "smaller";
    std::vector<std::string> with;
    double reference = 0.0, budget = 0.0;
    bool no_plots = false;
};

int convergenceCommand(CLI::App* c, ConvergenceArguments& a) {
    ConvergenceOptions& o = a.options;
    o.scene = a.scene;
    o.out = a.out;
    o.plots = !a.no_plots;
    o.finer_larger = a.finer == "larger";
    if (c->count("--reference") > 0) o.reference = a.reference;
    if (c->count("--budget") > 0) o.budget = a.budget;
    o.reference_run = a.reference_run;
    for (const std::string& w : a.with) o.tied.push_back(parseTie(a.scene, w));
    const ConvergenceResult r = runConvergence(o);
    if (!o.quiet) {
        std::cout << "rubble convergence: " << r.runs.size() << " runs of " << o.param << " -> " << (o.out / "convergence.md").string()
                  << "\n";
        if (o.budget)
            std::cout << "rubble convergence: cheapest within the budget: "
                      << (r.recommended ? o.param + " = " + r.runs[*r.recommended].value : std::string("none")) << "\n";
    }
    return 0;
}

}  // namespace

Subcommand addConvergenceCommand(CLI::App& app) {
    auto a = std::make_shared<ConvergenceArguments>();
    CLI::App* c = app.add_subcommand("convergence", "one scene at each value of a resolution knob: error against run time, observed order");
    c->add_option("scene", a->scene, "scene file (TOML)")->required()->check(CLI::ExistingFile);
    c->add_option("--param", a->options.param, "the knob, a dotted scene key (mesh.element_size, simulation.dt_safety, ...)")->required();
    c->add_option("--values", a->options.values, "its values, comma-separated")->required()->delimiter(',');
    c->add_option("--quantity", a->options.quantities,
                  "a summary.json number by dotted path (repeatable; default: the scene's response or flume values)");
    c->add_option("--set", a->options.sets, "key=value override of every run");
    c->add_option("--with", a->with, "KEY=FACTOR: a key that follows the knob, set to FACTOR x its value (repeatable)");
    c->add_option("--reference", a->reference, "the exact value of every quantity");
    c->add_option("--reference-run", a->reference_run, "a run directory whose summary.json gives the reference")->check(CLI::ExistingDirectory);
    c->add_option("--finer", a->finer, "smaller | larger: which way the knob refines")->check(CLI::IsMember({"smaller", "larger"}))->capture_default_str();
    c->add_option("--budget", a->budget, "relative error: recommend the cheapest value within it on every quantity");
    c->add_option("-o,--out", a->out, "study directory")->capture_default_str();
    c->add_option("-j,--jobs", a->options.jobs, "runs at once, each with its share of the threads (run times then share the machine)")
        ->capture_default_str();
    c->add_option("-t,--threads", a->options.threads, "threads in all (default: every core)")->check(CLI::Range(1, 4096));
    c->add_flag("-q,--quiet", a->options.quiet, "no progress");
    addNoPlotsFlag(c, a->no_plots, "no convergence.png");
    return {c, [c, a] { return convergenceCommand(c, *a); }};
}

}  // namespace rubble::app
