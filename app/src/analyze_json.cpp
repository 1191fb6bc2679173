// analysis.json of `rubble analyze` (DESIGN.md: cases, curves, exceedance, surface), every number of the
// analysis; non-finite or missing values are null.
#include "rubble/app/analyze_output.hpp"

#include "rubble/analysis/published_values.hpp"
#include "rubble/app/json_identity.hpp"
#include "rubble/engine/io/file_format.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace rubble::app {

namespace {

using namespace rubble::analysis;
using nlohmann::json;

json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json number(const std::optional<double>& x) { return x ? number(*x) : json(nullptr); }

json caseJson(const AssessedCase& c) {
    json intensity = json::object();
    for (std::size_t m = 0; m < kIntensityMeasureCount; ++m)
        intensity[std::string(measureName(static_cast<IntensityMeasure>(m)))] = number(c.intensity[m]);
    return {{"id", c.input.id},
            {"v", c.input.v},
            {"h", c.input.h},
            {"rho", c.input.rho},
            {"drift_ratio_rear", c.input.drift_ratio_rear},
            {"d_wall", c.input.d_wall},
            {"d_column", c.input.d_column},
            {"probability", c.input.probability},
            {"state", stateName(c.damage.state)},
            {"vulnerability", c.damage.vulnerability},
            {"table7_row", c.damage.table_row},
            {"intensity", intensity}};
}

json curveJson(const VulnerabilityCurve& c) {
    json points = json::array();
    for (const CurvePoint& p : c.points)
        points.push_back({{"x_lo", p.x_lo}, {"x_hi", p.x_hi}, {"x", p.x}, {"V", p.V}, {"cases", p.cases}});
    json out = {{"measure", measureName(c.measure)}, {"kind", curveKindName(c.kind)}, {"width", c.width}};
    if (c.fit) {
        out["a"] = number(c.fit->curve.a);
        out["b"] = number(c.fit->curve.b);
        out["r2"] = number(c.fit->r2);
        out["x_at_0_8"] = number(c.fit->curve.intensityAt(0.8));
        out["se_a"] = number(c.fit->se_a);
        out["se_b"] = number(c.fit->se_b);
        out["rms"] = number(c.fit->rms);
        out["iterations"] = c.fit->iterations;
    } else {
        for (const char* key : {"a", "b", "r2", "x_at_0_8"}) out[key] = nullptr;
        out["error"] = c.fit_error;
    }
    if (const auto p = publishedCurve(c.measure, c.kind)) {
        const CurveConsistency check = checkPublishedCurve(*p);
        out["published"] = {{"a", p->a},
                            {"b", p->b},
                            {"r2", p->r2},
                            {"x_at_0_8", p->x_at_0_8},
                            {"x_at_0_8_from_a_b", check.computed},
                            {"consistent", check.consistent}};
    }
    out["points"] = points;
    return out;
}

json surfaceJson(const SurfaceResult& s) {
    json values = json::array();
    for (int j = 0; j < s.grid.nv && !s.values.empty(); ++j) {
        json row = json::array();
        for (int i = 0; i < s.grid.nh; ++i) row.push_back(number(s.values[static_cast<std::size_t>(j * s.grid.nh + i)]));
        values.push_back(row);
    }
    json out = {{"method", "loess"},
                {"weights", "tricube"},
                {"degree", s.options.degree},
                {"span", s.options.span},
                {"normalisation", normalisationName(s.options.normalisation)},
                {"grid", {{"h_min", s.grid.h_min}, {"h_max", s.grid.h_max}, {"nh", s.grid.nh},
                          {"v_min", s.grid.v_min}, {"v_max", s.grid.v_max}, {"nv", s.grid.nv}}},
                {"values_by_v_then_h", values}};
    if (s.values.empty()) {
        out["loo_rmse"] = nullptr;
        out["r2"] = nullptr;
        out["error"] = s.error;
    } else {
        out["loo_rmse"] = number(s.loo_rmse);
        out["r2"] = number(s.r2);
    }
    return out;
}

}  // namespace

std::string analysisJson(const CampaignAnalysis& a, const AnalysisInputLabel& input) {
    json cases = json::array();
    for (const AssessedCase& c : a.cases) cases.push_back(caseJson(c));
    json curves = json::array();
    for (const VulnerabilityCurve& c : a.curves) curves.push_back(curveJson(c));
    json exceedance = json::array(), intervals = json::array();
    for (const ExceedanceCurves& e : a.exceedance) {
        for (const StateExceedance& s : e.states) {
            json entry = {{"measure", measureName(e.measure)},
                          {"state", stateName(s.state)},
                          {"x_at_0_8", number(s.x_at_0_8)},
                          {"x_at_0_8_intervals", number(s.x_at_0_8_empirical)},
                          {"mu", s.fit ? number(s.fit->curve.mu) : json(nullptr)},
                          {"sigma", s.fit ? number(s.fit->curve.sigma) : json(nullptr)},
                          {"se_mu", s.fit ? number(s.fit->se_mu) : json(nullptr)},
                          {"se_sigma", s.fit ? number(s.fit->se_sigma) : json(nullptr)},
                          {"r2_intervals", s.fit ? number(s.r2) : json(nullptr)},
                          {"width", e.width},
                          {"published_x_at_0_8", number(publishedExceedance(e.measure, s.state))}};
            if (!s.fit) entry["error"] = s.fit_error;
            exceedance.push_back(entry);
        }
        json rows = json::array();
        for (const ExceedanceInterval& in : e.intervals) {
            json p = json::object();
            for (std::size_t k = 0; k < kExceededStates.size(); ++k) p[std::string(stateName(kExceededStates[k]))] = in.p[k];
            rows.push_back({{"x_lo", in.x_lo}, {"x_hi", in.x_hi}, {"x", in.x}, {"cases", in.cases}, {"weight", in.weight},
                            {"p_exceed", p}});
        }
        intervals.push_back({{"measure", measureName(e.measure)}, {"width", e.width}, {"intervals", rows}});
    }
    const AnalysisOptions& o = a.options;
    const json options = {
        {"weighting", o.exceedance.weighting == CaseWeighting::counts ? "counts" : "probability"},
        {"interval_x", o.curves.suggested_position == IntervalPosition::mean ? "mean" : "centre"},
        {"sampled_range", {{"v_min", o.range.v_min}, {"v_max", o.range.v_max}, {"h_min", o.range.h_min}, {"h_max", o.range.h_max}}},
        {"reference_scales", {{"h0", o.scales.h0}, {"v0", o.scales.v0}, {"g", o.scales.g}}},
        {"units", {{"rhov2", "kPa"}, {"hv", "m^2/s"}, {"hv2", "m^3/s^2"}, {"h", "m"}, {"v", "m/s"}}}};
    json out = {{"input", input.path},  {"input_notes", input.notes}, {"options", options}, {"cases", cases},
                      {"curves", curves},   {"exceedance", exceedance}, {"exceedance_intervals", intervals},
                      {"surface", surfaceJson(a.surface)}};
    stampIdentity(out, io::kAnalysisFormat);
    return out.dump(1) + "\n";
}

}  // namespace rubble::app
