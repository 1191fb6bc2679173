// The CSV files and report.md of `rubble analyze --out DIR`, each written atomically (DESIGN.md "Contracts").
#include "rubble/app/analyze_output.hpp"

#include "rubble/analysis/campaign_report.hpp"
#include "rubble/analysis/quote_number.hpp"
#include "rubble/engine/io/atomic_file.hpp"

#include <cmath>
#include <sstream>

namespace rubble::app {

namespace {

using namespace rubble::analysis;
namespace fs = std::filesystem;

/// Shortest round-trip form; empty for a value that does not exist.
std::string cell(double x) { return std::isfinite(x) ? quoteNumber(x) : std::string(); }

std::string casesCsv(const CampaignAnalysis& a) {
    std::ostringstream out;
    out << "id,v,h,rho,drift_ratio_rear,d_wall,d_column,probability,state,vulnerability,table7_row";
    for (std::size_t m = 0; m < kIntensityMeasureCount; ++m)
        if (m != static_cast<std::size_t>(IntensityMeasure::h) && m != static_cast<std::size_t>(IntensityMeasure::v))
            out << "," << measureName(static_cast<IntensityMeasure>(m));
    out << "\n";
    for (const AssessedCase& c : a.cases) {
        out << c.input.id << "," << cell(c.input.v) << "," << cell(c.input.h) << "," << cell(c.input.rho) << ","
            << cell(c.input.drift_ratio_rear) << "," << cell(c.input.d_wall) << "," << cell(c.input.d_column) << ","
            << cell(c.input.probability) << "," << stateName(c.damage.state) << "," << cell(c.damage.vulnerability) << ","
            << c.damage.table_row;
        for (std::size_t m = 0; m < kIntensityMeasureCount; ++m)
            if (m != static_cast<std::size_t>(IntensityMeasure::h) && m != static_cast<std::size_t>(IntensityMeasure::v))
                out << "," << cell(c.intensity[m]);
        out << "\n";
    }
    return out.str();
}

std::string curveCsv(const VulnerabilityCurve& c) {
    std::ostringstream out;
    out << "x_lo,x_hi,x,V,cases,V_fit\n";
    for (const CurvePoint& p : c.points)
        out << cell(p.x_lo) << "," << cell(p.x_hi) << "," << cell(p.x) << "," << cell(p.V) << "," << p.cases << ","
            << (c.fit ? cell(c.fit->curve.vulnerability(p.x)) : std::string()) << "\n";
    return out.str();
}

std::string exceedanceCsv(const ExceedanceCurves& e) {
    std::ostringstream out;
    out << "x_lo,x_hi,x,cases,weight";
    for (DamageState s : kExceededStates) out << ",p_" << stateName(s);
    for (DamageState s : kExceededStates) out << ",fit_" << stateName(s);
    out << "\n";
    for (const ExceedanceInterval& in : e.intervals) {
        out << cell(in.x_lo) << "," << cell(in.x_hi) << "," << cell(in.x) << "," << in.cases << "," << cell(in.weight);
        for (double p : in.p) out << "," << cell(p);
        for (const StateExceedance& s : e.states) out << "," << (s.fit ? cell(s.fit->curve.probability(in.x)) : std::string());
        out << "\n";
    }
    return out.str();
}

std::string surfaceCsv(const SurfaceResult& s) {
    std::ostringstream out;
    out << "h,v,V\n";
    if (s.values.empty()) return out.str();
    for (int j = 0; j < s.grid.nv; ++j)
        for (int i = 0; i < s.grid.nh; ++i)
            out << cell(s.grid.h(i)) << "," << cell(s.grid.v(j)) << ","
                << cell(s.values[static_cast<std::size_t>(j * s.grid.nh + i)]) << "\n";
    return out.str();
}

}  // namespace

void writeAnalysisFiles(const fs::path& dir, const CampaignAnalysis& a, const AnalysisInputLabel& input) {
    fs::create_directories(dir / "curves");
    fs::create_directories(dir / "exceedance");
    io::writeFileAtomically(dir / "analysis.json", analysisJson(a, input));
    io::writeFileAtomically(dir / "cases.csv", casesCsv(a));
    for (const VulnerabilityCurve& c : a.curves)
        io::writeFileAtomically(
            dir / "curves" / (std::string(measureName(c.measure)) + "_" + std::string(curveKindName(c.kind)) + ".csv"),
            curveCsv(c));
    for (const ExceedanceCurves& e : a.exceedance)
        io::writeFileAtomically(dir / "exceedance" / (std::string(measureName(e.measure)) + ".csv"), exceedanceCsv(e));
    io::writeFileAtomically(dir / "surface.csv", surfaceCsv(a.surface));
    io::writeFileAtomically(dir / "report.md", campaignReport(a, input.path, input.notes));
}

}  // namespace rubble::app
