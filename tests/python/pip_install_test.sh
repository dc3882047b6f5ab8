#!/usr/bin/env bash
# formation_sim as a package like any other (docs/python.md, "Installing"): in a temporary
# folder, a copy of python/ installed offline into a venv that sees Debian's packages, exactly
#   /usr/bin/python3 -m venv --system-site-packages V
#   V/bin/pip install --no-build-isolation --no-deps ./python
# then, from another folder: `import formation_sim` is the installed copy, the distribution
# declares its dependencies (numpy, h5py, pandas, PyYAML; matplotlib as the `plot` extra), and
# `python -m formation_sim.plot` and the console script formation-sim-plot draw the same figures
# as scripts/plot.py from the repository, on a file the built executable writes.
# Usage: pip_install_test.sh FORMATION_SIM SOURCE_DIR
set -euo pipefail
exe=$1 src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/formation_pip.XXXXXX")
trap 'rm -rf -- "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }
# No index, no self-check: the install must not need the network.
export PIP_NO_INDEX=1 PIP_DISABLE_PIP_VERSION_CHECK=1 PYTHONDONTWRITEBYTECODE=1

# The sources as a checkout has them (no build/ or egg-info of an earlier build).
mkdir pkg
cp -r "$src/python/pyproject.toml" "$src/python/formation_sim" pkg/
mv pkg python
rm -rf python/formation_sim/__pycache__

/usr/bin/python3 -m venv --system-site-packages V >venv.log 2>&1 || { cat venv.log; fail "venv"; }
V/bin/pip install --no-build-isolation --no-deps ./python >pip.log 2>&1 ||
  { cat pip.log; fail "pip install"; }
grep -q "Successfully installed formation-sim-" pip.log || { cat pip.log; fail "pip: not installed"; }

mkdir elsewhere && cd elsewhere
site=$(../V/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
../V/bin/python - "$site" <<'PY' || fail "import or metadata"
import importlib.metadata as md, os, sys
import formation_sim
site = os.path.realpath(sys.argv[1])
where = os.path.realpath(formation_sim.__file__)
assert where.startswith(site + os.sep), f"formation_sim from {where}, not the venv's {site}"
assert formation_sim.__version__ == md.version("formation-sim"), md.version("formation-sim")
requires = md.requires("formation-sim")
# Requirement strings as written in METADATA ("matplotlib ; extra == 'plot'"), spaces and
# quotes normalised.
norm = sorted(r.replace(" ", "").replace("'", '"') for r in requires)
assert norm == ["PyYAML", "h5py", 'matplotlib;extra=="plot"', "numpy", "pandas"], requires
assert md.metadata("formation-sim").get_all("Provides-Extra") == ["plot"]
scripts = [e for e in md.entry_points(group="console_scripts") if e.name == "formation-sim-plot"]
assert len(scripts) == 1 and scripts[0].value == "formation_sim.plot:main", scripts
print("import and metadata: ok")
PY

# One version: the package's (formation_sim.__version__) is the project's (CMakeLists.txt).
version_cli=$("$exe" --version | cut -d' ' -f1)
version_py=$(../V/bin/python -c 'import formation_sim; print(formation_sim.__version__)')
[[ $version_py == "$version_cli" ]] ||
  fail "formation_sim.__version__ $version_py is not formation-sim's $version_cli"

../V/bin/python -m formation_sim.plot --help >help.txt || fail "-m formation_sim.plot --help"
grep -q "RESULT.h5" help.txt || fail "help: $(cat help.txt)"
../V/bin/formation-sim-plot --help >help2.txt || fail "formation-sim-plot --help"

# The same figures as the repository's scripts/plot.py, byte for byte the same file names.
"$exe" run "$src/scenarios/paper_turn.yaml" --set duration=10 -o turn.h5 --quiet
../V/bin/python -m formation_sim.plot turn.h5 -o figs_module --dpi 50 >module.txt
../V/bin/formation-sim-plot turn.h5 -o figs_console --dpi 50 >console.txt
/usr/bin/python3 "$src/scripts/plot.py" turn.h5 -o figs_script --dpi 50 >script.txt
names() { sed 's|.*/||' "$1" | sort; }
[[ $(wc -l <script.txt) -eq 9 ]] || fail "scripts/plot.py: $(cat script.txt)"
[[ $(names module.txt) == "$(names script.txt)" ]] || fail "module figures: $(cat module.txt)"
[[ $(names console.txt) == "$(names script.txt)" ]] || fail "console figures: $(cat console.txt)"
# shellcheck disable=SC2046
/usr/bin/python3 "$src/tests/scripts/check_png.py" $(cat module.txt) || fail "invalid PNG"

# A Monte Carlo file: the installed package alone draws its Monte Carlo figures too
# (formation_sim.plot_monte_carlo), as scripts/plot.py does from the repository.
"$exe" run "$src/scenarios/lateral_map_mc.yaml" --set duration=8 --runs 3 -o mc.h5 --quiet
../V/bin/python -m formation_sim.plot mc.h5 -o figs_mc --dpi 40 >mc.txt 2>mc.err ||
  fail "Monte Carlo file: $(cat mc.err)"
/usr/bin/python3 "$src/scripts/plot.py" mc.h5 -o figs_mc_script --dpi 40 >mc_script.txt
[[ $(names mc.txt) == "$(names mc_script.txt)" ]] || fail "Monte Carlo figures: $(cat mc.txt)"
grep -q "/mc_iae_difference.png" mc.txt || fail "no Monte Carlo figure: $(cat mc.txt mc.err)"

# Bad input through the installed module: exit 2, one line, no traceback.
printf 'not hdf5\n' >bad.h5
rc=0; ../V/bin/python -m formation_sim.plot bad.h5 -o bad_figs >out.txt 2>err.txt || rc=$?
[[ $rc -eq 2 && $(wc -l <err.txt) -eq 1 ]] || fail "bad.h5: exit $rc, stderr: $(cat err.txt)"
grep -q "bad.h5: not an HDF5 file" err.txt || fail "bad.h5: $(cat err.txt)"
echo "pip_install_test: ok"
