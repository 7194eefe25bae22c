#!/usr/bin/env bash
# Runs an example case shortened (every example is also a test): builds its case file with
# flapwing-case (examples with a case.toml) or flapwing-wing-grid on the coarse wing grid
# (examples with a settings.toml), runs it on 2 ranks with the given overrides, and checks the run finished with
# a history and outputs that pass cgnscheck.
# Arguments: <build dir> <source dir> <example> [--set key=value ...]
set -euo pipefail
build=$1 src=$2 example=$3
shift 3
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-example.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ -f "$src/examples/$example/settings.toml" ]; then
  "$build/tools/flapwing-wing-grid" --level coarse --settings "$src/examples/$example/settings.toml" \
    -o case.cgns > grid.log || { cat grid.log; echo "FAILED: grid"; exit 1; }
else
  "$build/tools/flapwing-case" "$src/examples/$example/case.toml" -o case.cgns
fi
mpirun -np 2 --oversubscribe "$build/coupling/flapwing" case.cgns --set output.prefix=run "$@" |
  tee run.log
grep -q "done in" run.log || { echo "FAILED: run did not finish"; exit 1; }
[ "$(wc -l < run.history.csv)" -ge 2 ] || { echo "FAILED: no history rows"; exit 1; }
for f in run.volume.cgns run.surface.cgns; do
  cgnscheck "$f" > check.log 2>&1 || { cat check.log; echo "FAILED: cgnscheck $f"; exit 1; }
done
if grep -q '^model = "beam"' "$src/examples/$example/settings.toml" 2>/dev/null; then
  ls run.beam_*.vtk > /dev/null 2>&1 || { echo "FAILED: no beam line output"; exit 1; }
  grep -q "^POINTS 11 " run.beam_00000000.vtk || { echo "FAILED: beam VTK has no 11 points"; exit 1; }
  grep -q '"name": "run.beam_00000000.vtk"' run.beam.vtk.series ||
    { echo "FAILED: no beam file series"; exit 1; }
fi
echo "example $example: OK"
