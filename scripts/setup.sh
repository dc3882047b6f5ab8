#!/usr/bin/env bash
# Installs what formation-sim needs from Debian's packages (when missing), then configures and
# builds it in build/ (Release, -j2). Safe to rerun: it skips apt when everything is there.
# Usage: scripts/setup.sh            (as root, or with sudo available)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libnlopt-dev libyaml-cpp-dev libhdf5-dev hdf5-tools
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  python3 python3-h5py python3-numpy python3-matplotlib python3-yaml python3-scipy
  python3-pandas python3-pytest python3-venv python3-wheel
  clang libclang-rt-14-dev valgrind ccache
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi

build_dir=${FORMATION_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j2
