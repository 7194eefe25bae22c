#!/usr/bin/env bash
# Builds flapwing with AddressSanitizer and UndefinedBehaviorSanitizer in ./build-sanitize and
# runs there the unit, verification and MPI tests (not the bench, regression, fault and post
# ones, slow under the sanitizers) and, end to end, the program's restart test and the
# checkpoint partition tests. Any report fails its test: UBSan does not recover, ASan aborts.
# Only the targets these tests run are built. Leak checking is off: Open MPI keeps allocations
# to the end of the process by design (and reports none of ours with it on: tools/README.md).
#   bash tools/sanitize.sh                   # everything above
#   bash tools/sanitize.sh -R "io_|mesh_"    # only these tests (ctest selection arguments)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$root/build-sanitize
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
start=$(date +%s)
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} \
  > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
if [ $# -gt 0 ]; then
  selections=("$*")
else
  selections=('-L unit|verification|mpi -LE bench|regression|fault|post'
              '-R program_restart|coupling_checkpoint_partition')
fi
# The executables of the selected tests (from CTest's list), plus the programs the scripts run.
targets=$(for s in "${selections[@]}"; do
            # shellcheck disable=SC2086  # a selection is split into ctest's arguments
            ctest --test-dir "$dir" --show-only=json-v1 $s
          done |
  python3 -c '
import json, os, re, sys
dec, text, names = json.JSONDecoder(), sys.stdin.read(), set()
pos = 0
while pos < len(text):
    while pos < len(text) and text[pos].isspace(): pos += 1
    if pos == len(text): break
    doc, pos = dec.raw_decode(text, pos)
    for t in doc["tests"]:
        if "command" not in t:  # not built yet: a Catch2 test is named as its target
            names.add(re.sub("_np[0-9]+$", "", t["name"]))
        for c in t.get("command", []):
            if c.startswith(sys.argv[1] + "/"): names.add(os.path.basename(c))
print(" ".join(sorted(names)))' "$dir")
targets="$targets flapwing flapwing-case flapwing-checkpoint"
cmake --build "$dir" -j "$(nproc)" --target $targets
echo "sanitize: configured and built in $(($(date +%s) - start)) s"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# abort_on_error: a report ends the process with a signal, so the test fails even where the
# caller ignores exit codes; Open MPI's own allocations are left to the end of the process.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
start=$(date +%s)
rc=0
for s in "${selections[@]}"; do
  # shellcheck disable=SC2086
  ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" $s || rc=1
done
echo "sanitize: tests $([ $rc -eq 0 ] && echo clean || echo FAILED) in $(($(date +%s) - start)) s"
exit $rc
