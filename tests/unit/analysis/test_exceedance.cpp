// Exceedance probabilities per damage state (PAPER.md §10, Table 9) and their lognormal fits:
// a hand-computed interval, monotone in the state and within [0, 1], weights, fit recovery, refusals.
#include "rubble/analysis/campaign_analysis.hpp"
#include "rubble/analysis/exceedance.hpp"
#include "rubble/analysis/fit_error.hpp"
#include "rubble/analysis/lognormal_fit.hpp"
#include "unit/analysis/synthetic_campaign.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace rubble::analysis;

TEST(Exceedance, OneIntervalByHand) {
    // Five cases in [3, 6): L1, L2, L3, L3, L5 -> P(>= L2) = 4/5, P(>= L3) = 3/5, P(>= L4) = P(>= L5) = 1/5.
    const std::vector<double> x{3.0, 4.0, 4.5, 5.0, 5.9};
    const std::vector<DamageState> s{DamageState::L1, DamageState::L2, DamageState::L3, DamageState::L3, DamageState::L5};
    const std::vector<double> w(5, 1.0);
    const ExceedanceCurves e = exceedanceCurves(IntensityMeasure::hv, x, s, w, 3.0, CaseWeighting::counts);
    ASSERT_EQ(e.intervals.size(), 1u);
    EXPECT_EQ(e.intervals[0].x_lo, 3.0);
    EXPECT_EQ(e.intervals[0].x_hi, 6.0);
    EXPECT_EQ(e.intervals[0].cases, 5u);
    EXPECT_NEAR(e.intervals[0].x, 22.4 / 5.0, 1e-15);
    EXPECT_NEAR(e.intervals[0].p[0], 0.8, 1e-15);
    EXPECT_NEAR(e.intervals[0].p[1], 0.6, 1e-15);
    EXPECT_NEAR(e.intervals[0].p[2], 0.2, 1e-15);
    EXPECT_NEAR(e.intervals[0].p[3], 0.2, 1e-15);
}

TEST(Exceedance, ProbabilitiesAreMonotoneAcrossStatesAndWithinZeroAndOne) {
    for (std::uint32_t seed : {1u, 2u, 3u}) {
        const auto cases = rubble::test::syntheticCampaign({134, seed, 0.25});
        rubble::test::PortableRandom random(seed + 100);
        std::vector<double> weights;
        for (std::size_t i = 0; i < cases.size(); ++i) weights.push_back(random.uniform());
        std::vector<DamageState> states;
        for (const auto& c : cases) states.push_back(assessDamage(c).state);
        for (IntensityMeasure m : kExceedanceMeasures) {
            std::vector<double> x;
            for (const auto& c : cases) x.push_back(intensity(m, c.v, c.h, c.rho));
            for (CaseWeighting weighting : {CaseWeighting::counts, CaseWeighting::probability}) {
                const ExceedanceCurves e = exceedanceCurves(m, x, states, weights, defaultExceedanceWidth(m), weighting);
                std::size_t total = 0;
                for (const ExceedanceInterval& in : e.intervals) {
                    total += in.cases;
                    EXPECT_LE(in.p[0], 1.0);
                    for (std::size_t k = 1; k < 4; ++k) EXPECT_LE(in.p[k], in.p[k - 1]) << measureName(m);
                    EXPECT_GE(in.p[3], 0.0);
                }
                EXPECT_EQ(total, cases.size());
                // The fitted curves are probabilities too.
                for (const StateExceedance& s : e.states)
                    if (s.fit)
                        for (double t : {0.5, 1.0, 2.0}) {
                            const double p = s.fit->curve.probability(t * std::exp(s.fit->curve.mu));
                            EXPECT_GE(p, 0.0);
                            EXPECT_LE(p, 1.0);
                        }
            }
        }
    }
}

TEST(Exceedance, ProbabilityWeightingEqualsRepeatingACase) {
    // Weight 2 on one case equals that case counted twice.
    const std::vector<double> x{1.0, 1.5, 2.0, 2.5};
    const std::vector<DamageState> s{DamageState::L1, DamageState::L2, DamageState::L4, DamageState::L5};
    const auto weighted = exceedanceCurves(IntensityMeasure::hv, x, s, std::vector<double>{1, 1, 2, 1}, 3.0,
                                           CaseWeighting::probability);
    const auto repeated = exceedanceCurves(IntensityMeasure::hv, std::vector<double>{1.0, 1.5, 2.0, 2.0, 2.5},
                                           std::vector<DamageState>{s[0], s[1], s[2], s[2], s[3]},
                                           std::vector<double>(5, 1.0), 3.0, CaseWeighting::counts);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR(weighted.intervals[0].p[k], repeated.intervals[0].p[k], 1e-15);
}

