// `rubble sample --method gf|sobol|lhs|mcs --n N [--seed S] --out FILE.csv [--json]`, and
// `rubble sample --compare --out DIR`: every method over n with D_GF, moment errors, times and plots.
#include "rubble/app/plot_script.hpp"
#include "rubble/app/sample_files.hpp"
#include "rubble/app/scene_error.hpp"
#include "rubble/app/subcommand.hpp"
#include "rubble/app/variables_file.hpp"
#include "rubble/engine/io/atomic_file.hpp"

#include <tbb/global_control.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace rubble::app {

namespace {

/// Bounds that keep a request within memory: n points take 24 n bytes per copy, and the Voronoi
/// step holds its integration points twice (48 bytes each in three dimensions) while it builds them.
constexpr long long kMaxPoints = 10'000'000;
constexpr std::size_t kMaxIntegrationPoints = std::size_t{1} << 26;

struct SampleArguments {
    std::string method = "gf";
    long long n = 134;
    std::uint64_t seed = 1;
    std::string out;
    std::string variables;
    bool json = false, quiet = false, compare = false, scramble = false;
    std::optional<std::size_t> integration_points;
    std::string space = "standardised", probabilities = "recomputed", weights = "equal", lhs = "random";
    std::uint64_t skip = 0;
    int threads = 0;
    std::vector<long long> n_values{16, 32, 64, 128, 134, 256, 512};
    int seeds = 50;
};

sampling::RandomVector variablesOf(const SampleArguments& a) {
    if (a.variables.empty()) return sampling::studyVariables();
    try {
        return readVariables(a.variables);
    } catch (const std::invalid_argument& e) {  // a Marginal's own check (e.g. a non-finite bound)
        throw SceneError(a.variables + ": " + e.what());
    }
}

sampling::SampleRequest requestOf(const SampleArguments& a) {
    if (a.n < 2) throw sceneError("sample", "--n", std::to_string(a.n), "needs at least 2 points");
    if (a.n > kMaxPoints) throw sceneError("sample", "--n", std::to_string(a.n), "at most " + std::to_string(kMaxPoints) + " points");
    sampling::SampleRequest r;
    r.method = sampling::methodFromName(a.method);
    r.n = static_cast<Eigen::Index>(a.n);
    r.seed = a.seed;
    r.lhs = a.lhs == "centred" ? sampling::LhsVariant::centred : sampling::LhsVariant::random;
    r.weights = a.weights == "voronoi" ? sampling::BaselineWeights::voronoi : sampling::BaselineWeights::equal;
    r.gf.space = a.space == "unit-cube" ? sampling::VoronoiSpace::unit_cube : sampling::VoronoiSpace::standardised;
    r.gf.final_probabilities =
        a.probabilities == "kept" ? sampling::FinalProbabilities::kept : sampling::FinalProbabilities::recomputed;
    r.gf.integration_points = a.integration_points.value_or(r.gf.integration_points);
    r.gf.sobol.skip = a.skip;
    r.gf.sobol.scramble = a.scramble;
    return r;
}

std::string fixed(const char* format, double v) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, format, v);
    return buffer;
}

void printSummary(const SampleArguments& a, const sampling::RandomVector& x, const sampling::Sample& s) {
    std::cout << "rubble sample: " << a.method << ", n = " << s.points.rows() << " -> " << a.out << "\n";
    std::cout << "  D_GF = " << fixed("%.5f", s.discrepancy.d_gf) << " under the file's probabilities ("
              << (a.method == "gf" ? a.probabilities : a.weights) << "); " << fixed("%.5f", s.d_gf_equal)
              << " with 1/n each\n";
    if (s.gf)
        std::cout << "  GF steps: Sobol (Eq. 9) " << fixed("%.5f", s.gf->d_gf_sobol) << ", mid-ranks (Eq. 10) "
                  << fixed("%.5f", s.gf->d_gf_mid_rank) << ", Eq. 11 with step-3 P " << fixed("%.5f", s.gf->d_gf_assigned)
                  << ", with P recomputed " << fixed("%.5f", s.gf->d_gf_recomputed) << "\n";
    std::cout << "  moment errors      mean        sd  skewness  ex.kurtosis\n";
    for (std::size_t j = 0; j < x.size(); ++j) {
        const auto& e = s.moment_errors[j];
        std::printf("  %-12s %8.3f %% %7.3f %% %+9.4f %+12.4f\n", x[j].name().c_str(), 100 * e.mean, 100 * e.sd, e.skewness,
                    e.excess_kurtosis);
    }
    std::fflush(stdout);
}

int sampleOnce(const SampleArguments& a) {
    if (a.out.empty()) throw sceneError("sample", "--out", "", "needs the CSV file to write");
    const sampling::RandomVector x = variablesOf(a);
    const sampling::Sample s = sampling::drawSample(x, requestOf(a));
    io::writeFileAtomically(a.out, pointsCsv(x, s.points, s.probability));
    if (!a.quiet) printSummary(a, x, s);
    if (a.json) std::cout << sampleJson(a.method, x, s).dump() << std::endl;
    return 0;
}

