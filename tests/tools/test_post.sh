#!/usr/bin/env bash
# tools/flapwing-post end to end (CTest label `post`): runs the flexible Heathcote wing on the
# coarse grid for half a period in 4 steps of T/8 (few pseudo- and sub-iterations: a coarse
# flow, but with a leading-edge vortex, a plunging and bending wing), with the example's
# output.fields and output.phases, renders every picture headless and checks
#   - the volume series offers the derived fields, the beam opens as one series with its arrays;
#   - the phase outputs were written at steps 2 and 4 (t/T 0.25 and 0.5);
#   - every PNG is not blank (at least 5 % of its pixels differ from the background, at least
#     20 colours);
#   - the fields are physical: the spanwise vorticity on each plane spans more than 10 1/s, C_p
#     takes negative and positive values on the plane, on the curve and on the wall, the C_p
#     curve has upper and lower surface points, the Q iso-surface is not empty;
#   - the ParaView state file names the run's files.
# Exits 77 (CTest: skipped) with a message when pvpython or xvfb-run is absent (optional
# packages, tools/packages-post.txt).
#   bash tests/tools/test_post.sh BUILD_DIR SOURCE_DIR
set -uo pipefail
build=$1 src=$2
for tool in pvpython xvfb-run; do
  if ! command -v $tool > /dev/null; then
    echo "SKIPPED: $tool not found (optional post-processing packages: bash tools/install-post-deps.sh)"
    exit 77
  fi
done
work=$(mktemp -d "${TMPDIR:-/tmp}/flapwing-post.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fails=0
check() {  # check DESCRIPTION COMMAND...
  local what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fails=$((fails + 1)); fi
}
ex="$src/examples/heathcote-flexible/settings.toml"
"$build/tools/flapwing-wing-grid" --level coarse --settings "$ex" -o wing.cgns > grid.log ||
  { cat grid.log; echo "FAILED: grid"; exit 1; }
# T = 0.575383 s: 4 steps of T/8 are half a period.
mpirun -np 2 --oversubscribe "$build/coupling/flapwing" wing.cgns --set output.prefix=run \
  --set time.dt=0.0719229 --set time.steps=4 --set pseudo.max_iterations=15 \
  --set coupling.max_subiterations=3 --set output.volume_interval=0 \
  --set output.surface_interval=0 --set output.checkpoint_interval=0 > run.log 2>&1 ||
  { cat run.log; echo "FAILED: run"; exit 1; }
check "phase outputs logged" grep -q "phase outputs (output.phases): t/T 0.2500: step 2, t/T 0.5000: step 4" run.log
check "beam file series" grep -q '"name": "run.beam_00000002.vtk"' run.beam.vtk.series

pvpython "$src/tools/check_paraview.py" run.volume.cgns --steps 3 --moving \
  --arrays VorticitySpan,Vorticity,QCriterion,CoefPressure > check.log 2>&1
check "volume series with the derived fields (check_paraview)" grep -q "check_paraview: OK" check.log
cat > beam.py <<'PY'
from paraview.simple import OpenDataFile
from paraview import servermanager as sm
r = OpenDataFile("run.beam.vtk.series")
r.UpdatePipelineInformation()
times = list(r.TimestepValues)
r.UpdatePipeline(times[-1])
d = sm.Fetch(r)
arrays = [d.GetPointData().GetArrayName(i) for i in range(d.GetPointData().GetNumberOfArrays())]
tip = d.GetPointData().GetArray("elastic_displacement").GetTuple3(d.GetNumberOfPoints() - 1)
twist = d.GetPointData().GetArray("twist").GetRange()
print("beam", len(times), "times", times, arrays, "tip", tip, "twist", twist)
ok = len(times) == 3 and abs(times[1] - 0.1438458) < 1e-6
ok = ok and all(a in arrays for a in ("displacement", "rotation_vector", "twist",
                                       "elastic_displacement"))
ok = ok and abs(tip[2]) > 1e-4  # the tip bends (about 2 mm at t/T = 0.5)
print("beam series:", "OK" if ok else "FAILED")
PY
pvpython beam.py > beam.log 2>&1
grep "^beam" beam.log
check "beam opens as one series with displacement and twist" grep -q "beam series: OK" beam.log

"$src/tools/flapwing-post" all run --phases 0.25,0.5 -o figs > post.log 2>&1
rc=$?
cat post.log | grep -v '^\s*$' | grep -v "Could not determine array range"
check "flapwing-post all" test $rc -eq 0
"$src/tools/flapwing-post" state run -o figs > state.log 2>&1
check "flapwing-post state" grep -q "run.volume.cgns" figs/run.pvsm
check "state file has the beam series" grep -q "run.beam.vtk.series" figs/run.pvsm

/usr/bin/python3 - figs <<'PY'
import json, os, sys
import matplotlib.image as mpimg
import numpy as np
d = sys.argv[1]
info = json.load(open(os.path.join(d, "flapwing-post.json")))
ranges = info["ranges"]
fails = 0
def check(what, ok):
    global fails
    print(("ok   " if ok else "FAIL ") + what)
    fails += 0 if ok else 1
pngs = [f for f in info["files"] if f.endswith(".png")]
expect = ["vorticity_s30_t0.25.png", "vorticity_s70_t0.25.png", "vorticity_s30_t0.50.png",
          "vorticity_s70_t0.50.png", "vorticity.png", "cp_s70_t0.50.png",
          "cp_curve_s70_t0.50.png", "q_t0.50.png", "surface_t0.50.png"]
check("every picture written", sorted(map(os.path.basename, pngs)) == sorted(expect))
check("the state file is indexed", any(f.endswith("run.pvsm") for f in info["files"]))
for p in pngs:
    img = mpimg.imread(p)[..., :3]
    flat = img.reshape(-1, 3)
    background = flat[0]
    differ = np.mean(np.any(np.abs(flat - background) > 0.02, axis=1))
    colours = len(np.unique((flat * 255).astype(np.uint8), axis=0))
    check(f"{os.path.basename(p)} not blank ({100 * differ:.0f} % non-background, {colours} colours)",
          differ > 0.05 and colours >= 20)
for name, r in ranges.items():
    lo, hi = r["range"]
    if name.startswith("vorticity_"):
        check(f"{name}: spanwise vorticity {lo:.1f} .. {hi:.1f} 1/s spans > 10 1/s", hi - lo > 10.0)
    if name.startswith("cp") or name.startswith("surface"):
        check(f"{name}: C_p {lo:.2f} .. {hi:.2f} negative and positive", lo < 0.0 < hi)
check("C_p curve has upper and lower points",
      ranges["cp_curve_s70_t0.50.png"]["upper"] > 5 and ranges["cp_curve_s70_t0.50.png"]["lower"] > 5)
check(f"Q iso-surface has {ranges['q_t0.50.png']['cells']} faces", ranges["q_t0.50.png"]["cells"] > 100)
check("surface picture shows the beam", ranges["surface_t0.50.png"]["beam"])
sys.exit(1 if fails else 0)
PY
check "pictures and ranges" test $? -eq 0
if [ $fails -ne 0 ]; then
  echo "post: $fails failures"
  exit 1
fi
echo "post: OK"
