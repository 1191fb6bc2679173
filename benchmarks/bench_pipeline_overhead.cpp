// What the pipeline costs over the bare DEM kernels (DESIGN "What a scene leaves out costs
// nothing"): the same frictional gas stepped through Simulation::run (engines, timers, stability
// checks, energy frames) and through a hand-written loop over the two kernels and the broad phase;
// and scenes/packing.toml through `rubble run`'s own path (app::runScene: pipeline, output files)
// against the same loop on the same loaded scene.
#include "dem_fixtures.hpp"

#include "rubble/app/run_command.hpp"
#include "rubble/app/scene_loader.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>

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
        state.ResumeTiming();
        stepDemKernels(s, bp, kSteps);
        benchmark::DoNotOptimize(s.particles.x.data());
    }
    state.counters["particle-steps/s"] =
        benchmark::Counter(1000.0 * kSteps, benchmark::Counter::kIsIterationInvariantRate);
}

/// scenes/packing.toml as shipped (5000 spheres poured and settled, 0.6 s), at its automatic dt.
app::LoadedScene packing() {
    app::LoadedScene loaded = app::loadScene(RUBBLE_SOURCE_DIR "/scenes/packing.toml", {});
    loaded.scene.dt = loaded.scene.settings.dt_safety * criticalStep(loaded.scene).dt;
    return loaded;
}

/// Particle-steps of the whole packing run.
double packingWork() {
    const app::LoadedScene loaded = packing();
    const Scene& s = loaded.scene;
    return static_cast<double>(s.particles.size()) * std::ceil(s.settings.end_time / s.dt - 1e-9);
}

void PackingThroughRunScene(benchmark::State& state) {
    const std::filesystem::path out = std::filesystem::temp_directory_path() / "rubble_bench_packing_run";
    for (auto _ : state) {
        state.PauseTiming();
        app::LoadedScene loaded = packing();
        app::RunOptions options;
        options.out_dir = out;
        state.ResumeTiming();
        benchmark::DoNotOptimize(app::runScene(loaded, options));
    }
    std::filesystem::remove_all(out);
    state.counters["particle-steps/s"] =
        benchmark::Counter(packingWork(), benchmark::Counter::kIsIterationInvariantRate);
}

void PackingThroughSimulation(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        app::LoadedScene loaded = packing();
        loaded.scene.settings.output_interval = 1e9;  // frames at the first and last step only
        state.ResumeTiming();
        Simulation sim(loaded.scene);
        NullSink sink;
        benchmark::DoNotOptimize(sim.run(sink).steps);
        state.counters["rebuilds"] = static_cast<double>(loaded.scene.rebuilds);
    }
    state.counters["particle-steps/s"] =
        benchmark::Counter(packingWork(), benchmark::Counter::kIsIterationInvariantRate);
}

void PackingBareKernels(benchmark::State& state) {
    for (auto _ : state) {
        state.PauseTiming();
        app::LoadedScene loaded = packing();
        Scene& s = loaded.scene;
        s.particles.enableRotation(true);
        state.ResumeTiming();
        BroadPhase bp(s);
        bp.rebuild(s);
        stepDemKernels(s, bp, static_cast<std::uint64_t>(std::ceil(s.settings.end_time / s.dt - 1e-9)));
        benchmark::DoNotOptimize(s.particles.x.data());
        state.counters["rebuilds"] = static_cast<double>(s.rebuilds);
    }
    state.counters["particle-steps/s"] =
        benchmark::Counter(packingWork(), benchmark::Counter::kIsIterationInvariantRate);
}
}  // namespace

BENCHMARK(FullPipeline)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BareKernels)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
// The whole packing scene: a few seconds an iteration.
BENCHMARK(PackingThroughRunScene)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(PackingThroughSimulation)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(PackingBareKernels)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