TEST(Exceedance, TheStudysIntervalWidths) {
    EXPECT_EQ(defaultExceedanceWidth(IntensityMeasure::hv), 3.0);
    EXPECT_EQ(defaultExceedanceWidth(IntensityMeasure::hv2), 12.0);
    EXPECT_EQ(defaultExceedanceWidth(IntensityMeasure::fr_h_h0), 0.1);
    EXPECT_EQ(defaultExceedanceWidth(IntensityMeasure::fr_hv_h0v0), 0.15);
}

TEST(ExceedanceLognormalFit, ExactFractionsGiveTheCurveAndItsPointEightThreshold) {
    // With y_i = P(x_i) exactly the score vanishes at the true curve, so the maximum is the truth.
    const LognormalCurve truth{std::log(20.0), 0.35};
    std::vector<double> x, y, w;
    for (int i = 1; i <= 40; ++i) {
        x.push_back(1.5 * i);
        y.push_back(truth.probability(x.back()));
        w.push_back(1.0 + i % 3);
    }
    const LognormalFit fit = lognormalFit(x, y, w);
    EXPECT_NEAR(fit.curve.mu, truth.mu, 1e-6 * truth.mu);  // the scoring stops within 1e-6 of the maximum
    EXPECT_NEAR(fit.curve.sigma, truth.sigma, 1e-6);
    // x(0.8) = exp(mu + sigma z_0.8), z_0.8 = 0.8416212335729143 (standard normal quantile).
    EXPECT_NEAR(normalQuantile(0.8), 0.8416212335729143, 1e-15);
    EXPECT_NEAR(fit.curve.intensityAt(0.8), 20.0 * std::exp(0.35 * 0.8416212335729143), 1e-4);
}

TEST(ExceedanceLognormalFit, RecoversTheCurveFromSimulatedCasesWithinItsStandardErrors) {
    // 3000 cases with x log-uniform over [5, 80] that reach the state with probability P(x).
    const LognormalCurve truth{std::log(25.0), 0.4};
    rubble::test::PortableRandom random(21);
    std::vector<double> x, y, w(3000, 1.0);
    for (int i = 0; i < 3000; ++i) {
        x.push_back(5.0 * std::pow(16.0, random.uniform()));
        y.push_back(random.uniform() < truth.probability(x.back()) ? 1.0 : 0.0);
    }
    const LognormalFit fit = lognormalFit(x, y, w);
    EXPECT_LT(std::abs(fit.curve.mu - truth.mu), 4.0 * fit.se_mu) << fit.curve.mu << " +- " << fit.se_mu;
    EXPECT_LT(std::abs(fit.curve.sigma - truth.sigma), 4.0 * fit.se_sigma) << fit.curve.sigma << " +- " << fit.se_sigma;
    EXPECT_LT(fit.se_sigma, 0.05);  // the check has teeth: the standard errors are small
    EXPECT_LT(fit.se_mu, 0.05);
}

TEST(ExceedanceLognormalFit, RefusesCasesThatDoNotDetermineTheCurve) {
    const std::vector<double> x{3, 6, 9, 12, 15}, w(5, 1.0);
    EXPECT_THROW(lognormalFit(x, std::vector<double>{1, 1, 1, 1, 1}, w), FitError);  // every case reached it
    EXPECT_THROW(lognormalFit(x, std::vector<double>{0, 0, 0, 0, 0}, w), FitError);  // none did
    try {
        lognormalFit(x, std::vector<double>{0, 0, 1, 1, 1}, w);  // separated between 6 and 9: sigma -> 0
        FAIL() << "perfectly separated cases were fitted";
    } catch (const FitError& e) {
        EXPECT_NE(std::string(e.what()).find("separate perfectly"), std::string::npos) << e.what();
    }
    EXPECT_THROW(lognormalFit(x, std::vector<double>{1, 1, 0, 1, 0}, w), FitError);  // falls with x
    EXPECT_THROW(lognormalFit(std::vector<double>{0, 6, 9, 12, 15}, std::vector<double>{0, 0, 1, 0, 1}, w),
                 std::invalid_argument);
    EXPECT_THROW(lognormalFit(x, std::vector<double>{0, 0.5, 1.5, 1, 1}, w), std::invalid_argument);
}

TEST(Exceedance, ThresholdsOfTheSyntheticCampaignRiseWithTheState) {
    // In the synthetic campaign damage grows with the load, so a higher state is reached at a larger
    // intensity wherever both thresholds were determined.
    const auto analysis = analyseCampaign(rubble::test::syntheticCampaign());
    for (const ExceedanceCurves& e : analysis.exceedance)
        for (std::size_t k = 1; k < 4; ++k) {
            if (e.states[k].x_at_0_8 && e.states[k - 1].x_at_0_8) {
                EXPECT_GT(*e.states[k].x_at_0_8, *e.states[k - 1].x_at_0_8) << measureName(e.measure) << " state " << k;
            }
        }
}

}  // namespace
