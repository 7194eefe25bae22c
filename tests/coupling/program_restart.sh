#!/usr/bin/env bash
# Regression: the flapwing program end to end on the channel example (unsteady, 4 steps). A run
# on 2 ranks writes volume, surface, history and checkpoint files that pass cgnscheck; a run
# restarted at step 2 on 3 ranks ends in a checkpoint identical to the bit to the uninterrupted
# run's (fixed pieces, so the implicit lines are the same); bad input fails with a message
# naming what is wrong.
# Arguments: <build dir> <source dir>
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-program.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run() { mpirun -np "$1" --oversubscribe "$build/coupling/flapwing" "${@:2}"; }
fail() { echo "FAILED: $*"; exit 1; }

"$build/tools/flapwing-case" "$src/examples/channel/case.toml" -o case.cgns
"$build/coupling/flapwing" --version | grep -q "flapwing 0" || fail "--version"
"$build/coupling/flapwing" --help | grep -q -- "--restart" || fail "--help"
run 2 case.cgns --check | grep -q "case checked: OK" || fail "--check"

steps=(--set time.mode=unsteady --set time.steps=4 --set time.dt=0.05
       --set pseudo.max_iterations=8 --set output.checkpoint_interval=2
       --set partition.min_pieces=6)
run 2 case.cgns "${steps[@]}" --set output.prefix=a > a.log
cat a.log
grep -q "6 pieces on 2 ranks" a.log || fail "partition summary"
grep -q "step 4/4" a.log || fail "progress lines"
[ "$(wc -l < a.history.csv)" -eq 5 ] || fail "history has a header and 4 rows"
for f in a.volume.cgns a.surface.cgns; do
  cgnscheck "$f" > "$f.check" 2>&1 || { cat "$f.check"; fail "cgnscheck $f"; }
  if grep -q "^ERROR" "$f.check"; then cat "$f.check"; fail "cgnscheck errors in $f"; fi
done
[ -f a.checkpoint_00000002.h5 ] && [ -f a.checkpoint_00000004.h5 ] || fail "no checkpoints"
ls ./*.tmp 2>/dev/null && fail "temporary checkpoint left behind"

run 3 case.cgns "${steps[@]}" --restart a.checkpoint_00000002.h5 --set output.prefix=b > b.log
grep -q "restarted from" b.log || fail "restart not reported"
"$build/tools/flapwing-checkpoint" diff a.checkpoint_00000004.h5 b.checkpoint_00000004.h5 ||
  fail "restart on another rank count did not continue the run identically"

# Restart into the same outputs: the history keeps steps 1-2 and gets 3-4 again, identical but
# for the wall time; the volume series continues.
cut -d, -f1-20 a.history.csv > a.history.before  # all but the wall time
run 2 case.cgns "${steps[@]}" --restart a.checkpoint_00000002.h5 --set output.prefix=a > c.log
cut -d, -f1-20 a.history.csv | diff - a.history.before || fail "continued history differs"
cgnscheck a.volume.cgns > a.check 2>&1 || { cat a.check; fail "cgnscheck after continuing"; }

# Bad input: every rank stops with one clear message and exit code 1, nothing hangs.
expect_error() {
  local want=$1; shift
  if out=$(run 2 "$@" 2>&1); then fail "expected failure: $*"; fi
  echo "$out" | grep -qF -- "$want" || { echo "$out"; fail "message '$want' missing for: $*"; }
}
expect_error "unknown setting 'flow.mahc' (did you mean 'flow.mach'?)" case.cgns --set flow.mahc=3
expect_error "flow.mach' = -2.0 is out of range" case.cgns --set flow.mach=-2
echo "not a cgns file" > text.cgns
expect_error "text.cgns" text.cgns
head -c 3000 case.cgns > truncated.cgns
expect_error "truncated.cgns" truncated.cgns
expect_error "a.volume.cgns" case.cgns --restart a.volume.cgns
expect_error "'output.phases' needs an unsteady run" case.cgns --check --set "output.phases=[0.5]"
expect_error "output.fields' = \"vorticty\" is not one of" case.cgns --set output.fields=vorticty
echo "program_restart: all checks passed"
