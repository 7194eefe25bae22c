#!/usr/bin/env bash
# Regression: the default case's convergence settings give the loads of the tightly converged
# solution. The flexible Heathcote wing (examples/heathcote-flexible, coarse grid, 2 ranks), first
# 10 steps with the example's own settings, against the same steps converged to 6-7 decades
# (heathcote_converged_reference.csv, whose header gives the settings). Tolerances: C_T within
# 0.5 % of the largest |C_T| of steps 2-10, the tip deflection within 0.5 %, C_L within 2 % of
# the largest |C_L| (measured: 0.22 %, 0.09 % and 1.8 %; the lift is the least converged load).
# Two decades per sub-iteration from the sub-iteration's own start are what reaches this:
# stopping later sub-iterations at two decades below the step's first residual moves C_T by
# 1.3 % of its largest value at step 3, which this test rejects.
# Arguments: <build dir> <source dir>
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-loads.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail() { echo "FAILED: $*"; exit 1; }
"$build/tools/flapwing-wing-grid" --level coarse -o wing.cgns \
  --settings "$src/examples/heathcote-flexible/settings.toml" > grid.log || { cat grid.log; fail grid; }
mpirun -np 2 --oversubscribe "$build/coupling/flapwing" wing.cgns --set time.steps=10 \
  --set output.volume_interval=0 --set output.surface_interval=0 --set output.checkpoint_interval=0 \
  --set output.phases=[] --set output.prefix=run > run.log || { cat run.log; fail run; }
python3 - "$src/tests/coupling/heathcote_converged_reference.csv" run.history.csv <<'PY' || fail "loads"
import csv, sys
ref = list(csv.DictReader(line for line in open(sys.argv[1]) if not line.startswith("#")))
run = list(csv.DictReader(open(sys.argv[2])))
assert len(run) == len(ref) == 10, (len(run), len(ref))
ct_scale = max(abs(float(r["CT"])) for r in ref[1:])
cl_scale = max(abs(float(r["CL"])) for r in ref[1:])
bad = []
for a, r in zip(run, ref):
    dct = abs(float(a["CT"]) - float(r["CT"])) / ct_scale
    dcl = abs(float(a["CL"]) - float(r["CL"])) / cl_scale
    dtip = abs(float(a["tip_z_ratio"]) / float(r["tip_z_ratio"]) - 1.0)
    print(f"step {a['step']}: C_T {float(a['CT']):.5f} ({float(r['CT']):.5f}) {dct:.2%}, "
          f"C_L {float(a['CL']):.4f} ({float(r['CL']):.4f}) {dcl:.2%}, tip {dtip:.3%}")
    if dct > 0.005 or dtip > 0.005 or dcl > 0.02:
        bad.append(a["step"])
assert not bad, f"steps {bad} outside the tolerances"
PY
echo "converged loads: OK"
