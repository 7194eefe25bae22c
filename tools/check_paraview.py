#!/usr/bin/env pvpython
"""Opens a flapwing CGNS output in ParaView (pvpython, Debian package python3-paraview) the way a
user would, and checks what a user needs to see: every time step, the cell arrays, the boundary
patches through their families, and (for moving grids) coordinates that change between steps.

    pvpython tools/check_paraview.py run.volume.cgns [--steps N] [--moving] [--families a,b]

Exit code 0 when every check passes.
"""
import argparse
import sys

from paraview import servermanager as sm
from paraview.simple import CGNSSeriesReader, UpdatePipeline


def leaves(block, path=""):
    """(path, dataset) for every leaf of a multiblock dataset."""
    if block is None:
        return
    if block.IsA("vtkMultiBlockDataSet"):
        for i in range(block.GetNumberOfBlocks()):
            name = block.GetMetaData(i).Get(block.NAME()) if block.HasMetaData(i) else str(i)
            yield from leaves(block.GetBlock(i), path + "/" + name)
    else:
        yield path, block


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("file")
    ap.add_argument("--steps", type=int, default=None, help="expected number of time steps")
    ap.add_argument("--moving", action="store_true", help="grid must move between steps")
    ap.add_argument("--families", default="", help="comma-separated families that must load")
    ap.add_argument("--arrays", default="", help="comma-separated cell arrays that must load")
    a = ap.parse_args()
    failures = []

    r = CGNSSeriesReader(FileNames=[a.file])
    r.UpdatePipelineInformation()
    families = list(r.GetProperty("FamilyInfo")[::2])
    arrays = list(r.GetProperty("CellArrayInfo")[::2])
    times = list(r.TimestepValues) if r.TimestepValues else [0.0]
    if not isinstance(times, list):
        times = [times]
    print(f"{a.file}: {len(times)} time steps, families {families}, cell arrays {arrays}")
    if a.steps is not None and len(times) != a.steps:
        failures.append(f"expected {a.steps} time steps, ParaView sees {len(times)}")
    for f in filter(None, a.families.split(",")):
        if f not in families:
            failures.append(f"family {f} not offered by the reader")
    for f in filter(None, a.arrays.split(",")):
        if f not in arrays:
            failures.append(f"cell array {f} not offered by the reader")

    r.LoadPatches = 1
    r.Families = families
    r.CellArrayStatus = arrays
    first_x = None
    for n, t in enumerate(times):
        UpdatePipeline(time=t, proxy=r)
        data = sm.Fetch(r)
        blocks = list(leaves(data))
        patches = [p for p, _ in blocks if "/Patches/" in p]
        internal = [(p, d) for p, d in blocks if p.endswith("/Internal") or "/Patches/" not in p]
        if not internal:
            failures.append(f"step {n}: no volume blocks")
            continue
        if a.families and not patches:
            failures.append(f"step {n}: no boundary patches loaded")
        d = internal[0][1]
        for name in arrays:
            if d.GetCellData().GetArray(name) is None:
                failures.append(f"step {n}: cell array {name} missing in {internal[0][0]}")
        pts = d.GetPoints()
        x = [pts.GetPoint(i) for i in range(0, pts.GetNumberOfPoints(), max(1, pts.GetNumberOfPoints() // 50))]
        if first_x is None:
            first_x = x
        elif a.moving and n == len(times) - 1 and x == first_x:
            failures.append("grid coordinates do not change between time steps")
        print(f"  step {n}: t = {t:g}, {len(internal)} volume blocks, {len(patches)} patches")
    for f in failures:
        print("FAILED:", f)
    print("check_paraview:", "OK" if not failures else f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
