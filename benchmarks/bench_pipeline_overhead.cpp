// What the pipeline costs over the bare DEM kernels (DESIGN "What a scene leaves out costs
// nothing"): the same frictional gas stepped through Simulation::run (engines, timers, stability
// checks, energy frames) and through a hand-written loop over the two kernels and the broad phase.
#include "dem_fixtures.hpp"

#include "rubble/engine/search/broad_phase.hpp"

#include <benchmark/benchmark.h>

using namespace rubble;
using namespace rubble::test;

namespace {
constexpr int kSteps = 500;

void FullPipeline(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        Scene s = gasInABox(0.3, 0.5);
        s.settings.output_interval = 1e9;  // frames at the first and last step only, as a plain run
        Simulation sim(s);
        s.settings.end_time = kSteps * s.dt;
        NullSink sink;
        state.ResumeTiming();
        benchmark::DoNotOptimize(sim.run(sink).steps);
    }
    state.counters["particle-steps/s"] =
        benchmark::Counter(1000.0 * kSteps, benchmark::Counter::kIsIterationInvariantRate);
}

void BareKernels(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        Scene s = gasInABox(0.3, 0.5);
        s.particles.enableRotation(true);
        s.dt = s.settings.dt_safety * criticalStep(s).dt;
        BroadPhase bp(s);
        bp.rebuild(s);
        double max_disp2 = 0.0;
        state.ResumeTiming();
        for (int n = 0; n < kSteps; ++n) {
            if (bp.needsRebuild(max_disp2)) bp.rebuild(s);
            dem::pairForces<true, false>(s, false);
            max_disp2 = dem::wallsGatherIntegrate<true, false>(s, false).max_displacement_squared;
        }
        benchmark::DoNotOptimize(s.particles.x.data());
    }
    state.counters["particle-steps/s"] =
        benchmark::Counter(1000.0 * kSteps, benchmark::Counter::kIsIterationInvariantRate);
}
}  // namespace

BENCHMARK(FullPipeline)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BareKernels)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
