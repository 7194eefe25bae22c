#!/usr/bin/env bash
# The catalogue of bad inputs: case files, settings, checkpoints, outputs and the tools, each
# refused with exit code 1 and a message naming the file, key or value (checked for its text),
# never a crash, a hang or a silent default. Runs on 1 rank (the rank-local errors at 2 ranks
# are fault_errors).
# Arguments: <build dir> <source dir>
. "$(dirname "$0")/common.sh"
n=0
# bad <message> <program> <args...>: exit code 1 (CLI11's own checks: 105/106) and the message.
bad() {
  local want=$1 out rc=0; shift
  out=$(timeout -s KILL 60 "$@" 2>&1) || rc=$?
  [ "$rc" -ne 0 ] && [ "$rc" -ne 137 ] && [ "$rc" -lt 128 ] ||
    { echo "$out" | tail -5; fail "exit code $rc for: $*"; }
  echo "$out" | grep -qF -- "$want" || { echo "$out" | tail -5; fail "message '$want' missing: $*"; }
  n=$((n + 1))
  echo "  $n ok: $want"
}
fw=$flapwing
case_tool=$build/tools/flapwing-case
ckpt_tool=$build/tools/flapwing-checkpoint
toml=$src/examples/cavity/case.toml
unsteady=(--set time.mode=unsteady --set pseudo.max_iterations=3 --set output.checkpoint_interval=1)

echo "settings"
bad "unknown setting 'flow.mahc' (did you mean 'flow.mach'?)" $fw case.cgns --set flow.mahc=3
bad "unknown setting 'foo.bar'" $fw case.cgns --set foo.bar=1
bad "setting 'flow.mach' = -2.0 is out of range" $fw case.cgns --set flow.mach=-2
bad "setting 'flow.mach' must be a number, got 'abc'" $fw case.cgns --set flow.mach=abc
bad "setting 'flow.mach' must be a number, got ''" $fw case.cgns --set flow.mach=
bad "--set flowmach: expected section.key=value" $fw case.cgns --set flowmach
bad "setting 'time.mode' = \"sometimes\" is not one of: steady, unsteady" $fw case.cgns \
  --set time.mode=sometimes
bad "setting 'flow.viscosity' = \"water\" is not one of" $fw case.cgns --set flow.viscosity=water
bad "setting 'output.checkpoint_keep' = 0.0 is out of range" $fw case.cgns \
  --set output.checkpoint_keep=0
bad "setting 'time.dt' = 0.0 is out of range" $fw case.cgns --set time.dt=0
bad "setting 'run.wall_time' = -1.0 is out of range" $fw case.cgns --set run.wall_time=-1
bad "setting 'pseudo.max_iterations' = 0.0 is out of range" $fw case.cgns \
  --set pseudo.max_iterations=0
bad "'output.prefix' is empty" $fw case.cgns --set output.prefix=
bad "'output.prefix' = \"a/b\" holds a '/'" $fw case.cgns --set output.prefix=a/b
bad "'bc.sliding_family' = \"nolid\" names no wall family of case.cgns (wall families: lid, wall)" \
  $fw case.cgns --set bc.sliding_family=nolid
bad "a moving or flexible wing needs 'time.mode' = \"unsteady\"" $fw case.cgns \
  --set motion.plunge_amplitude=0.1 --set motion.frequency=1
bad "a moving or flexible wing needs 'time.mode' = \"unsteady\"" $fw case.cgns \
  --set structure.model=beam

echo "case files"
bad "input: File does not exist: none.cgns" $fw none.cgns
mkdir adir.cgns
bad "input: File is actually a directory: adir.cgns" $fw adir.cgns
: > empty.cgns
bad "empty.cgns: not a readable CGNS file" $fw empty.cgns
echo "not a cgns file" > text.cgns
bad "text.cgns: not a readable CGNS file" $fw text.cgns
head -c 3000 case.cgns > truncated.cgns
bad "truncated.cgns: not a readable CGNS file" $fw truncated.cgns

echo "outputs"
bad "output.directory 'plain/out': cannot create it (Not a directory)" \
  bash -c "echo x > plain && $fw case.cgns --set output.directory=plain/out"
mkdir vdir.volume.cgns
bad "vdir.volume.cgns: cannot rename vdir.volume.cgns.tmp to it (Is a directory)" \
  $fw case.cgns --set output.prefix=vdir
mkdir hdir.history.csv
bad "hdir.history.csv: cannot write the history file (Is a directory)" \
  $fw case.cgns --set output.prefix=hdir
mkdir cdir.checkpoint_00000001.h5.tmp
bad "cdir.checkpoint_00000001.h5.tmp: cannot create checkpoint file (it is a directory)" \
  $fw case.cgns --set output.prefix=cdir
