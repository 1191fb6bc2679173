// Peak memory of a DEM-only scene (DESIGN "What a scene leaves out costs nothing"): N spheres of a
// frictional gas in a box stepped through Simulation::run (the whole pipeline, FE and coupling code
// linked in) or, built as bench_dem_memory_kernels (RUBBLE_KERNELS_ONLY), through a hand-written
// loop over the broad phase and the two DEM kernels, with no FE code in the executable. Prints one
// JSON line: N, steps, peak resident set (getrusage) and the build. benchmarks/study_dem_memory.py
// compares the bytes per particle of the two.
#include "dem_fixtures.hpp"


#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace rubble;
using namespace rubble::test;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: %s N STEPS\n", argv[0]);
        return 2;
    }
    const std::size_t n = std::strtoull(argv[1], nullptr, 10);
    const int steps = std::atoi(argv[2]);
    Scene s = gasInABox(0.3, 0.5, n);
    s.settings.dt_safety = 0.2;
#ifdef RUBBLE_KERNELS_ONLY
    const char* mode = "kernels";
    s.particles.enableRotation(true);
    s.dt = s.settings.dt_safety * std::min(pairCriticalStep(s).dt, wallCriticalStep(s).dt);
    BroadPhase bp(s);
    bp.rebuild(s);
    stepDemKernels(s, bp, static_cast<std::uint64_t>(steps));
#else
    const char* mode = "pipeline";
    s.settings.output_interval = 1e9;
    Simulation sim(s);
    s.settings.end_time = (steps - 0.5) * s.dt;
    NullSink sink;
    sim.run(sink);
#endif
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::printf("{\"mode\": \"%s\", \"particles\": %zu, \"steps\": %d, \"contacts\": %zu, \"peak_rss_bytes\": %lld}\n", mode,
                s.particles.size(), steps, s.pairs.size(), static_cast<long long>(usage.ru_maxrss) * 1024LL);
    return 0;
}
