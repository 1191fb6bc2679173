// `rubble convergence`: the scene at each value of one knob (runs/NN_VALUE/, J at once in their
// own TBB arenas, the first alone so that a quantity no run reports stops the study at once), the
// quantities by dotted path from each summary.json, errors against the reference, observed orders,
// the cheapest value within the budget; convergence.csv / .md / .json and convergence.png.
#include "rubble/app/convergence.hpp"

#include "rubble/app/convergence_estimate.hpp"
#include "rubble/app/json_identity.hpp"
#include "rubble/app/parallel_jobs.hpp"
#include "rubble/app/plot_script.hpp"
#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/scene_loader.hpp"
#include "rubble/engine/io/atomic_file.hpp"
#include "rubble/engine/io/file_format.hpp"
#include "rubble/engine/number_text.hpp"
#include "rubble/engine/simulation.hpp"

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <sstream>

namespace rubble::app {

namespace fs = std::filesystem;

namespace {

double numberOf(const std::string& text, const std::string& option = "--values") {
    std::size_t used = 0;
    double v = 0.0;
    try {
        v = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(v))
        throw sceneError("convergence", option, text, "each value must be a finite number");
    return v;
}

/// A number at a dotted path of a JSON document (array entries by index), or empty.
std::optional<double> lookup(const nlohmann::json& doc, const std::string& path) {
    const nlohmann::json* at = &doc;
    std::istringstream parts(path);
    for (std::string part; std::getline(parts, part, '.');) {
        if (at->is_object() && at->contains(part)) {
            at = &(*at)[part];
        } else if (at->is_array() && !part.empty() && part.find_first_not_of("0123456789") == std::string::npos &&
                   std::stoul(part) < at->size()) {
            at = &(*at)[std::stoul(part)];
        } else {
            return std::nullopt;
        }
    }
    if (at->is_boolean() || !at->is_number()) return std::nullopt;
    return at->get<double>();
}

/// The responses a scene reports, when no --quantity names one: the numbers of `response`
/// (building scenes) or `flume`.
std::vector<std::string> defaultQuantities(const nlohmann::json& summary) {
    std::vector<std::string> out;
    for (const char* group : {"response", "flume"})
        if (summary.contains(group) && summary[group].is_object())
            for (const auto& [key, value] : summary[group].items())
                if (value.is_number() && !value.is_boolean()) out.push_back(std::string(group) + "." + key);
    return out;
}

std::string directoryName(std::size_t k, const std::string& value) {
    std::ostringstream s;
    s << std::setw(2) << std::setfill('0') << k << "_";
    for (char c : value) s << (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' ? c : '_');
    return s.str();
}

std::vector<std::string> overridesFor(const ConvergenceOptions& o, const std::string& value) {
    std::vector<std::string> sets = o.sets;
    sets.push_back(o.param + "=" + value);
    for (const auto& [key, factor] : o.tied) {
        std::ostringstream v;
        v << std::setprecision(12) << factor * numberOf(value);
        sets.push_back(key + "=" + v.str());
    }
    return sets;
}

/// Refuses a knob (or a key tied to it) that changes what is written or for how long, not the resolution.
void requireResolutionKnob(const std::string& file, const std::string& option, const std::string& key) {
    if (key.rfind("output.", 0) == 0 || key == "simulation.output_interval" || key == "simulation.end_time")
        throw sceneError(file, option, key, "not a resolution knob (the results must not depend on what is written or for how long)");
}

/// One run into its directory (cleared first); the summary, or the reason it has none.
void runOne(const ConvergenceOptions& o, ConvergenceRun& run, const fs::path& dir, nlohmann::json& summary) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    try {
        LoadedScene loaded = loadScene(o.scene, overridesFor(o, run.value));
        RunOptions options;
        options.out_dir = dir;
        options.threads = 0;  // the arena's
        summary = runScene(loaded, options);
        run.wall_seconds = summary.value("wall_seconds", 0.0);
        run.ok = summary.value("stable", false);
        if (!run.ok) run.failure = summary.value("instability", std::string("unstable"));
    } catch (const SceneRefused& e) {
        run.failure = e.what();
    }
}

std::string csvText(const ConvergenceOptions& o, const ConvergenceResult& r) {
    std::ostringstream s;
    s << std::setprecision(10) << o.param << ",h,wall_seconds,ok";
    for (const std::string& q : r.quantities) s << "," << q << "," << q << "_error";
    s << "\n";
    for (const ConvergenceRun& run : r.runs) {
        s << run.value << "," << run.h << "," << run.wall_seconds << "," << (run.ok ? 1 : 0);
        for (std::size_t q = 0; q < r.quantities.size(); ++q) {
            s << ",";
            if (run.ok) s << run.quantity[q] << "," << run.error[q];
            else s << ",";
        }
        s << "\n";
    }
    return s.str();
}

/// A number to `digits` significant digits.
std::string shortText(double v, int digits = 3) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}

std::string orderText(const std::optional<double>& p) { return p ? shortText(*p) : std::string("—"); }

std::string markdownText(const ConvergenceOptions& o, const ConvergenceResult& r) {
    std::ostringstream s;
    s << "# Convergence of " << o.scene.filename().string() << " in `" << o.param << "`\n\n";
    s << "Scene `" << o.scene.string() << "`";
    for (const std::string& set : o.sets) s << ", `--set " << set << "`";
    for (const auto& [key, factor] : o.tied) s << ", `" << key << "` = " << shortText(factor, 6) << " × the knob";
    s << "; " << (o.finer_larger ? "larger" : "smaller")
      << " values are finer. Error: relative to the reference of each quantity (absolute where the reference is 0).\n\n";
    s << "| quantity | reference | from | error ∝ h^p: p | error ∝ (run time)^s: s |\n|---|---|---|---|---|\n";
    for (std::size_t q = 0; q < r.quantities.size(); ++q)
        s << "| " << r.quantities[q] << " | " << numberText(r.reference[q]) << " | " << r.reference_kind[q] << " | "
          << orderText(r.order[q]) << " | " << orderText(r.order_in_time[q]) << " |\n";
    s << "\n| " << o.param << " | run time (s) |";
    for (const std::string& q : r.quantities) s << " " << q << " | error |";
    s << "\n|---|---|";
    for (std::size_t q = 0; q < r.quantities.size(); ++q) s << "---|---|";
    s << "\n";
    for (const ConvergenceRun& run : r.runs) {
        s << "| " << run.value << " | " << shortText(run.wall_seconds) << " |";
        for (std::size_t q = 0; q < r.quantities.size(); ++q) {
            // against a reference of 0 the error is absolute (relativeError)
            if (run.ok) s << " " << numberText(run.quantity[q]) << " | "
                          << (r.reference[q] == 0.0 ? shortText(run.error[q]) : shortText(100.0 * run.error[q]) + " %") << " |";
            else s << (q == 0 ? " failed: " + run.failure : std::string()) << " | |";
        }
        s << "\n";
    }
    if (o.budget) {
        s << "\n";
        if (r.recommended)
            s << "Cheapest within " << shortText(100.0 * *o.budget) << " % on every quantity: `" << o.param << " = "
              << r.runs[*r.recommended].value << "` (" << shortText(r.runs[*r.recommended].wall_seconds) << " s).\n";
        else
            s << "No run is within " << shortText(100.0 * *o.budget) << " % on every quantity.\n";
    }
    return s.str();
}

nlohmann::json jsonOf(const ConvergenceOptions& o, const ConvergenceResult& r) {
    nlohmann::json j;
    stampIdentity(j, io::kConvergenceFormat);
    j["scene"] = o.scene.string();
    j["param"] = o.param;
    j["sets"] = o.sets;
    j["tied"] = nlohmann::json::object();
    for (const auto& [key, factor] : o.tied) j["tied"][key] = factor;
    j["finer"] = o.finer_larger ? "larger" : "smaller";
    j["quantities"] = nlohmann::json::array();
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
        nlohmann::json e{{"name", r.quantities[q]}, {"reference", r.reference[q]}, {"reference_from", r.reference_kind[q]}};
        e["order"] = r.order[q] ? nlohmann::json(*r.order[q]) : nlohmann::json();
        e["order_in_time"] = r.order_in_time[q] ? nlohmann::json(*r.order_in_time[q]) : nlohmann::json();
        j["quantities"].push_back(e);
    }
    j["runs"] = nlohmann::json::array();
    for (std::size_t k = 0; k < r.runs.size(); ++k) {
        const ConvergenceRun& run = r.runs[k];
        nlohmann::json e{{"value", run.value}, {"h", run.h}, {"wall_seconds", run.wall_seconds}, {"ok", run.ok},
                         {"directory", "runs/" + directoryName(k, run.value)}};
        if (run.ok) {
            e["quantity"] = run.quantity;
            e["error"] = run.error;
        } else {
            e["failure"] = run.failure;
        }
        j["runs"].push_back(e);
    }
    if (o.budget) {
        j["budget"] = *o.budget;
        j["recommended"] = r.recommended ? nlohmann::json(r.runs[*r.recommended].value) : nlohmann::json();
    }
    return j;
}