long=$(printf 'p%.0s' $(seq 300))
bad "(File name too long)" $fw case.cgns --set output.prefix=$long
if [ "$(id -u)" -ne 0 ]; then
  mkdir ro && chmod 500 ro
  bad "(Permission denied)" $fw case.cgns --set output.directory=ro
  n=$((n - 1))  # not counted: root passes permissions, so the count stays the same everywhere
fi

echo "checkpoints"
$fw case.cgns "${unsteady[@]}" --set time.steps=2 --set output.prefix=u > u.log
$fw case.cgns --set pseudo.max_iterations=3 --set output.prefix=s > s.log
bad "--restart: File does not exist: none.h5" $fw case.cgns --restart none.h5
echo "not hdf5" > text.h5
bad "text.h5: not an HDF5 file" $fw case.cgns --restart text.h5
head -c 5000 u.checkpoint_00000002.h5 > truncated.h5
bad "truncated.h5: cannot open HDF5 file (truncated?)" $fw case.cgns --restart truncated.h5
bad "u.volume.cgns: not a flapwing checkpoint" $fw case.cgns --restart u.volume.cgns
bad "the run would do nothing: it starts at step 2 and ends at step 2" \
  $fw case.cgns "${unsteady[@]}" --set time.steps=2 --restart u.checkpoint_00000002.h5
bad "the checkpoint is of a steady run (step 1), this run is unsteady ('time.mode')" \
  $fw case.cgns "${unsteady[@]}" --set time.steps=5 --restart s.checkpoint_00000001.h5
bad "the checkpoint is of an unsteady run (step 2), this run is steady ('time.mode')" \
  $fw case.cgns --restart u.checkpoint_00000002.h5
"$case_tool" "$src/examples/channel/case.toml" -o channel.cgns > /dev/null
bad "u.checkpoint_00000002.h5: zone 'blk1' holds 256 cells of 'q' in the checkpoint, 512 in the case" \
  $fw channel.cgns "${unsteady[@]}" --set time.steps=5 --restart u.checkpoint_00000002.h5
# Flip one byte inside the data of a dataset (the middle of the largest run of non-zero bytes
# after the metadata): its Fletcher32 checksum no longer matches.
cp u.checkpoint_00000002.h5 damaged.h5
python3 - damaged.h5 <<'PY'
import sys
data = bytearray(open(sys.argv[1], "rb").read())
pos = len(data) * 3 // 5
data[pos] ^= 0x10
open(sys.argv[1], "wb").write(data)
PY
bad "do not match their Fletcher32 checksum (the file is damaged)" \
  $fw case.cgns "${unsteady[@]}" --set time.steps=5 --restart damaged.h5
bad "damaged.h5" "$ckpt_tool" info damaged.h5
bad "text.h5: not an HDF5 file" "$ckpt_tool" info text.h5
bad "case.cgns: not a flapwing checkpoint" "$ckpt_tool" info case.cgns

echo "tools"
bad "none.toml: cannot open the case description" "$case_tool" none.toml -o x.cgns
cp "$toml" self.toml
bad "self.toml: is the case description itself; choose another -o" "$case_tool" self.toml \
  -o self.toml
cmp self.toml "$toml" || fail "flapwing-case changed its own description"
bad "nodir/x.cgns: cannot create CGNS file (No such file or directory)" "$case_tool" "$toml" \
  -o nodir/x.cgns
printf '[grid\ngenerator = "box"\n' > syntax.toml
bad "syntax.toml:1: invalid TOML" "$case_tool" syntax.toml -o x.cgns
printf '[grid]\ngenerator = "boxy"\n' > generator.toml
bad "generator.toml: [grid] generator = \"boxy\" is not known (box or file)" "$case_tool" \
  generator.toml -o x.cgns
sed 's/cells = \[32, 32, 1\]/cells = [0, 32, 1]/' "$toml" > cells.toml
bad "cells.toml: [grid] cells must be positive" "$case_tool" cells.toml -o x.cgns
sed 's/imin = "wall"/imin = "walll"/' "$toml" > kind.toml
bad "kind.toml: [grid] bc.imin = \"walll\" is not a BC kind" "$case_tool" kind.toml -o x.cgns
sed 's/blocks = \[2, 2, 1\]/blocks = [64, 2, 1]/' "$toml" > blocks.toml
bad "32 cells in direction i do not divide into 64 blocks" "$case_tool" blocks.toml -o x.cgns
sed 's/mach = 0.05/mach = "fast"/' "$toml" > mach.toml
bad "mach.toml: setting 'flow.mach' must be a number, got \"fast\"" "$case_tool" mach.toml \
  -o x.cgns
bad "wing grid level 'bogus' is not known (coarse, medium, paper, fine)" \
  "$build/tools/flapwing-wing-grid" --level bogus -o w.cgns
[ "$n" -ge 40 ] || fail "only $n inputs in the catalogue"
echo "fault_catalogue: $n bad inputs, each refused with its message"
