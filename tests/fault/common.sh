# Shared by the fault tests: a scratch directory with the cavity case (4 zones, 1024 cells) and
# helpers that run flapwing on 2 ranks with a time limit (a hang is a failure, never a wait).
# Sourced with <build dir> <source dir> as $1 $2.
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-fault.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
flapwing=$build/coupling/flapwing
"$build/tools/flapwing-case" "$src/examples/cavity/case.toml" -o case.cgns > /dev/null
# A few cheap unsteady steps with every output at every step.
quick=(--set time.mode=unsteady --set time.dt=0.01 --set pseudo.max_iterations=3
       --set output.volume_interval=1 --set output.surface_interval=1
       --set output.checkpoint_interval=1)
fail() { echo "FAILED: $*"; exit 1; }
# mpirun on 2 ranks. Signals go to the ranks, as a batch system sends them (Open MPI's mpirun
# forwards its own SIGTERM but kills the ranks 1 s later, before a long step ends).
# Background runs: "${mpi[@]}" ... & and $! is mpirun.
mpi=(mpirun -np 2 --oversubscribe "$flapwing")
run() {
  shift  # the rank count: always 2 here
  "${mpi[@]}" "$@"
}
ranks_of() { pgrep -P "$1"; }  # the rank processes of the mpirun with pid $1
# wait_for <mpirun pid> <seconds>: waits for the background run; past the limit it kills it and
# fails (a hang). Sets $rc to the run's exit code.
wait_for() {
  local pid=$1 limit=$2
  (sleep "$limit"; touch "hang.$pid"; kill -9 $(ranks_of "$pid") "$pid" 2>/dev/null) &
  local dog=$!
  rc=0
  wait "$pid" || rc=$?
  kill "$dog" 2>/dev/null || true
  wait "$dog" 2>/dev/null || true
  [ ! -e "hang.$pid" ] || fail "run $pid did not stop within $limit s"
}
# Waits until file $1 has at least $2 lines (at most 30 s).
wait_lines() {
  for _ in $(seq 300); do
    [ "$(cat "$1" 2>/dev/null | wc -l)" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "$1 did not reach $2 lines"
}
# expect_error <seconds> <message> <flapwing args...>: 2 ranks, exit code 1 with the message,
# within the time limit.
expect_error() {
  local limit=$1 want=$2; shift 2
  local out rc=0
  out=$(timeout -s KILL "$limit" mpirun -np 2 --oversubscribe "$flapwing" "$@" 2>&1) || rc=$?
  [ "$rc" -ne 137 ] || { echo "$out" | tail -5; fail "hang (killed after $limit s): $*"; }
  [ "$rc" -eq 1 ] || { echo "$out" | tail -5; fail "exit code $rc, not 1: $*"; }
  echo "$out" | grep -qF -- "$want" || { echo "$out" | tail -8; fail "message '$want' missing: $*"; }
  echo "  ok ($rc): $want"
}
# Time levels in a CGNS series (distinct FlowSolution_<n> nodes); 0 if the file is unreadable.
levels() {
  cgnslist "$1" 2>/dev/null | grep -o "FlowSolution_[0-9]*" | sort -u | wc -l || echo 0
}
check_series() {
  local f
  for f in "$@"; do
    cgnscheck "$f" > "$f.check" 2>&1 || { cat "$f.check"; fail "cgnscheck $f"; }
    if grep -q "^ERROR" "$f.check"; then cat "$f.check"; fail "cgnscheck errors in $f"; fi
  done
}
newest_checkpoint() { ls "$1".checkpoint_*.h5 2>/dev/null | sort | tail -1; }
