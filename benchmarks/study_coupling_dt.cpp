// Error against run time for the coupling's time step (simulation.dt_safety on the penalty
// springs): a 5 mm sphere at 1 m/s on a free steel block, eta 0.3, over 16 phases of first touch
// within a step: restitution against the no-tension law's closed form, the energy balance, the
// steps per contact and the wall time. Prints a markdown table (docs/accuracy.md "DEM–FEM coupling").
#include "coupling_fixtures.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

using namespace rubble;
using namespace rubble::test;

int main() {
    std::printf("| dt_safety | steps per contact | restitution error (mean / worst) | energy balance error (worst) | wall time per impact, ms |\n"
                "|---|---|---|---|---|\n");
    const double eta = 0.3;
    for (double sf : {0.4, 0.2, 0.1, 0.05, 0.02}) {
        constexpr int kPhases = 16;
        double mean = 0.0, worst = 0.0, balance = 0.0, steps = 0.0;
        const auto t0 = std::chrono::steady_clock::now();
        for (int q = 0; q < kPhases; ++q) {
            const Impact i = sphereOnFreeBlock(eta, sf, 1e-5 * (1.0 + q / static_cast<double>(kPhases)));
            const double err = i.restitution / i.expected - 1.0;
            mean += err / kPhases;
            worst = std::max(worst, std::abs(err));
            balance = std::max(balance, i.balance_error);
            steps += static_cast<double>(i.steps) / kPhases;
        }
        const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / kPhases;
        // The contact lasts pi sqrt(m / k) of the 2e-4 s run (k: Eq. 22 on the block's 0.05 m faces).
        const double m = kDensity * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);
        const double k = solidFaceStiffness(PenaltyParameters{}, bulkModulus(200e9, 0.3), 0.05 * 0.05, std::pow(0.05, 3));
        const double steps_per_contact = steps * M_PI * std::sqrt(m / k) / 2e-4;
        std::printf("| %.2f | %.0f | %+.2f %% / %.2f %% | %.2e | %.1f |\n", sf, steps_per_contact, 100 * mean, 100 * worst, balance, ms);
    }
    return 0;
}
