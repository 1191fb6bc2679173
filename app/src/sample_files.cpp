// CSV and JSON renderings of samples and comparisons (%.17g: bit-exact round trip).
#include "rubble/app/sample_files.hpp"

#include <cstdio>

namespace rubble::app {

namespace {
std::string exact(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return buffer;
}
std::string spreadCells(const sampling::Spread& s) {
    std::string out;
    for (const double v : {s.median, s.p10, s.p90}) out.append(",").append(exact(v));
    return out;
}
std::string spreadHeader(const std::string& name) {
    std::string out;
    for (const char* suffix : {"_median", "_p10", "_p90"}) out.append(",").append(name).append(suffix);
    return out;
}

const char* familyName(sampling::Family f) {
    switch (f) {
        case sampling::Family::uniform: return "uniform";
        case sampling::Family::normal: return "normal";
        case sampling::Family::lognormal: break;
    }
    return "lognormal";
}
}  // namespace

std::string pointsCsv(const sampling::RandomVector& x, const sampling::PointMatrix& points, const Eigen::VectorXd& p) {
    std::string out;
    for (const auto& m : x) out += m.name() + ",";
    out += "probability\n";
    for (Eigen::Index q = 0; q < points.rows(); ++q) {
        for (Eigen::Index j = 0; j < points.cols(); ++j) out += exact(points(q, j)) + ",";
        out += exact(p(q)) + "\n";
    }
    return out;
}

std::string comparisonCsv(const std::vector<sampling::ComparisonRow>& rows) {
    std::string out = "method,weights,n,draws" + spreadHeader("d_gf") + spreadHeader("mean_error") +
                      spreadHeader("sd_error") + spreadHeader("skewness_error") + spreadHeader("kurtosis_error") +
                      spreadHeader("seconds") + "\n";
    for (const auto& r : rows)
        out += r.method + "," + r.weights + "," + std::to_string(r.n) + "," + std::to_string(r.draws) + spreadCells(r.d_gf) +
               spreadCells(r.mean_error) + spreadCells(r.sd_error) + spreadCells(r.skewness_error) +
               spreadCells(r.kurtosis_error) + spreadCells(r.seconds) + "\n";
    return out;
}

nlohmann::json variablesJson(const sampling::RandomVector& x) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& m : x)
        out.push_back({{"name", m.name()},
                       {"family", familyName(m.family())},
                       {"describe", m.describe()},
                       {"first", m.first()},
                       {"second", m.second()},
                       {"mean", m.mean()},
                       {"sd", m.sd()}});
    return out;
}

nlohmann::json sampleJson(const std::string& method, const sampling::RandomVector& x, const sampling::Sample& s) {
    nlohmann::json moments = nlohmann::json::object();
    for (std::size_t j = 0; j < x.size(); ++j) {
        const auto& e = s.moment_errors[j];
        moments[x[j].name()] = {{"mean", e.mean}, {"sd", e.sd}, {"skewness", e.skewness}, {"excess_kurtosis", e.excess_kurtosis}};
    }
    nlohmann::json out{{"method", method},
                       {"n", s.points.rows()},
                       {"d_gf", s.discrepancy.d_gf},
                       {"d_gf_equal_weights", s.d_gf_equal},
                       {"moment_errors", moments}};
    if (s.gf) {
        out["gf_steps"] = {{"d_gf_sobol", s.gf->d_gf_sobol},
                           {"d_gf_mid_rank", s.gf->d_gf_mid_rank},
                           {"d_gf_assigned", s.gf->d_gf_assigned},
                           {"d_gf_recomputed", s.gf->d_gf_recomputed}};
    }
    return out;
}

}  // namespace rubble::app
