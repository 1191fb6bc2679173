// Error against run time for the FE mesh resolution and the hourglass form: the static tip
// deflection of the end-loaded hexahedral cantilever (2 m x 0.1 m x 0.1 m, 1 kN) against
// Timoshenko, for 1, 2, 4 and 8 elements through the depth, with the steps and the wall time the
// dynamic relaxation took. Prints a markdown table (docs/accuracy.md "Mesh resolution and hourglass form").
#include "fem_fixtures.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <tbb/global_control.h>

using namespace rubble;
using namespace rubble::test;

namespace {

constexpr double kLength = 2.0, kDepth = 0.1, kWidth = 0.1, kLoad = -1.0e3;
const materials::ElasticIsotropic kConcrete(2400.0, 30e9, 0.2);

double timoshenko() {
    const double inertia = kWidth * std::pow(kDepth, 3) / 12.0;
    return kLoad * std::pow(kLength, 3) / (3.0 * kConcrete.young() * inertia) +
           kLoad * kLength / (5.0 / 6.0 * kConcrete.shear() * kWidth * kDepth);
}

double firstFrequency() {
    const double inertia = kWidth * std::pow(kDepth, 3) / 12.0, area = kWidth * kDepth;
    return 1.875104 * 1.875104 * std::sqrt(kConcrete.young() * inertia / (kConcrete.density() * area * std::pow(kLength, 4))) /
           (2.0 * std::numbers::pi);
}

struct Row {
    double error, seconds;
    std::uint64_t steps;
    std::size_t elements;
};

Row relax(const HourglassControl& hg, int depth) {
    Scene s = hexBlockScene(Vec3::Zero(), Vec3(kLength, kWidth, kDepth), {20 * depth, 2, depth}, kConcrete, hg);
    fix(s.mesh, nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == 0.0; }));
    const auto tip = nodesWhere(s.mesh, [](const Vec3& x) { return x.x() == kLength; });
    const double period = 1.0 / firstFrequency();
    load(s.mesh, tip, Vec3(0, 0, kLoad), 0.5 * period);
    s.mesh.settings.mass_damping = 4.0 * std::numbers::pi / period;
    s.settings.end_time = 5.0 * period;
    s.settings.output_interval = period;
    SamplingSink sink;
    Simulation sim(s);
    const auto t0 = std::chrono::steady_clock::now();
    const RunOutcome out = sim.run(sink);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double u = meanOver(tip, [&](Index n) { return s.mesh.nodes.x[n].z() - s.mesh.nodes.x0[n].z(); });
    return {u / timoshenko() - 1.0, seconds, out.steps, s.mesh.hexahedra.size()};
}

}  // namespace

int main() {
    std::printf("| hourglass | elements through the depth | elements | tip deflection error | steps | wall time, s (1 thread) |\n"
                "|---|---:|---:|---:|---:|---:|\n");
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const struct {
        const char* name;
        HourglassControl hg;
    } forms[] = {{"physical, QH 1", {HourglassForm::Physical, 1.0}},
                 {"FB stiffness, QH 0.1", {HourglassForm::Stiffness, 0.1}},
                 {"FB viscous, QH 0.1", {HourglassForm::Viscous, 0.1}}};
    for (const auto& f : forms)
        for (int depth : {1, 2, 4, 8}) {
            const Row r = relax(f.hg, depth);
            std::printf("| %s | %d | %zu | %+.2f %% | %llu | %.2f |\n", f.name, depth, r.elements, 100.0 * r.error,
                        static_cast<unsigned long long>(r.steps), r.seconds);
            std::fflush(stdout);
        }
    return 0;
}
