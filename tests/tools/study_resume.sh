#!/usr/bin/env bash
# tools/flapwing-study on a short coarse campaign: a rigid case (2 periods of 4 steps, a few
# pseudo-iterations: the driver's logic, not the physics) killed with SIGKILL once it has
# written a checkpoint, then resumed from that checkpoint; a flexible case that starts from the
# rigid one's last checkpoint; a third sitting skips both; summary.csv and the figures exist.
# Arguments: <build dir> <source dir>
set -euo pipefail
build=$1 src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-study.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export FLAPWING_BUILD=$build OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail() { echo "FAILED: $*"; exit 1; }
cat > campaign.toml <<TOML
[campaign]
directory = "runs"
ranks = 2
[defaults]
settings = "$src/examples/heathcote-flexible/settings.toml"
level = "coarse"
steps_per_period = 4
set = ["pseudo.max_iterations=3", "coupling.max_subiterations=2"]
[[case]]
name = "rigid"
k = 1.82
structure = "rigid"
periods = 2
[[case]]
name = "flex"
k = 1.82
structure = "beam"
periods = 3
start_from = "rigid"
TOML
study() { /usr/bin/python3 "$src/tools/flapwing-study" campaign.toml "$@"; }

# First sitting, killed after the rigid case's first checkpoints.
setsid /usr/bin/python3 "$src/tools/flapwing-study" campaign.toml --only rigid > sit1.log 2>&1 &
pid=$!
for _ in $(seq 600); do
  [ "$(ls runs/rigid/run.checkpoint_*.h5 2>/dev/null | wc -l)" -ge 2 ] && break
  sleep 0.2
done
kill -9 -- -"$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
# Open MPI puts the ranks in process groups of their own: killing the driver's group orphans
# them, and an orphan that outlives the kill holds the prefix lock (the resumed run is then
# refused, as it should be). Kill them too, and wait until they are gone.
for _ in $(seq 300); do
  pkill -9 -f -- "$work/runs/rigid/case.cgns" 2>/dev/null || break
  sleep 0.1
done
! pgrep -f -- "$work/runs/rigid/case.cgns" > /dev/null || fail "ranks of the killed run still alive"
ls runs/rigid/run.checkpoint_*.h5 > /dev/null 2>&1 || fail "no checkpoint before the kill"
[ ! -e runs/rigid/done ] || fail "the killed case is marked done"

study > sit2.log 2>&1 || { cat sit2.log; for f in runs/*/run.log; do echo "== $f"; tail -n 30 "$f"; done; fail "second sitting"; }
grep -q "rigid: continues from rigid/run.checkpoint_" sit2.log || fail "rigid case not resumed"
grep -q "restarted from" runs/rigid/run.log || fail "no restart in the rigid log"
grep -q "flex: continues from rigid/run.checkpoint_00000008.h5" sit2.log ||
  fail "flexible case did not start from the rigid case's last checkpoint"
grep -q "the beam starts undeformed" runs/flex/run.log || fail "no rigid-to-flexible start"
[ "$(tail -n 1 runs/rigid/run.history.csv | cut -d, -f1)" = 8 ] || fail "rigid: not 8 steps"
[ "$(tail -n 1 runs/flex/run.history.csv | cut -d, -f1)" = 12 ] || fail "flex: not step 12"
/usr/bin/python3 - <<'PY' || fail "summary.csv"
import csv
rows = {r["name"]: r for r in csv.DictReader(open("runs/summary.csv"))}
assert set(rows) == {"rigid", "flex"}, rows.keys()
assert rows["rigid"]["periods"] == "2" and rows["flex"]["periods"] == "3", rows
for r in rows.values():
    float(r["mean_CT"]), float(r["tip_peak_to_peak_ratio"])
PY
study > sit3.log 2>&1 || fail "third sitting"
grep -q "rigid: done before, skipped" sit3.log && grep -q "flex: done before, skipped" sit3.log ||
  fail "finished cases not skipped"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  for f in ct_vs_k tip_vs_k lag_vs_k; do
    head -c 8 "runs/$f.png" | grep -q PNG || fail "figure $f.png"
  done
fi
printf '[[case]]\nname = "x"\nk = 1.0\nsettings = "nowhere.toml"\n' > bad.toml
/usr/bin/python3 "$src/tools/flapwing-study" bad.toml > bad.log 2>&1 && fail "bad campaign accepted"
grep -q "nowhere.toml" bad.log || fail "bad campaign: the missing settings file is not named"
echo "flapwing-study resume: OK"
