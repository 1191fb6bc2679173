// Error against run time for the DEM time step (the dt_safety knob): restitution error of a
// head-on collision and energy drift of an elastic gas, with the steps per contact and the wall
// time they cost. Prints a markdown table (docs/accuracy.md "DEM: the time step").
#include "dem_fixtures.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace rubble;
using namespace rubble::test;

int main() {
    std::printf("| dt_safety | steps per contact | restitution error, textbook law (mean / worst) | "
                "restitution error, no-tension law (mean / worst) | gas energy drift | gas steps | gas wall time, s |\n"
                "|---|---|---|---|---|---|---|\n");
    for (double sf : {0.4, 0.2, 0.1, 0.05, 0.02}) {
        // eta = 0.3, over 16 phases of first touch within a step (the initial gap varies).
        const double eta = 0.3;
        double mean_text = 0, worst_text = 0, mean_clip = 0, worst_clip = 0;
        constexpr int kPhases = 16;
        for (int q = 0; q < kPhases; ++q) {
            const double gap = 1e-4 * (1.0 + q / static_cast<double>(kPhases));
            const double et = headOnRestitution(eta, false, sf, gap) / restitutionCoefficient(eta) - 1.0;
            const double ec = headOnRestitution(eta, true, sf, gap) / clippedRestitution(eta) - 1.0;
            mean_text += et / kPhases;
            mean_clip += ec / kPhases;
            worst_text = std::max(worst_text, std::abs(et));
            worst_clip = std::max(worst_clip, std::abs(ec));
        }
        // Steps per contact: undamped contact time pi sqrt(m*/k) over dt.
        Scene pair = emptyScene(frictionless(eta, true), Vec3::Zero());
        pair.particles.add(Vec3::Zero(), Vec3::Zero(), kRadius, kDensity, bulk(), 0);
        pair.particles.add(Vec3(3 * kRadius, 0, 0), Vec3::Zero(), kRadius, kDensity, bulk(), 0);
        const CriticalStep crit = criticalStep(pair);
        const double kn = 0.01 * bulk() * kRadius / 2.0, mstar = pair.particles.m[0] / 2.0;
        const double steps_per_contact = M_PI * std::sqrt(mstar / kn) / (sf * crit.dt);

        Scene gas = gasInABox(0.0, 0.0);
        gas.settings.dt_safety = sf;
        Simulation sim(gas);
        gas.settings.end_time = 0.05;
        MaxDrift drift;
        const auto t0 = std::chrono::steady_clock::now();
        const RunOutcome out = sim.run(drift);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("| %.2f | %.0f | %+.2f %% / %.2f %% | %+.2f %% / %.2f %% | %.2e%s | %llu | %.2f |\n", sf,
                    steps_per_contact, 100 * mean_text, 100 * worst_text, 100 * mean_clip, 100 * worst_clip,
                    drift.max_drift, out.stable ? "" : " (unstable)", static_cast<unsigned long long>(out.steps), secs);
    }
    return 0;
}
