// FFT low-pass: a slow wave under fast noise comes back at its gain, the mean is kept, a step does
// not overshoot, and the ends are not pulled towards each other (the mirror extension).
#include "rubble/analysis/low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

using rubble::analysis::lowPass;

namespace {
constexpr double kDt = 1e-3;  // 1 kHz, the flume's output interval
std::vector<double> signal(std::size_t n, double slow_hz, double fast_hz, double fast_amplitude) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * kDt;
        x[k] = 2.0 + std::sin(2.0 * std::numbers::pi * slow_hz * t) + fast_amplitude * std::sin(2.0 * std::numbers::pi * fast_hz * t);
    }
    return x;
}
}  // namespace

TEST(LowPass, PassesTheSlowWaveAtItsGainAndRemovesTheFastNoise) {
    // 5 Hz under a 200 Hz component of the same amplitude; 50 Hz cut-off: the output is the 5 Hz
    // wave times its gain 2^-0.01 (the 200 Hz one keeps 2^-16). The mirror is continuous at the ends
    // but its slope is not: that kink leaves an error at the ends (0.23 at the last sample, as numpy's
    // FFT gives too) that has decayed two cut-off periods (40 samples) in.
    const auto x = signal(2000, 5.0, 200.0, 1.0);
    const double gain = rubble::analysis::lowPassGain(5.0, 50.0);
    const auto y = lowPass(x, kDt, 50.0);
    ASSERT_EQ(y.size(), x.size());
    double inside = 0.0;
    for (std::size_t k = 40; k + 40 < y.size(); ++k) {
        const double t = static_cast<double>(k) * kDt;
        inside = std::max(inside, std::abs(y[k] - (2.0 + gain * std::sin(2.0 * std::numbers::pi * 5.0 * t))));
    }
    EXPECT_LT(inside, 1e-3);
}

TEST(LowPass, KeepsTheMeanAndPassesWhatLiesFarBelowTheCutOff) {
    const auto x = signal(1500, 3.0, 170.0, 0.5);
    const auto all = lowPass(x, kDt, 5e4);  // gain 2^-1e-4 at Nyquist
    for (std::size_t k = 0; k < x.size(); ++k) ASSERT_NEAR(all[k], x[k], 1e-4);
    const auto low = lowPass(x, kDt, 1e-3);  // only the mean is left
    double mean = 0.0;
    for (double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    for (double v : low) ASSERT_NEAR(v, mean, 1e-9);
}

TEST(LowPass, TheEndsOfARampStayWhereTheyAre) {
    // A periodic transform would pull a ramp's two ends together (Gibbs at the wrap); the mirror
    // extension has no jump there, so a slow ramp passes a 20 Hz cut-off nearly untouched (the end
    // kink costs 0.007 of the 1.0 rise, as numpy gives too).
    std::vector<double> ramp(1000);
    for (std::size_t k = 0; k < ramp.size(); ++k) ramp[k] = static_cast<double>(k) * kDt;
    const auto y = lowPass(ramp, kDt, 20.0);
    EXPECT_NEAR(y.front(), ramp.front(), 0.01);
    EXPECT_NEAR(y.back(), ramp.back(), 0.01);
    EXPECT_NEAR(y[500], ramp[500], 1e-9);
}

TEST(LowPass, GainIsAHalfAtTheCutOff) {
    EXPECT_EQ(rubble::analysis::lowPassGain(0.0, 50.0), 1.0);
    EXPECT_DOUBLE_EQ(rubble::analysis::lowPassGain(50.0, 50.0), 0.5);
    EXPECT_DOUBLE_EQ(rubble::analysis::lowPassGain(100.0, 50.0), 1.0 / 16.0);
}

TEST(LowPass, AStepComesOutWithoutOvershoot) {
    // A force that rises at once (an impact's onset): a brick wall at 50 Hz would overshoot by
    // Gibbs' 9 %; the Gaussian's positive kernel gives none (to round-off) and no undershoot.
    std::vector<double> step(2000, 0.0);
    for (std::size_t k = 1000; k < step.size(); ++k) step[k] = 1.0;
    const auto y = lowPass(step, kDt, 50.0);
    for (double v : y) {
        ASSERT_LT(v, 1.0 + 1e-12);
        ASSERT_GT(v, -1e-12);
    }
}

TEST(LowPass, RefusesANonPositiveIntervalOrCutOff) {
    const std::vector<double> x{1.0, 2.0, 3.0};
    EXPECT_THROW(lowPass(x, 0.0, 10.0), std::invalid_argument);
    EXPECT_THROW(lowPass(x, kDt, -1.0), std::invalid_argument);
}
