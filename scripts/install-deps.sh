#!/usr/bin/env bash
# Installs, with apt-get and idempotently, every Debian package rubble's build, tests and plots use.
#   scripts/install-deps.sh          build + test dependencies
#   scripts/install-deps.sh --peers     also LIGGGHTS and YADE, for `make bench` peer comparisons
#   scripts/install-deps.sh --paraview  also ParaView (pvpython), for the ctest "paraview" check of fields.xdmf
# The flags combine; ParaView is large, so only --paraview pulls it.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libopenvdb-dev libboost-iostreams-dev libboost-dev
  libeigen3-dev libtbb-dev libhdf5-dev libcgal-dev libgmp-dev libmpfr-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-h5py python3-matplotlib python3-numpy
)
for flag in "$@"; do
  case "$flag" in
    --peers) packages+=(liggghts yade time) ;;
    --paraview) packages+=(paraview) ;;
    *) echo "install-deps: unknown flag '$flag' (--peers, --paraview)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
