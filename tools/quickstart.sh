#!/usr/bin/env bash
# Fresh machine to first result: installs what is missing, builds, and runs the default case
# end to end on 2 MPI ranks: the Heathcote et al. (2008) flexible wing at k = 1.82, one period
# on the coarse grid (examples/heathcote-flexible). Outputs go to ./run-default/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$root/run-default"
cd "$root/run-default"
case_dir="$root/examples/heathcote-flexible"
"$root/build/tools/flapwing-wing-grid" --level coarse --settings "$case_dir/settings.toml" \
  -o heathcote-flexible.cgns
mpirun -np 2 --oversubscribe "$root/build/coupling/flapwing" heathcote-flexible.cgns
"$root/tools/plot-history" heathcote-flexible.history.csv -o heathcote-flexible
