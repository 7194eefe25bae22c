#!/usr/bin/env bash
# Fault injection: SIGTERM, SIGINT and SIGHUP sent to one rank stop both at the same step with a
# checkpoint of that step, a message and exit code 128 + signal; the checkpoint restarts. A
# second signal ends the run at once. run.wall_time stops the run with a checkpoint (exit 2).
# Arguments: <build dir> <source dir>
. "$(dirname "$0")/common.sh"
long=(--set time.steps=100000 --set output.volume_interval=0 --set output.surface_interval=0
      --set output.checkpoint_interval=0)

stop_with() {  # <signal> <rank> <exit code>
  local sig=$1 rank=$2 code=$3 p=$1$2
  "${mpi[@]}" case.cgns "${quick[@]}" "${long[@]}" --set output.prefix=$p > $p.log 2>&1 &
  local mp=$!
  wait_lines $p.history.csv 4
  kill -s "$sig" $(ranks_of $mp | sed -n "$((rank + 1))p")
  wait_for $mp 60
  # mpirun reports the first non-zero exit of a rank as its own only sometimes: the ranks'
  # code is in its report, the message in the log.
  grep -q "SIG$sig received" $p.log || { cat $p.log; fail "$sig: no message"; }
  grep -q "Exit code: *$code" $p.log || [ $rc -eq $code ] || { cat $p.log; fail "$sig: exit code"; }
  local last ckpt
  last=$(tail -1 $p.history.csv | cut -d, -f1)
  ckpt=$(newest_checkpoint $p)
  [ "$ckpt" = "$(printf "%s.checkpoint_%08d.h5" $p "$last")" ] ||
    fail "$sig: checkpoint $ckpt is not that of the last step $last in the history"
  grep -q "stopped after step $last of 100000: SIG$sig received" $p.log ||
    { cat $p.log; fail "$sig: stop line"; }
  run 2 case.cgns "${quick[@]}" --set time.steps=$((last + 2)) --set output.prefix=$p \
    --restart "$ckpt" > $p.restart.log || fail "$sig: restart from $ckpt"
  grep -q "step $((last + 2))/$((last + 2))" $p.restart.log || fail "$sig: restart did not finish"
  echo "  ok: SIG$sig to rank $rank: stopped after step $last with its checkpoint, restarted"
}
stop_with TERM 1 143
stop_with INT 0 130
stop_with HUP 1 129

echo "SIGTERM to mpirun (Ctrl-C, kill of the launcher), launched as documented with"
echo "odls_base_sigkill_timeout = 5: the ranks get it 5 s later, stop cleanly within the next 5 s"
# Steps of about 0.1 s: mpirun reads no output while it waits, and a rank that fills the pipe
# (64 kB of progress lines) blocks until the SIGKILL.
mpirun --mca odls_base_sigkill_timeout 5 -np 2 --oversubscribe "$flapwing" case.cgns "${quick[@]}" \
  "${long[@]}" --set pseudo.max_iterations=100 --set pseudo.drop=20 \
  --set output.prefix=launcher > launcher.log 2>&1 &
mp=$!
wait_lines launcher.history.csv 4
kill -TERM $mp
wait_for $mp 60
last=$(tail -1 launcher.history.csv | cut -d, -f1)
grep -q "stopped after step $last of 100000: SIGTERM received" launcher.log ||
  { cat launcher.log; fail "mpirun SIGTERM: no clean stop"; }
[ "$(newest_checkpoint launcher)" = "$(printf "launcher.checkpoint_%08d.h5" "$last")" ] ||
  fail "mpirun SIGTERM: the checkpoint is not that of the last step $last"
echo "  ok: stopped after step $last with its checkpoint"

echo "a second signal ends the run at once (long steps: up to 50000 pseudo-iterations)"
"${mpi[@]}" case.cgns "${quick[@]}" "${long[@]}" --set pseudo.max_iterations=50000 \
  --set pseudo.drop=20 --set output.prefix=twice > twice.log 2>&1 &
mp=$!
wait_lines twice.history.csv 1  # the header: step 1 (long) is under way
r1=$(ranks_of $mp | sed -n 2p)
kill -TERM "$r1"
sleep 0.2
kill -TERM "$r1"
wait_for $mp 30
grep -q "second signal: stopping at once" twice.log || { cat twice.log; fail "second signal"; }
! grep -q "stopped after step" twice.log || { cat twice.log; fail "second signal: the step ended"; }
echo "  ok"

echo "run.wall_time = 4 s stops the run with a checkpoint"
rc=0
run 2 case.cgns "${quick[@]}" "${long[@]}" --set run.wall_time=4 --set output.prefix=wall \
  > wall.log 2>&1 || rc=$?
grep -q "run.wall_time = 4 s reached" wall.log || { cat wall.log; fail "wall time message"; }
grep -q "Exit code: *2" wall.log || [ $rc -eq 2 ] || { cat wall.log; fail "wall time exit code"; }
last=$(tail -1 wall.history.csv | cut -d, -f1)
[ "$(newest_checkpoint wall)" = "$(printf "wall.checkpoint_%08d.h5" "$last")" ] ||
  fail "wall time: no checkpoint of the last step $last"
echo "  ok: stopped after step $last"
echo "fault_signals: all checks passed"
