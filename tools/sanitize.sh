#!/usr/bin/env bash
# Builds flapwing with AddressSanitizer and UndefinedBehaviorSanitizer in ./build-sanitize and
# runs the unit and mpi tests there (any report fails the test: UBSan does not recover). Leak
# checking is off: Open MPI keeps its allocations to the end of the process by design.
# Extra arguments go to ctest; TARGETS="a b" builds only those targets (with -R to match).
#   bash tools/sanitize.sh [ctest arguments]
#   TARGETS="mesh_agree io_checkpoint" bash tools/sanitize.sh -R "mesh_agree|io_checkpoint"
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$root/build-sanitize
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} \
  > "$root/build-sanitize.log" 2>&1 || { cat "$root/build-sanitize.log"; exit 1; }
start=$(date +%s)
if [ -n "${TARGETS:-}" ]; then
  cmake --build "$dir" -j "$(nproc)" --target $TARGETS
else
  cmake --build "$dir" -j "$(nproc)"
fi
echo "sanitize: built in $(($(date +%s) - start)) s"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
start=$(date +%s)
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" -L "unit|mpi" -LE "bench|regression|fault" "$@"
echo "sanitize: unit and mpi tests clean in $(($(date +%s) - start)) s "