/// The reference of each quantity: given, from a run, or the Richardson extrapolation of the three
/// finest stable runs (the finest run's value where it does not apply, saying why).
void chooseReferences(const ConvergenceOptions& o, ConvergenceResult& r) {
    const std::size_t nq = r.quantities.size();
    r.reference.assign(nq, 0.0);
    r.reference_kind.assign(nq, "");
    if (o.reference) {
        r.reference.assign(nq, *o.reference);
        r.reference_kind.assign(nq, "given (--reference)");
        return;
    }
    if (!o.reference_run.empty()) {
        const fs::path file = o.reference_run / "summary.json";
        std::ifstream in(file);
        nlohmann::json summary;
        try {
            summary = nlohmann::json::parse(in);
        } catch (const std::exception&) {
            throw sceneError(file.string(), "--reference-run", o.reference_run.string(), "no complete summary.json there");
        }
        requireFormat(summary, io::kSummaryFormat, file);
        for (std::size_t q = 0; q < nq; ++q) {
            const auto v = lookup(summary, r.quantities[q]);
            if (!v) throw sceneError(file.string(), "--quantity", r.quantities[q], "the reference run does not report it");
            r.reference[q] = *v;
            r.reference_kind[q] = "reference run " + o.reference_run.string();
        }
        return;
    }
    std::vector<std::size_t> ok;
    for (std::size_t k = 0; k < r.runs.size(); ++k)
        if (r.runs[k].ok) ok.push_back(k);
    std::sort(ok.begin(), ok.end(), [&](std::size_t a, std::size_t b) { return r.runs[a].h < r.runs[b].h; });
    for (std::size_t q = 0; q < nq; ++q) {
        std::optional<Richardson> x;
        if (ok.size() >= 3) {
            std::vector<double> h, v;
            for (std::size_t i = 0; i < 3; ++i) {
                h.push_back(r.runs[ok[i]].h);
                v.push_back(r.runs[ok[i]].quantity[q]);
            }
            x = richardson(h, v);
        }
        if (x) {
            r.reference[q] = x->value;
            r.reference_kind[q] = "Richardson of the three finest runs (p = " + shortText(x->order) + ")";
        } else {
            r.reference[q] = r.runs[ok.front()].quantity[q];
            r.reference_kind[q] = ok.size() >= 3 ? "the finest run (Richardson does not apply: the differences change sign or vanish)"
                                                 : "the finest run (Richardson needs three stable runs)";
        }
    }
}

}  // namespace

