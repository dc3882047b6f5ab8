#!/usr/bin/env bash
# docs/performance.md's "Side by side with HPIPM": our stage-structured QP cold and warm beside
# HPIPM (SPEED_ABS, SPEED, BALANCE; cold and warm) on the same instances in one process.
#
#   FORMATION_BLASFEO_SRC=/path/to/blasfeo FORMATION_HPIPM_SRC=/path/to/hpipm \
#     scripts/hpipm_bench.sh [ROUNDS [N...]]          (default 5 rounds, N = 20 40 100 200)
#
# The two source folders are checkouts of github.com/giaf/blasfeo and github.com/giaf/hpipm
# outside this repository. They are built and installed there (DIR/build, DIR/install) with their
# own release settings if DIR/install is missing: BLASFEO for TARGET=X64_INTEL_HASWELL (AVX2 and
# FMA; set FORMATION_BLASFEO_TARGET for another), HPIPM for TARGET=AVX. FORMATION_BUILD_DIR: our
# build folder (default build/, Release). Nothing of theirs is needed to build or test the project.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${FORMATION_BUILD_DIR:-$root/build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
blasfeo="${FORMATION_BLASFEO_SRC:?set FORMATION_BLASFEO_SRC to a BLASFEO source folder}"
hpipm="${FORMATION_HPIPM_SRC:?set FORMATION_HPIPM_SRC to an HPIPM source folder}"
for dir in "$blasfeo" "$hpipm"; do
  if [ ! -f "$dir/CMakeLists.txt" ]; then
    echo "hpipm_bench.sh: $dir is not a source folder (no CMakeLists.txt)" >&2
    exit 2
  fi
done
if [ ! -d "$blasfeo/install" ]; then
  cmake -S "$blasfeo" -B "$blasfeo/build" -DCMAKE_BUILD_TYPE=Release \
    -DTARGET="${FORMATION_BLASFEO_TARGET:-X64_INTEL_HASWELL}" -DBLASFEO_EXAMPLES=OFF \
    -DBLASFEO_TESTING=OFF -DCMAKE_INSTALL_PREFIX="$blasfeo/install" >&2
  cmake --build "$blasfeo/build" -j2 >&2
  cmake --install "$blasfeo/build" >&2
fi
if [ ! -d "$hpipm/install" ]; then
  cmake -S "$hpipm" -B "$hpipm/build" -DCMAKE_BUILD_TYPE=Release -DTARGET=AVX \
    -DHPIPM_TESTING=OFF -DBLASFEO_PATH="$blasfeo/install" \
    -DCMAKE_INSTALL_PREFIX="$hpipm/install" >&2
  cmake --build "$hpipm/build" -j2 >&2
  cmake --install "$hpipm/build" >&2
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >&2
fi
cmake "$build" -DFORMATION_HPIPM_DIR="$hpipm/install" -DFORMATION_BLASFEO_DIR="$blasfeo/install" >&2
cmake --build "$build" -j2 --target formation-hpipm-bench >&2
lscpu | grep -E "^(Model name|CPU\(s\))" || true
uptime
"$build/apps/formation-bench/formation-hpipm-bench" "$@"
