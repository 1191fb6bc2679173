#!/usr/bin/env bash
# The shipped error-against-run-time studies (docs/studies.md): each a `rubble
# convergence` command, one run at a time (-j 1: run times compare), into results/studies/NAME/.
# usage: bash benchmarks/studies.sh [BUILD] [only NAME...]; about 45 minutes on 2 cores.
set -euo pipefail
build=${1:-build}
shift || true
rubble="$build/bin/rubble"
out=results/studies
mkdir -p "$out"
ONLY=("$@")
study() {  # NAME SCENE ARGS...
  local name=$1 scene=$2
  shift 2
  if [ ${#ONLY[@]} -gt 0 ] && [[ " ${ONLY[*]} " != *" $name "* ]]; then return; fi
  "$rubble" convergence "$scene" "$@" -j 1 -o "$out/$name"
}
building="--set output.fields=false --quantity response.drift_ratio_rear --quantity response.d_column --quantity response.eroded_elements"
mid="--set sample.v=6 --set sample.h=3 --set sample.rho=1800"
severe="--set sample.v=10 --set sample.h=5 --set sample.rho=2000"
for s in mid severe; do
  sample=${!s}
  study "building_${s}_element_size" scenes/building_impact.toml $building $sample \
    --param mesh.element_size --values 0.3,0.2,0.1 --with particles.d_min=0.75 --with particles.d_max=1.25
  study "building_${s}_dt_safety" scenes/building_impact.toml $building $sample \
    --set mesh.element_size=0.3 --set particles.d_min=0.25 --set particles.d_max=0.35 \
    --param simulation.dt_safety --values 0.2,0.1,0.05
  study "building_${s}_particle_size" scenes/building_impact.toml $building $sample \
    --param particles.d_min --values 0.2,0.15,0.1 --with particles.d_max=1.6666667
done
flume="--set output.fields=false --quantity flume.peak_force_smoothed --quantity flume.deposit_length_perpendicular --quantity flume.deposit_length_parallel"
study flume_particle_size scenes/flume.toml $flume --param particles.d_min --values 0.0125,0.01,0.008 --with particles.d_max=2
study flume_dt_safety scenes/flume.toml $flume --param simulation.dt_safety --values 0.4,0.2,0.1
