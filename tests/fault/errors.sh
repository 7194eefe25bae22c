#!/usr/bin/env bash
# Fault injection: every error that one rank alone raises (history file, series and checkpoint
# writes, a checkpoint read, the prefix lock, a fault outside every agreement point) stops both
# ranks with exit code 1 and the message, within seconds, and what was written before survives.
# Arguments: <build dir> <source dir>
. "$(dirname "$0")/common.sh"
limit=60  # s; a stop takes 1-3 s here, Comm::agree's deadline 10 s: more is a hang

echo "history path is a directory (rank 0 alone writes it)"
mkdir h.history.csv
expect_error $limit "h.history.csv: cannot write the history file (Is a directory)" \
  case.cgns "${quick[@]}" --set time.steps=3 --set output.prefix=h

echo "restart with a history file holding garbage rows"
run 2 case.cgns "${quick[@]}" --set time.steps=3 --set output.prefix=g > g.log
echo "garbage,row" >> g.history.csv
cp g.history.csv g.history.before
expect_error $limit "g.history.csv: not a flapwing history file (row 'garbage,row')" \
  case.cgns "${quick[@]}" --set time.steps=3 --set output.prefix=g \
  --restart g.checkpoint_00000002.h5
cmp g.history.csv g.history.before || fail "the refused restart changed the history"

echo "history write fails at step 2 (rank 0, disk full)"
FLAPWING_FAULT="history#2" expect_error $limit \
  "f.history.csv: cannot write the history file (No space left on device)" \
  case.cgns "${quick[@]}" --set time.steps=4 --set output.prefix=f

for kind in volume surface; do
  echo "$kind series: its 4th write (after the new file, steps 0, 1) fails (rank 0, disk full)"
  FLAPWING_FAULT="write:$kind.cgns#4" expect_error $limit \
    "w$kind.$kind.cgns: cannot write w$kind.$kind.cgns.tmp (injected fault) (No space left on device)" \
    case.cgns "${quick[@]}" --set time.steps=4 --set output.prefix=w$kind
  check_series w$kind.$kind.cgns
  [ "$(levels w$kind.$kind.cgns)" -eq 2 ] || fail "$kind series lost levels: $(levels w$kind.$kind.cgns)"
  [ ! -e w$kind.$kind.cgns.tmp ] || fail "temporary $kind file left behind"
  echo "  restart goes on from the newest checkpoint"
  run 2 case.cgns "${quick[@]}" --set time.steps=4 --set output.prefix=w$kind \
    --restart "$(newest_checkpoint w$kind)" > w$kind.log || fail "restart after a failed write"
  check_series w$kind.$kind.cgns
done

echo "checkpoint write fails at step 3: checkpoints 1, 2 stay and restart"
FLAPWING_FAULT="write:.checkpoint_#3" expect_error $limit "(No space left on device)" \
  case.cgns "${quick[@]}" --set time.steps=5 --set output.prefix=c
[ "$(newest_checkpoint c)" = c.checkpoint_00000002.h5 ] || fail "newest checkpoint $(newest_checkpoint c)"
run 2 case.cgns "${quick[@]}" --set time.steps=5 --set output.prefix=c \
  --restart c.checkpoint_00000002.h5 > c.log || fail "restart from the kept checkpoint"
grep -q "step 5/5" c.log || fail "restart did not reach step 5"

# The writers take the zones one at a time from collective gathers: a write failing between two
# zones must still end every rank's gathers and agree on the error, not leave the others
# waiting for the next zone (then the deadline would end the job: "did not stop").
# <fault target> <volume levels that must survive>: volume write of step 2, checkpoint of step 2.
for case in "volume.cgns:blk2#3 2" ".checkpoint_00000002.h5.tmp:blk3 3"; do
  read -r target want <<< "$case"
  echo "a full disk in the middle of a write ($target: zone 2 or 3 of 4)"
  rc=0
  out=$(FLAPWING_FAULT="zone:$target" timeout -s KILL $limit mpirun -np 2 --oversubscribe \
    "$flapwing" case.cgns "${quick[@]}" --set time.steps=4 --set output.prefix=m 2>&1) || rc=$?
  [ $rc -eq 1 ] || { echo "$out" | tail -5; fail "exit code $rc, not 1 ($target)"; }
  echo "$out" | grep -q "injected fault) (No space left on device)" ||
    { echo "$out" | tail -5; fail "no message ($target)"; }
  ! echo "$out" | grep -q "did not stop" || { echo "$out" | tail -5; fail "not agreed ($target)"; }
  check_series m.volume.cgns m.surface.cgns
  [ "$(levels m.volume.cgns)" -eq "$want" ] || fail "volume levels: $(levels m.volume.cgns)"
  [ "$(newest_checkpoint m)" = m.checkpoint_00000001.h5 ] || fail "checkpoint 1 lost ($target)"
  rm -f m.*
  echo "  ok"
done

ckpt=$(newest_checkpoint c)
for rank in 0 1; do
  echo "checkpoint read fails on rank $rank alone at a restart"
  FLAPWING_FAULT="read@$rank" expect_error $limit "$ckpt: cannot read (injected fault)" \
    case.cgns "${quick[@]}" --set time.steps=9 --set output.prefix=r$rank --restart "$ckpt"
done

for rank in 0 1; do
  echo "an error on rank $rank alone outside every agreement point (the deadline stops all)"
  FLAPWING_FAULT="step@$rank#2" expect_error $limit \
    "step 2: injected fault on this rank alone" \
    case.cgns "${quick[@]}" --set time.steps=4 --set output.prefix=s$rank
  [ -s s$rank.checkpoint_00000001.h5 ] || fail "checkpoint of step 1 lost"
done

echo "output directory below a regular file"
echo text > plain
expect_error $limit "output.directory 'plain/out': cannot create it (Not a directory)" \
  case.cgns "${quick[@]}" --set time.steps=2 --set output.directory=plain/out

echo "two runs on one output prefix: the second refuses, naming the first"
"${mpi[@]}" case.cgns "${quick[@]}" --set time.steps=100000 --set output.prefix=l > l1.log 2>&1 &
first=$!
wait_lines l.history.csv 2
expect_error $limit "output prefix 'l' is in use by another run (flapwing pid" \
  case.cgns "${quick[@]}" --set time.steps=3 --set output.prefix=l
kill -TERM $(ranks_of "$first")
wait_for "$first" 60
grep -q "stopped after step" l1.log || { cat l1.log; fail "the first run did not stop cleanly"; }
echo "  a run killed with -9 leaves no stuck lock"
"${mpi[@]}" case.cgns "${quick[@]}" --set time.steps=100000 --set output.prefix=k > k1.log 2>&1 &
first=$!
wait_lines k.history.csv 2
kill -9 $(ranks_of "$first") || true
wait "$first" || true
[ -e k.lock ] || fail "the killed run's lock file is gone: the test proves nothing"
run 2 case.cgns "${quick[@]}" --set time.steps=2 --set output.prefix=k > k2.log ||
  fail "the lock of a killed run stuck"
echo "fault_errors: all checks passed"
