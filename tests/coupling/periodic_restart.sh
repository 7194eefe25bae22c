#!/usr/bin/env bash
# The periodic-state stop and the rigid-to-flexible restart, end to end on the coarse wing grid
# (a few pseudo-iterations per step: this checks the program's logic, not the physics):
#  1. the rigid wing with time.steps_per_period = 6, time.periods = 4 and
#     time.periodic_tolerance = 1: the run must stop at the first completed period whose
#     relative change is at most 1 (as <prefix>.periods.csv records them), with every output of a
#     last step, or run all 4 periods;
#  2. its last checkpoint continued as the flexible wing for one step: the beam starts
#     undeformed (the log says so), and the step runs with the beam (a beam file is written).
# Arguments: <build dir> <source dir>
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-periodic.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail() { echo "FAILED: $*"; exit 1; }
grep -v '^dt = ' "$src/examples/heathcote-flexible/settings.toml" > settings.toml
"$build/tools/flapwing-wing-grid" --level coarse --settings settings.toml -o case.cgns > grid.log ||
  { cat grid.log; fail "grid"; }
run() { mpirun -np 2 --oversubscribe "$build/coupling/flapwing" case.cgns "$@"; }

run --set structure.model=rigid --set time.steps_per_period=6 --set time.periods=4 \
  --set time.periodic_tolerance=1.0 --set pseudo.max_iterations=4 --set output.prefix=rigid \
  --set output.checkpoint_interval=0 | tee rigid.log
grep -q "done in" rigid.log || fail "rigid run did not finish"
grep -q "6 steps per period" rigid.log || fail "time.steps_per_period did not set the step"
python3 - <<'PY' || fail "periods file, history and stop disagree"
import csv
periods = list(csv.DictReader(open("rigid.periods.csv")))
history = list(csv.DictReader(open("rigid.history.csv")))
log = open("rigid.log").read()
assert periods, "no completed period"
for n, p in enumerate(periods, 1):
    assert int(p["period"]) == n and int(p["steps"]) == 6, p
    assert abs(float(p["tip_peak_to_peak_ratio"]) - 2 * float(p["tip_amplitude_ratio"])) < 1e-9
changes = [float(p["relative_change"]) for p in periods]
assert changes[0] == -1.0, "the first period has no predecessor"
stop = next((n for n, c in enumerate(changes, 1) if n > 1 and c <= 1.0), None)
if stop is None:
    assert len(periods) == 4 and "periodic state" not in log
else:
    assert len(periods) == stop, (len(periods), stop)
    assert periods[-1]["periodic"] == "1"
    assert f"periodic state after period {stop}" in log
assert int(history[-1]["step"]) == 6 * len(periods), history[-1]["step"]
print(f"periods: {len(periods)}, changes {changes}")
PY
checkpoint=$(ls rigid.checkpoint_*.h5 | tail -n 1)
[ -n "$checkpoint" ] || fail "no checkpoint of the last step"
last=$(python3 -c "import csv; print(list(csv.DictReader(open('rigid.history.csv')))[-1]['step'])")
run --restart "$checkpoint" --set time.steps_per_period=6 --set time.steps=$((last + 1)) \
  --set pseudo.max_iterations=4 --set coupling.max_subiterations=2 --set output.prefix=flex |
  tee flex.log
grep -q "done in" flex.log || fail "flexible restart did not finish"
grep -q "the checkpoint holds a rigid wing: the beam starts undeformed" flex.log ||
  fail "no word of the rigid start"
ls flex.beam_*.vtk > /dev/null 2>&1 || fail "no beam output of the flexible step"
[ "$(tail -n 1 flex.history.csv | cut -d, -f1)" = "$((last + 1))" ] || fail "flexible step missing"
echo "periodic stop and rigid-to-flexible restart: OK"
