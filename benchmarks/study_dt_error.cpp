// Error against run time for the DEM time step (the dt_safety knob): restitution error of a
// head-on collision and energy drift of an elastic gas, with the steps per contact and the wall
// time they cost. Prints a markdown table (README "Error against run time").
#include "dem_fixtures.hpp"

#include <chrono>
#include <cstdio>

using namespace rubble;
using namespace rubble::test;

int main() {
    std::printf("| dt_safety | steps per contact | e error, eta=0.3 textbook law | e error, eta=0.3 no-tension law | "
                "gas energy drift (0.05 s) | gas wall time, s |\n|---|---|---|---|---|---|\n");
    for (double sf : {0.4, 0.2, 0.1, 0.05, 0.02}) {
        const double eta = 0.3;
        const double e_text = headOnRestitution(eta, false, sf), e_clip = headOnRestitution(eta, true, sf);
        const double err_text = e_text / restitutionCoefficient(eta) - 1.0;
        const double err_clip = e_clip / clippedRestitution(eta) - 1.0;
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
        sim.run(drift);
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("| %.2f | %.0f | %+.2f %% | %+.2f %% | %.2e | %.2f |\n", sf, steps_per_contact, 100 * err_text,
                    100 * err_clip, drift.max_drift, secs);
    }
    return 0;
}
