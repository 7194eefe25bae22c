#!/usr/bin/env bash
# A real full disk: the run writes into a small tmpfs until a write fails with ENOSPC. It must
# stop with exit code 1 and a message naming the file and "No space left on device", keep its
# earlier checkpoints and every earlier step of the CGNS series readable, leave no temporary
# file, and continue from its newest checkpoint once there is space again. Two ways to fill it:
# the series (their copy-and-rename write needs the size of the file) and the checkpoints.
# Needs root and mount(2) (skipped with exit code 77 otherwise).
# Arguments: <build dir> <source dir>
. "$(dirname "$0")/common.sh"
disk=$work/disk
mkdir "$disk"
if [ "$(id -u)" -ne 0 ] || ! mount -t tmpfs -o size=1m flapwing-full-disk "$disk" 2> mount.err; then
  echo "SKIPPED: cannot mount a tmpfs here (needs root and mount permission): $(cat mount.err)"
  exit 77
fi
trap 'umount "$disk" 2>/dev/null; rm -rf "$work"' EXIT

fill() {  # <name> <flapwing settings...>: runs until the disk is full; checks what it left
  local name=$1; shift
  rm -rf "${disk:?}"/*
  mount -o remount,size=1m "$disk"
  "${mpi[@]}" case.cgns "${quick[@]}" --set time.steps=100000 --set output.directory="$disk" \
    --set output.prefix=$name "$@" > $name.log 2>&1 &
  wait_for $! 120
  [ $rc -ne 0 ] || fail "$name: the run did not fail on the full disk"
  grep -q "^flapwing: error: $disk/$name\.[a-z_0-9.]*: .*(No space left on device)" $name.log ||
    { tail -12 $name.log; fail "$name: no message naming the file and the reason"; }
  grep -q "did not stop" $name.log && { tail -12 $name.log; fail "$name: the ranks did not agree"; }
  echo "  $(grep "^flapwing: error:" $name.log | sed "s|$disk/||g")"
  ! ls "$disk"/*.tmp 2> /dev/null || fail "$name: temporary files left on the full disk"
  check_series "$disk/$name.volume.cgns" "$disk/$name.surface.cgns"
  local c
  for c in "$disk/$name".checkpoint_*.h5; do
    "$build/tools/flapwing-checkpoint" info "$c" > /dev/null || fail "$name: $c is unreadable"
  done
  last=$(tail -1 "$disk/$name.history.csv" | cut -d, -f1)
  ckpt=$(newest_checkpoint "$disk/$name")
  [ -n "$ckpt" ] || fail "$name: no checkpoint left"
}

# <name> <volume levels wanted before> <after> <flapwing settings...>
restart_with_space() {
  local name=$1 volume_levels=$2 after=$3; shift 3
  [ "$(levels "$disk/$name.volume.cgns")" -eq "$volume_levels" ] ||
    fail "$name: the volume series holds $(levels "$disk/$name.volume.cgns") levels, not $volume_levels"
  mount -o remount,size=64m "$disk"
  local step=${ckpt##*_}
  step=$((10#${step%.h5}))
  run 2 case.cgns "${quick[@]}" --set time.steps=$((step + 3)) --set output.directory="$disk" \
    --set output.prefix=$name "$@" --restart "$ckpt" > $name.restart.log 2>&1 ||
    { tail -8 $name.restart.log; fail "$name: restart from $ckpt"; }
  [ "$(tail -1 "$disk/$name.history.csv" | cut -d, -f1)" -eq $((step + 3)) ] ||
    fail "$name: the history does not end at step $((step + 3))"
  check_series "$disk/$name.volume.cgns" "$disk/$name.surface.cgns"
  [ "$(levels "$disk/$name.volume.cgns")" -eq "$((after))" ] ||
    fail "$name: the volume series holds $(levels "$disk/$name.volume.cgns") levels after the restart, not $((after))"
  echo "  ok: stopped at step $last, restarted from $(basename "$ckpt") with space, on to step $((step + 3))"
}

echo "the series fill the disk (every output at every step)"
fill series
# Levels 0 .. last - 1 were written (the write of step `last` failed), so `last` of them;
# after the restart from step s on to s + 3: 0 .. s + 3.
restart_with_space series "$last" 'step + 4'

echo "the checkpoints fill the disk (all kept; the series at the first step only)"
fill ckpt --set output.checkpoint_keep=1000 --set output.volume_interval=0 \
  --set output.surface_interval=0
# Level 0; the restart adds its first and last steps.
restart_with_space ckpt 1 3 --set output.checkpoint_keep=1000 --set output.volume_interval=0 \
  --set output.surface_interval=0
echo "fault_full_disk: all checks passed"
