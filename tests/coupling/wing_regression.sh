#!/usr/bin/env bash
# Regression: the flexible Heathcote wing on the coarse grid, shortened to 4 steps
# with IQN-ILS reusing past steps. A run restarted at step 2 continues the history of the
# uninterrupted run (to 1e-10) and ends in the same checkpoint (grid levels, beam, accelerator,
# RBF centres: bit for bit); 1 and 2 ranks give the same history to 1e-10 (fixed pieces).
# Arguments: <build dir> <source dir>
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-wing.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() { mpirun -np "$1" --oversubscribe "$build/coupling/flapwing" "${@:2}"; }
fail() { echo "FAILED: $*"; exit 1; }
compare() { python3 "$src/tests/coupling/compare_histories.py" "$@"; }

"$build/tools/flapwing-wing-grid" --level coarse -o wing.cgns \
  --settings "$src/examples/heathcote-flexible/settings.toml" > grid.log || { cat grid.log; fail grid; }
short=(--set time.steps=4 --set pseudo.max_iterations=12 --set coupling.max_subiterations=4
       --set coupling.reuse=2 --set output.checkpoint_interval=2 --set partition.min_pieces=8
       --set output.volume_interval=0 --set output.surface_interval=0)
run 2 wing.cgns "${short[@]}" --set output.prefix=a > a.log || { cat a.log; fail "run a"; }
cat a.log
grep -q "flexible wing, f = 1.738 Hz, k = 1.82" a.log || fail "motion summary"
grep -q "step 4/4" a.log || fail "progress lines"
[ "$(wc -l < a.history.csv)" -eq 5 ] || fail "history has a header and 4 rows"
head -1 a.history.csv | grep -q "t_over_T,CL,CT" || fail "history header"
# A step that reached the sub-iteration cap is marked in the history and warned about in the log.
unconverged=$(awk -F, 'NR > 1 && $18 == 0' a.history.csv | wc -l)
warned=$(grep -c "WARNING: step at t" a.log || true)
[ "$unconverged" -eq "$warned" ] || fail "$unconverged unconverged steps but $warned warnings"
echo "unconverged steps (cap of 4 sub-iterations): $unconverged"

run 2 wing.cgns "${short[@]}" --restart a.checkpoint_00000002.h5 --set output.prefix=b > b.log ||
  { cat b.log; fail "restart"; }
compare a.history.csv b.history.csv 1e-10 3 || fail "restarted history differs"
"$build/tools/flapwing-checkpoint" diff a.checkpoint_00000004.h5 b.checkpoint_00000004.h5 ||
  fail "restarted run ends in another checkpoint"

run 1 wing.cgns "${short[@]}" --set output.prefix=c > c.log || { cat c.log; fail "np 1"; }
compare a.history.csv c.history.csv 1e-10 || fail "np 1 and np 2 histories differ"
# Bad wing settings stop at --check with a message naming the key and value.
expect_error() {
  local want=$1; shift
  if out=$(run 2 wing.cgns --check "$@" 2>&1); then fail "expected failure: $*"; fi
  echo "$out" | grep -qF -- "$want" || { echo "$out"; fail "message '$want' missing for: $*"; }
}
expect_error "'motion.frequency' = 0.000000 but the plunge" --set motion.frequency=0
expect_error "'structure.thickness' = 0.200000 m exceeds" --set structure.thickness=0.2
expect_error "needs 'time.mode' = \"unsteady\"" --set time.mode=steady
echo "wing regression: OK"
