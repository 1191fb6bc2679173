// The whole analysis of a SYNTHETIC campaign (tests/unit/analysis/synthetic_campaign.hpp; not
// simulation results): input order kept, every part computed, refusal of an all-intact campaign, report.
#include "rubble/analysis/campaign_analysis.hpp"
#include "rubble/analysis/campaign_report.hpp"
#include "rubble/analysis/fit_error.hpp"
#include "unit/analysis/synthetic_campaign.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace rubble::analysis;

TEST(AnalysisCampaign, SyntheticCampaignGivesEveryPart) {
    const auto cases = rubble::test::syntheticCampaign();
    const CampaignAnalysis a = analyseCampaign(cases);
    ASSERT_EQ(a.cases.size(), cases.size());
    std::array<int, 5> count{};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        EXPECT_EQ(a.cases[i].input.v, cases[i].v) << "cases keep the input order";
        EXPECT_EQ(a.cases[i].input.h, cases[i].h);
        EXPECT_EQ(a.cases[i].damage.vulnerability, assessDamage(cases[i]).vulnerability);
        EXPECT_EQ(a.cases[i].intensity[static_cast<std::size_t>(IntensityMeasure::hv2)], cases[i].h * cases[i].v * cases[i].v);
        ++count[static_cast<std::size_t>(a.cases[i].damage.state) - 1];
    }
    for (int k = 0; k < 5; ++k) EXPECT_GT(count[static_cast<std::size_t>(k)], 0) << "state L" << k + 1 << " occurs";
    ASSERT_EQ(a.curves.size(), 12u);
    for (std::size_t i = 0; i < a.curves.size(); i += 2) {
        const VulnerabilityCurve &limit = a.curves[i], &suggested = a.curves[i + 1];
        EXPECT_EQ(limit.measure, kCurveMeasures[i / 2]);
        EXPECT_EQ(limit.kind, CurveKind::limit);
        EXPECT_EQ(suggested.kind, CurveKind::suggested);
        ASSERT_TRUE(limit.fit.has_value()) << limit.fit_error;
        ASSERT_TRUE(suggested.fit.has_value()) << suggested.fit_error;
        // The limit points lie on or above the suggested ones, so its curve reaches 0.8 first.
        EXPECT_LT(limit.fit->curve.intensityAt(0.8), suggested.fit->curve.intensityAt(0.8)) << measureName(limit.measure);
        EXPECT_GT(suggested.fit->r2, 0.5);
    }
    ASSERT_FALSE(a.surface.values.empty()) << a.surface.error;
    EXPECT_EQ(a.surface.values.size(), 50u * 45u);
    EXPECT_GT(a.surface.loo_rmse, 0.0);
    EXPECT_LT(a.surface.loo_rmse, 0.2);
    EXPECT_EQ(a.exceedance.size(), 4u);
}

TEST(AnalysisCampaign, AllIntactCampaignIsRefused) {
    auto cases = rubble::test::syntheticCampaign({20, 1, 0.25});
    for (auto& c : cases) c.drift_ratio_rear = c.d_wall = c.d_column = 0.0;
    try {
        analyseCampaign(cases);
        FAIL() << "an all-intact campaign was analysed";
    } catch (const FitError& e) {
        EXPECT_NE(std::string(e.what()).find("all 20 cases are intact"), std::string::npos) << e.what();
    }
}

TEST(AnalysisCampaign, ReportPutsTheCurvesNextToThePublishedValuesAndFlagsTheHvLimitPair) {
    const std::string report = campaignReport(analyseCampaign(rubble::test::syntheticCampaign()), "synthetic.csv");
    EXPECT_NE(report.find("| h (m) | limit |"), std::string::npos);
    EXPECT_NE(report.find("| 2.36 |"), std::string::npos) << "published h limit threshold";
    EXPECT_NE(report.find("| 157.16 |"), std::string::npos) << "published rho v^2 suggested threshold";
    std::size_t flags = 0;
    for (std::size_t at = report.find("**INCONSISTENT**"); at != std::string::npos; at = report.find("**INCONSISTENT**", at + 1)) ++flags;
    EXPECT_EQ(flags, 1u);
    EXPECT_NE(report.find("**Flag:** the published limit pair for h v"), std::string::npos) << report;
    EXPECT_NE(report.find("21.18"), std::string::npos);
    EXPECT_NE(report.find("kPa"), std::string::npos);
    EXPECT_NE(report.find("leave-one-out"), std::string::npos);
}

}  // namespace
