#!/usr/bin/env bash
# `make bench`: every microbenchmark and study, then the peer comparison (LIGGGHTS, YADE), with the
# machine's description; results go to results/bench/.
set -euo pipefail
build=${1:-build}
out=results/bench
mkdir -p "$out"
{ echo "# rubble benchmarks, $(date -u +%F)"; lscpu | grep -E "Model name|^CPU\(s\)"; } > "$out/machine.txt"
"$build/bin/bench_broadphase" --benchmark_out="$out/broadphase.json" --benchmark_out_format=json | tee "$out/broadphase.txt"
"$build/bin/bench_pipeline_overhead" --benchmark_enable_random_interleaving=true --benchmark_out="$out/pipeline_overhead.json" --benchmark_out_format=json | tee "$out/pipeline_overhead.txt"
/usr/bin/python3 benchmarks/study_dem_memory.py --bin "$build/bin" --out "$out/dem_memory.md"
"$build/bin/bench_sampling" --benchmark_out="$out/sampling.json" --benchmark_out_format=json | tee "$out/sampling.txt"
"$build/bin/bench_stream" --benchmark_out="$out/stream.json" --benchmark_out_format=json | tee "$out/stream.txt"
"$build/bin/bench_fem_elements" --benchmark_out="$out/fem_elements.json" --benchmark_out_format=json | tee "$out/fem_elements.txt"
"$build/bin/bench_materials" --benchmark_out="$out/materials.json" --benchmark_out_format=json | tee "$out/materials.txt"
"$build/bin/bench_mesh_generation" --benchmark_out="$out/mesh_generation.json" --benchmark_out_format=json | tee "$out/mesh_generation.txt"
"$build/bin/bench_erosion" --benchmark_out="$out/erosion.json" --benchmark_out_format=json | tee "$out/erosion.txt"
"$build/bin/bench_coupling" --benchmark_out="$out/coupling.json" --benchmark_out_format=json | tee "$out/coupling.txt"
"$build/bin/study_dt_error" | tee "$out/dt_error.md"
"$build/bin/study_coupling_dt" | tee "$out/coupling_dt.md"
"$build/bin/study_fe_resolution" | tee "$out/fe_resolution.md"
/usr/bin/python3 benchmarks/bench_scenes.py --rubble "$build/bin/rubble" --out "$out/scenes.md" ${SCENES_ARGS:-}
python3 benchmarks/peers/run_peers.py --rubble "$build/bin/rubble" --out "$out/peers.md" ${PEERS_ARGS:-}
