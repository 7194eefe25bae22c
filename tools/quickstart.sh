#!/usr/bin/env bash
# Fresh machine to first result: installs what is missing, builds, and runs the default case
# end to end on 2 MPI ranks. Outputs go to ./run-default/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$root/run-default"
cd "$root/run-default"
case_dir="$root/examples/cavity"
"$root/build/tools/flapwing-case" "$case_dir/case.toml" -o cavity.cgns
mpirun -np 2 --oversubscribe "$root/build/coupling/flapwing" cavity.cgns
