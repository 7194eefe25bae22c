#!/usr/bin/env bash
# Runs the heavy flow-solver verification cases that CI skips (Catch2 hidden tags),
# in a Release build of the flow tests only:
#   flow_cavity        [.long]  Re = 1000 cavity on 64 x 64 wall-clustered cells vs Ghia (1982)
#   flow_mms           [.long]  MMS orders on 8/16/32 cells per block (Euler: band 0.3, v 1.76 is
#                               pre-asymptotic; Navier-Stokes Re 200; Re 20 with the characteristic
#                               boundary closure and one Ur floor on every grid)
#   flow_cylinder_mach [.long]  unpreconditioned cylinder at M = 0.01 (measurement only)
#   flow_diagonal_adi  [.long]  flat plate: the diagonal AF-ADI's solution equals the block one's
#   flow_flat_plate    [.long]  Blasius c_f with eps = 1e-3 and the stagnation floor (~1 min)
#   flow_mms           [.solver-bug]  NS orders at Re = 20, characteristic closure, default floors
#                                     (pressure 1.78 on 16/32: the viscous Ur floor switches on
#                                     between 16 and 32; see the case in test_mms.cpp)
#   flow_mms           [.mms64] MMS orders on 16/32/64 cells per block, a 0.1 band
#                               (~30 min CPU each; only with FLAPWING_VERIFY_MMS64=1)
# (the [.solver-bug] ones only with FLAPWING_VERIFY_KNOWN_BUGS=1)
# Usage: tools/verify_flow.sh [build-dir [--param NAME=VALUE ...]]   (default build-verify);
# the parameters go to every case (tests/test_params.hpp), e.g. --param verbose for residual
# histories. Expect ~10-15 min on one core.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-verify}
[[ $# -gt 0 ]] && shift
params=("$@")
targets="flow_cavity flow_mms flow_cylinder_mach flow_flat_plate flow_diagonal_adi"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target $targets -j2
bin=$build/tests/solver_flow
status=0
run() {
  local exe=$1 spec=$2
  echo "=== $exe $spec"
  local t0=$SECONDS
  "$bin/$exe" "$spec" "${params[@]}" || status=1
  echo "=== $exe $spec: $((SECONDS - t0)) s"
}
run flow_cavity "[.long]"
run flow_mms "[.long]"
run flow_cylinder_mach "[.long]"
run flow_diagonal_adi "[.long]"
run flow_flat_plate "[.long]"
if [[ ${FLAPWING_VERIFY_MMS64:-0} == 1 ]]; then
  run flow_mms "[.mms64]"
fi
if [[ ${FLAPWING_VERIFY_KNOWN_BUGS:-0} == 1 ]]; then
  run flow_mms "[.solver-bug]"
fi
exit $status