int compare(const SampleArguments& a) {
    if (a.out.empty()) throw sceneError("sample", "--out", "", "--compare needs the folder to write");
    for (long long n : a.n_values)
        if (n < 2 || n > kMaxPoints)
            throw sceneError("sample", "--n-values", std::to_string(n), "each n must be in [2, " + std::to_string(kMaxPoints) + "]");
    if (a.seeds < 1) throw sceneError("sample", "--seeds", std::to_string(a.seeds), "needs at least 1 seed");
    const sampling::RandomVector x = variablesOf(a);
    const std::filesystem::path dir(a.out);
    std::filesystem::create_directories(dir);
    sampling::ComparisonOptions o;
    o.n_values.assign(a.n_values.begin(), a.n_values.end());
    o.seeds = a.seeds;
    o.integration_points = a.integration_points.value_or(o.integration_points);
    sampling::SampleRequest r = requestOf(a);
    o.space = r.gf.space;
    o.lhs = r.lhs;
    const sampling::VoronoiProbabilities voronoi(x, o.space, o.integration_points);  // one integrator for all
    const auto rows = sampling::compareMethods(x, o, voronoi);
    io::writeFileAtomically(dir / "compare.csv", comparisonCsv(rows));
    io::writeFileAtomically(dir / "variables.json", variablesJson(x).dump(2) + "\n");
    // Fig. 9's point sets at --n: each method once (seed --seed), with Voronoi probabilities.
    r.gf.integration_points = o.integration_points;
    r.weights = sampling::BaselineWeights::voronoi;
    for (const char* m : {"gf", "sobol", "lhs", "mcs"}) {
        r.method = sampling::methodFromName(m);
        const sampling::Sample s = sampling::drawSample(x, r, voronoi);
        io::writeFileAtomically(dir / (std::string("points_") + m + ".csv"), pointsCsv(x, s.points, s.probability));
    }
    runPlotScript("plot_sampling.py", {dir.string()});
    if (!a.quiet) {
        std::cout << "rubble sample --compare: " << rows.size() << " rows -> " << (dir / "compare.csv").string()
                  << ", plots " << (dir / "d_gf_vs_n.png").string() << ", " << (dir / "marginals.png").string() << "\n";
        std::cout << "  method  weights     n   draws  D_GF median [p10, p90]\n";
        for (const auto& row : rows)
            if (row.n == r.n)
                std::printf("  %-6s  %-10s %4lld %5d   %.5f [%.5f, %.5f]\n", row.method.c_str(), row.weights.c_str(),
                            static_cast<long long>(row.n), row.draws, row.d_gf.median, row.d_gf.p10, row.d_gf.p90);
        std::fflush(stdout);
    }
    return 0;
}

int sampleCommand(const SampleArguments& a) {
    std::optional<tbb::global_control> threads;
    if (a.threads > 0) threads.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(a.threads));
    try {
        return a.compare ? compare(a) : sampleOnce(a);
    } catch (const std::invalid_argument& e) {
        throw SceneError(std::string("sample: ") + e.what());
    }
}

}  // namespace

Subcommand addSampleCommand(CLI::App& app) {
    auto a = std::make_shared<SampleArguments>();
    CLI::App* c = app.add_subcommand("sample", "GF-discrepancy, Sobol, LHS or Monte Carlo points of the random variables");
    c->add_option("--method", a->method, "gf | sobol | lhs | mcs (default gf)")->check(CLI::IsMember({"gf", "sobol", "lhs", "mcs"}));
    c->add_option("--n", a->n, "number of points (default 134)");
    c->add_option("--seed", a->seed, "seed of MCS, LHS and scrambled Sobol (default 1)");
    c->add_option("-o,--out", a->out, "CSV file (columns: variables, probability); with --compare a folder");
    c->add_option("--variables", a->variables, "TOML file of [[variables]] (default: the study's v, h, rho)");
    c->add_flag("--json", a->json, "print {method, n, d_gf, moment_errors} as JSON on the last line");
    c->add_flag("-q,--quiet", a->quiet, "no summary");
    c->add_option("--integration-points", a->integration_points,
                  "points of the Voronoi integration (default 2^21; 2^17 with --compare)")
        ->check(CLI::Range(std::size_t{1}, kMaxIntegrationPoints));
    c->add_option("--voronoi-space", a->space, "standardised | unit-cube (default standardised)")
        ->check(CLI::IsMember({"standardised", "unit-cube"}));
    c->add_option("--probabilities", a->probabilities, "GF's final probabilities: recomputed | kept (default recomputed)")
        ->check(CLI::IsMember({"recomputed", "kept"}));
    c->add_option("--weights", a->weights, "baselines' probabilities: equal | voronoi (default equal)")
        ->check(CLI::IsMember({"equal", "voronoi"}));
    c->add_option("--lhs", a->lhs, "random | centred Latin hypercube (default random)")->check(CLI::IsMember({"random", "centred"}));
    c->add_flag("--scramble", a->scramble, "scramble the Sobol points (linear matrix scramble + digital shift, from --seed)");
    c->add_option("--skip", a->skip, "Sobol points skipped after the origin (default 0)");
    c->add_option("-t,--threads", a->threads, "worker threads (default: all)")->check(CLI::Range(1, 1024));
    c->add_flag("--compare", a->compare, "compare every method over --n-values (MCS and LHS over --seeds)");
    c->add_option("--n-values", a->n_values, "n of the comparison (default 16,32,64,128,134,256,512)")->delimiter(',');
    c->add_option("--seeds", a->seeds, "MCS and LHS draws per n in the comparison (default 50)")->check(CLI::Range(1, 10000));
    return {c, [a] { return sampleCommand(*a); }};
}

}  // namespace rubble::app
