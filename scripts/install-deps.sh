#!/usr/bin/env bash
# Installs the Debian packages beltsim needs, and only those that are missing.
# Idempotent: a machine that already has everything makes no apt call at all.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libdeal.ii-dev          # brings PETSc, HDF5, MPI, p4est, UMFPACK
  libeigen3-dev libhdf5-dev libgtest-dev nlohmann-json3-dev
  libopenblas0-pthread    # optimised BLAS for CHOLMOD (fem/): replaces the reference BLAS by update-alternatives
  python3-matplotlib python3-h5py python3-numpy  # plots from the HDF5 outputs
)
# Optional: the peer DEM code for side-by-side benchmarks (BELTSIM_WITH_LIGGGHTS=1).
if [ "${BELTSIM_WITH_LIGGGHTS:-0}" = "1" ]; then packages+=(liggghts); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
