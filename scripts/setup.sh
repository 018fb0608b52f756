#!/usr/bin/env bash
# Installs the Debian packages Crater needs (only those missing), then configures and builds
# a Release tree in build/. Safe to run again: it does nothing that is already done.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build_dir=${CRATER_BUILD_DIR:-$here/build}
# One set-up at a time per build tree: two makes in one tree overwrite each other's
# binaries ("Text file busy"). The lock is held until this script and every make it
# started are done (they inherit the descriptor), so a second run waits, then finds the
# tree built.
mkdir -p "$build_dir"
exec 9>"$build_dir/.setup.lock"
if ! flock -n 9; then
  echo "setup: another set-up is building $build_dir; waiting for it" >&2
  flock 9
fi
packages=(
  build-essential cmake pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libosmesa6-dev libpng-dev zlib1g-dev libfreetype-dev fonts-dejavu-core
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev libx264-dev ffmpeg
  libcpp-httplib-dev libboost-dev libcgal-dev libgmp-dev libmpfr-dev
  libopenmpi-dev openmpi-bin python3-matplotlib python3-numpy python3-pytest
  pybind11-dev python3-dev
  clang libclang-rt-dev llvm
  lammps
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j "$(nproc)"
