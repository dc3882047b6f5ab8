#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR EIGEN_INCLUDE_DIR [EXTRA_CXX_FLAGS]
# The installed package as a new user meets it (docs/library.md):
#   1. `cmake --install BUILD_DIR --prefix` a fresh temporary folder;
#   2. the public headers: none includes yaml-cpp, HDF5, NLopt or CLI11, every formation/ header
#      they include is installed, and all of them together compile with only the prefix and
#      Eigen on the include path;
#   3. the prefix moved to another folder (the package is relocatable: nothing in it names the
#      folder it was installed to), examples/ configured and built against the moved prefix
#      (find_package(formation)), both programs run without arguments from another folder and
#      exit 0;
#   4. the CLI and the data (scenarios/ with its include of configs/) work from the prefix;
#   5. the project configured under another project's add_subdirectory takes the git commit of
#      its own checkout.
set -euo pipefail
build_dir=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
eigen_include=$3
extra_flags=${4:-}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/formation-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "install_test: FAIL: $*" >&2; exit 1; }
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# 1. Install.
cmake --install "$build_dir" --prefix "$prefix" >"$tmp/install.log" || {
  cat "$tmp/install.log" >&2; fail "cmake --install"; }
[[ -f $prefix/lib/cmake/formation/formationConfig.cmake ]] ||
  [[ -n $(find "$prefix" -name formationConfig.cmake) ]] || fail "no formationConfig.cmake"
[[ -n $(find "$prefix" -name formationConfigVersion.cmake) ]] || fail "no formationConfigVersion.cmake"
[[ -x $prefix/bin/formation-sim ]] || fail "no bin/formation-sim"
for f in share/formation/scenarios/paper_turn.yaml share/formation/configs/paper.yaml \
         share/formation/scripts/plot.py share/formation/scripts/sweep.sh \
         include/formation/mpc/controller.hpp include/formation/sim/closed_loop.hpp; do
  [[ -f $prefix/$f ]] || fail "$f not installed"
done

# 2. Public headers.
include=$prefix/include
[[ -d $include/formation ]] || fail "no include/formation"
if grep -rnE '#[[:space:]]*include[[:space:]]*[<"](yaml-cpp/|hdf5|H5[A-Za-z]*\.h|nlopt|CLI/)' \
     "$include"; then
  fail "an installed header includes a dependency other than Eigen (above)"
fi
missing=0
while IFS= read -r inc; do
  [[ -f $include/$inc ]] || { echo "install_test: $inc is included but not installed" >&2; missing=1; }
done < <(grep -rhoE '#include "formation/[^"]+"' "$include" | sed -E 's/#include "([^"]+)"/\1/' | sort -u)
((missing == 0)) || fail "installed headers include headers that are not installed"
all=$tmp/all_headers.cpp
(cd "$include" && find formation -name '*.hpp' | sort | sed 's/.*/#include "&"/') >"$all"
echo 'int main() { return 0; }' >>"$all"
num_headers=$(grep -c '#include' "$all")
# shellcheck disable=SC2086  # extra_flags is a list of flags
${CXX:-c++} -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -I"$include" -I"$eigen_include" \
    $extra_flags "$all" || fail "the installed headers do not compile with only Eigen"
echo "install_test: $num_headers public headers, Eigen only" >&2

# 3. The prefix moved, then the examples against it.
if grep -rlF "$prefix" "$prefix" >"$tmp/naming.txt"; then
  cat "$tmp/naming.txt" >&2; fail "installed files name the install prefix $prefix (above)"
fi
mv "$prefix" "$tmp/moved"
prefix=$tmp/moved
echo "install_test: the prefix moved to $prefix" >&2
cmake -S "$source_dir/examples" -B "$tmp/examples" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$extra_flags" "${launcher[@]}" \
    >"$tmp/examples-configure.log" 2>&1 || { cat "$tmp/examples-configure.log" >&2; fail "configuring examples/"; }
cmake --build "$tmp/examples" -j2 >"$tmp/examples-build.log" 2>&1 ||
  { cat "$tmp/examples-build.log" >&2; fail "building examples/"; }
mkdir -p "$tmp/elsewhere"
cd "$tmp/elsewhere"
"$tmp/examples/fly_scenario" >"$tmp/fly.txt" || { cat "$tmp/fly.txt" >&2; fail "fly_scenario exit $?"; }
cat "$tmp/fly.txt"
grep -q '^paper_turn: 180 s' "$tmp/fly.txt" || fail "fly_scenario did not fly the installed paper_turn"
grep -qE '^mmpc +follower +31\.60 ' "$tmp/fly.txt" || fail "fly_scenario: MMPC does not settle at 31.6 s"
"$tmp/examples/mmpc_own_loop" >"$tmp/own.txt" || { cat "$tmp/own.txt" >&2; fail "mmpc_own_loop exit $?"; }
cat "$tmp/own.txt"
grep -q 'final formation error' "$tmp/own.txt" || fail "mmpc_own_loop printed no error"

# 4. The CLI and the data from the prefix.
"$prefix/bin/formation-sim" check "$prefix/share/formation/scenarios/paper_turn.yaml" >/dev/null ||
  fail "formation-sim check on the installed paper_turn.yaml"

# 5. Under add_subdirectory (configure only): the commit is the project's, not the parent's
#    (the parent folder is no git checkout).
if git -C "$source_dir" rev-parse --short=12 HEAD >"$tmp/commit.txt" 2>/dev/null; then
  parent=$tmp/parent
  mkdir -p "$parent"
  cat >"$parent/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.18)
project(parent LANGUAGES C CXX)
add_subdirectory("$source_dir" formation)
get_target_property(defs formation-sim COMPILE_DEFINITIONS)
message(STATUS "formation-sim definitions: \${defs}")
if(NOT TARGET formation::formation OR NOT TARGET formation::mpc)
  message(FATAL_ERROR "no formation::formation / formation::mpc under add_subdirectory")
endif()
CMAKE
  cmake -S "$parent" -B "$parent/build" >"$tmp/parent.log" 2>&1 || { cat "$tmp/parent.log" >&2; fail "add_subdirectory configure"; }
  grep -q "FORMATION_GIT_COMMIT=\"$(cat "$tmp/commit.txt")\"" "$tmp/parent.log" ||
    { grep 'formation-sim definitions' "$tmp/parent.log" >&2; fail "git commit under add_subdirectory"; }
fi
echo "install_test: ok" >&2