std::pair<std::string, double> parseTie(const std::string& file, const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw sceneError(file, "--with", text, "write KEY=FACTOR (particles.d_max=2)");
    return {text.substr(0, eq), numberOf(text.substr(eq + 1), "--with")};
}

ConvergenceResult runConvergence(const ConvergenceOptions& o) {
    const std::string file = o.scene.string();
    if (o.values.size() < 2) throw sceneError(file, "--values", std::to_string(o.values.size()) + " value(s)", "a study needs at least two values");
    if (o.param.empty()) throw sceneError(file, "--param", "", "name the knob to vary");
    requireResolutionKnob(file, "--param", o.param);
    for (const auto& [key, factor] : o.tied) {
        if (key.empty() || key == o.param) throw sceneError(file, "--with", key, "name another scene key than the knob");
        requireResolutionKnob(file, "--with", key);
        if (!(factor > 0.0) || !std::isfinite(factor))
            throw sceneError(file, "--with", key + "=" + numberText(factor), "the factor must be a positive number");
    }
    if (o.jobs < 1) throw sceneError(file, "--jobs", std::to_string(o.jobs), "needs at least 1 job");
    if (o.reference && !o.reference_run.empty())
        throw sceneError(file, "--reference", numberText(*o.reference), "give --reference or --reference-run, not both");
    if (o.budget && !(*o.budget > 0.0)) throw sceneError(file, "--budget", numberText(*o.budget), "must be a positive relative error");

    ConvergenceResult r;
    for (const std::string& v : o.values) {
        const double x = numberOf(v);
        if (!(x > 0.0)) throw sceneError(file, "--values", v, "a resolution knob must be positive");
        ConvergenceRun run;
        run.value = v;
        run.h = o.finer_larger ? 1.0 / x : x;
        r.runs.push_back(run);
    }
    // Every value must load (unknown keys and refused values stop the study before any run).
    for (const ConvergenceRun& run : r.runs) loadScene(o.scene, overridesFor(o, run.value));

    fs::create_directories(o.out / "runs");
    std::vector<nlohmann::json> summaries(r.runs.size());
    const int threads = o.threads > 0 ? o.threads : tbb::info::default_concurrency();
    std::mutex print;
    const auto report = [&](std::size_t k) {
        if (o.quiet) return;
        std::lock_guard lock(print);
        const ConvergenceRun& run = r.runs[k];
        std::cerr << "rubble convergence: " << o.param << " = " << run.value << ": "
                  << (run.ok ? shortText(run.wall_seconds) + " s" : "no result: " + run.failure) << "\n";
    };
    const auto runAt = [&](std::size_t k) {
        runOne(o, r.runs[k], o.out / "runs" / directoryName(k, r.runs[k].value), summaries[k]);
        report(k);
    };
    {
        tbb::task_arena all(threads);
        all.execute([&] { runAt(0); });
    }
    if (o.quantities.empty() && !r.runs[0].ok)
        throw sceneError(file, "--values", r.runs[0].value, "the first run has no result (" + r.runs[0].failure + "): name the --quantity to read");
    r.quantities = o.quantities.empty() ? defaultQuantities(summaries[0]) : o.quantities;
    if (r.quantities.empty())
        throw sceneError(file, "--quantity", "", "the scene reports no response: name a summary.json value (e.g. energy.max_balance_error)");
    if (r.runs[0].ok)
        for (const std::string& q : r.quantities)
            if (!lookup(summaries[0], q))
                throw sceneError(file, "--quantity", q, "the run does not report it (a number at this dotted path of summary.json)");

    const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(r.runs.size() - 1)));
    std::atomic<std::size_t> next{1};
    runParallelJobs(
        jobs, threads,
        [&]() -> std::optional<std::size_t> {
            const std::size_t k = next++;
            return k < r.runs.size() ? std::optional<std::size_t>(k) : std::nullopt;
        },
        runAt);

    std::size_t stable = 0;
    for (std::size_t k = 0; k < r.runs.size(); ++k) {
        ConvergenceRun& run = r.runs[k];
        if (!run.ok) continue;
        for (const std::string& q : r.quantities) {
            const auto v = lookup(summaries[k], q);
            if (!v) throw sceneError(file, "--quantity", q, "run " + run.value + " does not report it");
            run.quantity.push_back(*v);
        }
        ++stable;
    }
    if (stable < 2) throw sceneError(file, "--values", std::to_string(stable) + " stable run(s)", "an error needs at least two stable runs");
    chooseReferences(o, r);
    for (ConvergenceRun& run : r.runs)
        if (run.ok)
            for (std::size_t q = 0; q < r.quantities.size(); ++q) run.error.push_back(relativeError(run.quantity[q], r.reference[q]));
    for (std::size_t q = 0; q < r.quantities.size(); ++q) {
        std::vector<double> h, t, e;
        for (const ConvergenceRun& run : r.runs)
            if (run.ok) {
                h.push_back(run.h);
                t.push_back(run.wall_seconds);
                e.push_back(run.error[q]);
            }
        r.order.push_back(logLogSlope(h, e));
        r.order_in_time.push_back(logLogSlope(t, e));
    }
    if (o.budget) {
        std::vector<double> cost;
        std::vector<std::vector<double>> errors;
        for (const ConvergenceRun& run : r.runs) {
            cost.push_back(run.wall_seconds);
            errors.push_back(run.error);
        }
        r.recommended = cheapestWithin(cost, errors, *o.budget);
    }
    io::writeFileAtomically(o.out / "convergence.csv", csvText(o, r));
    io::writeFileAtomically(o.out / "convergence.md", markdownText(o, r));
    io::writeFileAtomically(o.out / "convergence.json", jsonOf(o, r).dump(2) + "\n");
    if (o.plots) runPlotScript("plot_convergence.py", {o.out.string()});
    return r;
}

}  // namespace rubble::app
