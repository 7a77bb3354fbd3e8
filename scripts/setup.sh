#!/usr/bin/env bash
# Installs the Debian 12 packages sixmat builds and tests with. Run as root.
# Works on a fresh machine where `apt-get update` has never run.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcairo2-dev python3-ase libnetcdf-dev python3-netcdf4
  valgrind clang-14 libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  openmpi-bin libopenmpi-dev
  ffmpeg chromium libjs-three
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "setup.sh: missing packages: ${missing[*]}; run as root (or with sudo)" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has no package lists; refresh them once before installing.
if ! apt-get install -y -qq --no-install-recommends "${missing[@]}"; then
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
