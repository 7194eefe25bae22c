#!/usr/bin/env bash
# Fresh machine to first result: installs what is missing, builds, and runs the default case
# end to end on 2 MPI ranks: the Heathcote et al. (2008) flexible wing at k = 1.82, one period
# on the coarse grid (examples/heathcote-flexible). Outputs go to ./run-default/; the ParaView
# pictures (tools/flapwing-post) to ./run-default/figures/ when the optional packages of
# tools/packages-post.txt are installed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install-deps.sh"
"$root/tools/build.sh"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$root/run-default"
cd "$root/run-default"
case_dir="$root/examples/heathcote-flexible"
# FLAPWING_WING_TOPOLOGY=co: the C-O grid (the true section up to a flat tip face,
# mesh/wing_co_grid.hpp) at the highest pseudo-time CFL it converges at (6).
topology=${FLAPWING_WING_TOPOLOGY:-ch}
grid_options=(--topology "$topology")
if [ "$topology" = co ]; then grid_options+=(--set numerics.cfl=6); fi
"$root/build/tools/flapwing-wing-grid" --level coarse "${grid_options[@]}" \
  --settings "$case_dir/settings.toml" -o heathcote-flexible.cgns
mpirun -np 2 --oversubscribe "$root/build/coupling/flapwing" heathcote-flexible.cgns
"$root/tools/plot-history" heathcote-flexible.history.csv -o heathcote-flexible
echo
echo "quickstart: history plots: $root/run-default/heathcote-flexible.{CT,CL,tip}.png"
if command -v pvpython > /dev/null && command -v xvfb-run > /dev/null; then
  "$root/tools/flapwing-post" all heathcote-flexible -o figures
  "$root/tools/flapwing-post" state heathcote-flexible -o figures
  echo "quickstart: ParaView pictures (spanwise vorticity at 30 and 70 % span, C_p, Q-criterion," \
       "surface C_p and the beam): $root/run-default/figures/"
  echo "quickstart: the run in ParaView: paraview --state=$root/run-default/figures/heathcote-flexible.pvsm"
else
  echo "quickstart: no ParaView pictures (pvpython or xvfb-run missing): install them with" \
       "bash tools/install-post-deps.sh, then run tools/flapwing-post all run-default/heathcote-flexible"
fi
