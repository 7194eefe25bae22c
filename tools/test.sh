#!/usr/bin/env bash
# Builds flapwing and runs the whole test suite (unit, verification, regression, mpi).
# MPI tests hold a CTest resource lock, so they run one at a time.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir "$root/build" --output-on-failure -j "$(nproc)" -LE bench "$@"
