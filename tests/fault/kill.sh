#!/usr/bin/env bash
# Fault injection: kill -9 at random moments (every other one once a write is under way) of a
# run that writes the volume and surface series and a checkpoint at every step, 20 times in a
# row, each time restarting from the newest checkpoint. After every kill: the series pass cgnscheck and hold every step up to the newest
# checkpoint (no earlier output lost), the checkpoint reads, and the restart goes on.
# (FLAPWING_FAULT write failures, the full disk, are in fault_errors.)
# Arguments: <build dir> <source dir> [kills]
. "$(dirname "$0")/common.sh"
kills=${3:-20}
RANDOM=20  # the same moments on every run of the test
args=(case.cgns "${quick[@]}" --set time.steps=100000 --set output.prefix=k
      --set output.checkpoint_keep=2)
mid_write=0
restart=()
for kill in $(seq "$kills"); do
  "${mpi[@]}" "${args[@]}" "${restart[@]}" > run$kill.log 2>&1 &
  mp=$!
  # Past the set-up (the first step's line), then a random moment within about 0.6 s; every
  # other kill then waits for a write to be under way (its temporary file).
  for _ in $(seq 300); do grep -q "  step " run$kill.log && break; sleep 0.02; done
  sleep "0.$(printf "%03d" $((RANDOM % 600)))"
  if [ $((kill % 2)) -eq 0 ]; then
    for _ in $(seq 2000); do compgen -G "k.*.tmp" > /dev/null && break; done
  fi
  victim=$(ranks_of $mp | sed -n "$((RANDOM % 2 + 1))p")
  kill -9 "$victim" 2>/dev/null || true
  wait $mp 2>/dev/null || true
  ls k.*.tmp > /dev/null 2>&1 && mid_write=$((mid_write + 1))
  ckpt=$(newest_checkpoint k)
  [ -n "$ckpt" ] || fail "kill $kill: no checkpoint at all"
  "$build/tools/flapwing-checkpoint" info "$ckpt" > info.log 2>&1 ||
    { cat info.log; fail "kill $kill: $ckpt unreadable"; }
  step=$((10#$(echo "$ckpt" | sed 's/.*_\([0-9]*\)\.h5/\1/')))
  check_series k.volume.cgns k.surface.cgns
  for f in k.volume.cgns k.surface.cgns; do
    [ "$(levels $f)" -ge $((step + 1)) ] ||
      fail "kill $kill: $f has $(levels $f) levels, the checkpoint is at step $step"
  done
  restart=(--restart "$ckpt")
done
echo "  $kills kills, $mid_write of them during a write (a temporary file left), 0 outputs lost"
"${mpi[@]}" case.cgns "${quick[@]}" --set time.steps=$((step + 2)) --set output.prefix=k \
  --set output.checkpoint_keep=2 --restart "$ckpt" > last.log 2>&1 || { cat last.log; fail "last restart"; }
grep -q "step $((step + 2))/" last.log || fail "the last restart did not finish"
[ "$mid_write" -ge 1 ] || fail "no kill hit a write: the test proves little"
echo "fault_kill: all checks passed"
