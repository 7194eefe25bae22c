"""ParaView pictures of a flapwing run (pvpython; tools/flapwing-post runs it headless).

    tools/flapwing-post all RUN [-o DIR] [--spans 0.3,0.7] [--phases 0.25,0.5,0.75,1.0]
    tools/flapwing-post vorticity|cp|q|surface RUN [options]
    tools/flapwing-post state RUN [-o DIR]       (a ParaView state file for interactive use)

RUN is a run's output prefix (output.directory/output.prefix), e.g. run-default/heathcote-flexible:
the script reads RUN.volume.cgns (with output.fields = vorticity, q_criterion,
pressure_coefficient), RUN.surface.cgns, RUN.history.csv (the motion period and the step of each
output) and RUN.beam.vtk.series (flexible wings). Pictures go to DIR (default: RUN's folder,
subfolder "figures"):

    vorticity_s30_t0.25.png ...  spanwise vorticity on the planes at the span fractions (Cho et al.
                                 2016, Fig. 19), and vorticity.png, all of them in one sheet
    cp_s70_t0.50.png             C_p contours on the plane (Fig. 20)
    cp_curve_s70_t0.50.png/.csv  C_p(x/c) of the upper and lower surface on that plane
    q_t0.50.png                  Q-criterion iso-surface coloured by spanwise vorticity
    surface_t0.50.png            surface C_p on the (deformed) wing with the beam line

Phases are t/T of the motion period, in the last period of the series (--period last) or in
period N (0-based); when no output falls on a phase, the nearest output is used and the log says
which step and t/T it is. Colour maps and ranges are fixed by options (not by the data), so
pictures of different runs compare side by side. Exit code 0 when every picture was written.
"""
import argparse
import csv
import json
import math
import os
import sys

from paraview import servermanager as sm
from paraview import simple as pv

VORTICITY_MAP = "Cool to Warm"
CP_MAP = "Jet"
IMAGE = [1600, 1000]


class RunError(Exception):
    pass


RANGES = {}  # picture -> [min, max] of the field it shows (written to flapwing-post.json)


def record_range(path, source, array, time, association="POINTS"):
    source.UpdatePipeline(time)
    data = source.PointData if association == "POINTS" else source.CellData
    r = list(data[array].GetRange()) if array in data.keys() else [0.0, 0.0]
    RANGES[os.path.basename(path)] = {"array": array, "range": r}
    return r


# --------------------------------------------------------------------------------------------
# The run: files, motion period, steps, wing geometry


class Run:
    def __init__(self, prefix, frequency=None):
        prefix = os.path.abspath(prefix)  # the state file names the files from anywhere
        self.prefix = prefix
        self.volume = prefix + ".volume.cgns"
        self.surface = prefix + ".surface.cgns"
        self.history = prefix + ".history.csv"
        self.beam = prefix + ".beam.vtk.series"
        for f in (self.volume, self.surface):
            if not os.path.exists(f):
                raise RunError(f"{f}: not found (RUN is the output prefix of a run, "
                               "output.directory/output.prefix)")
        self.steps = {}  # time (s) -> step, from the history
        self.period = None
        if os.path.exists(self.history):
            with open(self.history) as h:
                for row in csv.DictReader(h):
                    t, tt = float(row["time_s"]), float(row["t_over_T"])
                    self.steps[t] = int(row["step"])
                    if self.period is None and t > 0.0 and tt > 0.0:
                        self.period = t / tt
        if frequency:
            self.period = 1.0 / frequency
        if not self.period:
            raise RunError(f"{self.history}: no motion period (a run without motion.frequency, or "
                           "no history): give --frequency HZ")
        self.vol = pv.CGNSSeriesReader(FileNames=[self.volume])
        self.vol.UpdatePipelineInformation()
        self.vol_arrays = list(self.vol.GetProperty("CellArrayInfo")[::2])
        self.vol.CellArrayStatus = self.vol_arrays
        self.times = list(self.vol.TimestepValues or [0.0])
        self.surf = pv.CGNSSeriesReader(FileNames=[self.surface])
        self.surf.UpdatePipelineInformation()
        self.surf.CellArrayStatus = list(self.surf.GetProperty("CellArrayInfo")[::2])
        self.surf_times = list(self.surf.TimestepValues or [0.0])
        self.surf_merged = pv.MergeBlocks(Input=self.surf)
        # The wing at rest (first output): leading edge, chord, root and span.
        self.surf_merged.UpdatePipeline(self.surf_times[0])
        b = sm.Fetch(self.surf_merged).GetBounds()
        self.x_le, self.chord = b[0], b[1] - b[0]
        self.y_root, self.span = b[2], b[3] - b[2]
        self.surf_points = pv.CellDatatoPointData(Input=self.surf_merged)
        self.merged = pv.MergeBlocks(Input=self.vol)
        self.points = pv.CellDatatoPointData(Input=self.merged)
        self.points.ProcessAllArrays = 1

    def need(self, *arrays):
        missing = [a for a in arrays if a not in self.vol_arrays]
        if missing:
            raise RunError(f"{self.volume}: no cell array {', '.join(missing)} (run with "
                           "--set output.fields=vorticity,q_criterion,pressure_coefficient)")

    def step_of(self, t):
        for tt, s in self.steps.items():
            if abs(tt - t) <= 1e-9 * max(1.0, abs(t)):
                return s
        return None

    def pick(self, phase, period, times=None):
        """(time, text) of the output nearest phase t/T in the period; says when not exact."""
        times = times or self.times
        T = self.period
        last = times[-1] / T
        p = max(0, math.ceil(last - 1e-6) - 1) if period == "last" else int(period)
        target = (p + phase) * T
        t = min(times, key=lambda x: abs(x - target))
        step = self.step_of(t)
        where = f"step {step}, " if step is not None else ""
        text = f"t/T = {t / T:.3f} ({where}t = {t:.4g} s)"
        if abs(t - target) > 1e-6 * T:
            print(f"  phase t/T {p + phase:.3f}: no output at that phase, the nearest is {text}")
        else:
            print(f"  phase t/T {p + phase:.3f}: {text}")
        return t, text

    def span_y(self, fraction):
        return self.y_root + fraction * self.span


# --------------------------------------------------------------------------------------------
# Rendering helpers


def new_view(size=IMAGE):
    v = pv.CreateView("RenderView")
    v.ViewSize = size
    v.Background = [1.0, 1.0, 1.0]
    try:
        v.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    v.OrientationAxesVisibility = 0
    return v


def colour(display, view, array, association, preset, lo, hi, title):
    pv.ColorBy(display, (association, array))
    lut = pv.GetColorTransferFunction(array)
    lut.ApplyPreset(preset, True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(lo, hi)
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = bar.LabelFontSize = 20
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal"
    bar.Position = [0.3, 0.04]
    bar.ScalarBarLength = 0.4
    bar.RangeLabelFormat = "%-#6.3g"
    return lut


def caption(view, text):
    t = pv.Text(Text=text)
    d = pv.Show(t, view)
    d.Color = [0.0, 0.0, 0.0]
    d.FontSize = 22
    d.WindowLocation = "Upper Center"
    return t


def save(view, path, time):
    view.ViewTime = time
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=list(view.ViewSize))
    print(f"  wrote {path}")
    return path


def section_view(run, view, y):
    """Camera on the plane y looking along +y (flow left to right, z up), the wing's mean
    position in the middle; the same for every phase."""
    c = run.chord
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [run.x_le + 0.9 * c, y, 0.0]
    view.CameraPosition = [run.x_le + 0.9 * c, y - 10.0 * c, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelScale = 0.75 * c


def wing_outline(run, view, y):
    """The wing's section on the plane y, as a black line."""
    s = pv.Slice(Input=run.surf_merged)
    s.SliceType = "Plane"
    s.SliceType.Origin = [0.0, y, 0.0]
    s.SliceType.Normal = [0.0, 1.0, 0.0]
    d = pv.Show(s, view)
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = [0.0, 0.0, 0.0]
    d.LineWidth = 3.0
    return s


def plane(run, y, source=None):
    s = pv.Slice(Input=source or run.points)
    s.SliceType = "Plane"
    s.SliceType.Origin = [0.0, y, 0.0]
    s.SliceType.Normal = [0.0, 1.0, 0.0]
    return s


# --------------------------------------------------------------------------------------------
# Pictures


def section_picture(run, y, t, array, preset, lo, hi, title, text, path):
    """The picture of a point array on the plane at span y at time t, with the wing's outline and
    a caption, saved to path (its range recorded); returns what save() returns."""
    v = new_view()
    s = plane(run, y)
    d = pv.Show(s, v)
    colour(d, v, array, "POINTS", preset, lo, hi, title)
    wing_outline(run, v, y)
    caption(v, text)
    section_view(run, v, y)
    record_range(path, s, array, t)
    saved = save(v, path, t)
    pv.Delete(v)
    return saved


def vorticity(run, a):
    run.need("VorticitySpan")
    out = []
    sheet = []
    for phase in a.phases:
        t, when = run.pick(phase, a.period)
        row = []
        for f in a.spans:
            y = run.span_y(f)
            path = os.path.join(a.out, f"vorticity_s{100 * f:.0f}_t{phase:.2f}.png")
            out.append(section_picture(
                run, y, t, "VorticitySpan", VORTICITY_MAP, -a.vorticity_range, a.vorticity_range,
                "spanwise vorticity [1/s] (> 0: clockwise in this view)",
                f"spanwise vorticity, {100 * f:.0f} % span, {when}", path))
            row.append(path)
        sheet.append(row)
    out.append(contact_sheet(sheet, os.path.join(a.out, "vorticity.png"),
                             [f"{100 * f:.0f} % span" for f in a.spans],
                             [f"t/T = {p:.2f}" for p in a.phases]))
    return out


def contact_sheet(rows, path, col_titles, row_titles):
    """All pictures in one sheet (rows: phases, columns: span fractions), as Fig. 19."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.image as mpimg
    nr, nc = len(rows), len(rows[0])
    fig, axes = plt.subplots(nr, nc, figsize=(6 * nc, 3.75 * nr), squeeze=False)
    for i, row in enumerate(rows):
        for j, png in enumerate(row):
            axes[i][j].imshow(mpimg.imread(png))
            axes[i][j].set_xticks([])
            axes[i][j].set_yticks([])
            if i == 0:
                axes[i][j].set_title(col_titles[j])
            if j == 0:
                axes[i][j].set_ylabel(row_titles[i])
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"  wrote {path}")
    return path


def cp(run, a):
    run.need("CoefPressure")
    out = []
    f, phase = a.cp_span, a.cp_phase
    y = run.span_y(f)
    t, when = run.pick(phase, a.period)
    path = os.path.join(a.out, f"cp_s{100 * f:.0f}_t{phase:.2f}.png")
    out.append(section_picture(run, y, t, "CoefPressure", CP_MAP, a.cp_range[0], a.cp_range[1],
                               "C_p", f"pressure coefficient, {100 * f:.0f} % span, {when}", path))
    ts, _ = run.pick(phase, a.period, run.surf_times)
    out += cp_curve(run, y, ts, when, os.path.join(a.out, f"cp_curve_s{100 * f:.0f}_t{phase:.2f}"),
                    f, a.cp_range)
    return out


def section_cp(run, y, t):
    """(x/c, C_p, upper) of the wall faces cut by the plane y at time t."""
    s = pv.Slice(Input=run.surf_merged)
    s.SliceType = "Plane"
    s.SliceType.Origin = [0.0, y, 0.0]
    s.SliceType.Normal = [0.0, 1.0, 0.0]
    s.UpdatePipeline(t)
    d = sm.Fetch(s)
    pv.Delete(s)
    arr = d.GetCellData().GetArray("CoefPressure")
    if arr is None or d.GetNumberOfCells() == 0:
        raise RunError(f"{run.surface}: no wall faces with CoefPressure on the plane y = {y:g}")
    pts = [d.GetPoint(i) for i in range(d.GetNumberOfPoints())]
    le = min(pts, key=lambda p: p[0])
    te = max(pts, key=lambda p: p[0])
    ex, ez = te[0] - le[0], te[2] - le[2]
    c = math.hypot(ex, ez)
    ex, ez = ex / c, ez / c
    rows = []
    for k in range(d.GetNumberOfCells()):
        ids = d.GetCell(k).GetPointIds()
        n = ids.GetNumberOfIds()
        mx = sum(pts[ids.GetId(i)][0] for i in range(n)) / n
        mz = sum(pts[ids.GetId(i)][2] for i in range(n)) / n
        dx, dz = mx - le[0], mz - le[2]
        xc = (dx * ex + dz * ez) / c
        upper = (-ez * dx + ex * dz) > 0.0  # left of the chord line LE -> TE, z up
        rows.append((xc, arr.GetValue(k), upper))
    rows.sort()
    return rows


def cp_curve(run, y, t, when, base, f, cp_range):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = section_cp(run, y, t)
    RANGES[os.path.basename(base) + ".png"] = {
        "array": "CoefPressure", "range": [min(r[1] for r in rows), max(r[1] for r in rows)],
        "upper": sum(1 for r in rows if r[2]), "lower": sum(1 for r in rows if not r[2])}
    with open(base + ".csv", "w") as o:
        o.write("x_over_c,Cp,surface\n")
        for xc, c, up in rows:
            o.write(f"{xc:.6f},{c:.6f},{'upper' if up else 'lower'}\n")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for up, style, label in ((True, "b-o", "upper surface"), (False, "r-s", "lower surface")):
        xs = [r[0] for r in rows if r[2] == up]
        cs = [r[1] for r in rows if r[2] == up]
        ax.plot(xs, cs, style, ms=3, label=label)
    ax.set_xlim(0.0, 1.0)
    # C_p < 0 up (the aerodynamic convention); the fixed range, widened where the data exceed it
    lo = min(cp_range[0], min(r[1] for r in rows) - 0.1)
    hi = max(cp_range[1], max(r[1] for r in rows) + 0.1)
    ax.set_ylim(hi, lo)
    ax.set_xlabel("x/c (along the chord line)")
    ax.set_ylabel("C_p")
    ax.set_title(f"{100 * f:.0f} % span, {when}", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(base + ".png", dpi=120)
    plt.close(fig)
    print(f"  wrote {base}.png, {base}.csv")
    return [base + ".png", base + ".csv"]


def oblique_view(run, view):
    """Perspective from above, behind and on the root side of the wing; from the wing's size, so
    the same for every phase and every run of the same wing."""
    c, b = run.chord, run.span
    centre = [run.x_le + 0.5 * c + 0.15 * b, run.y_root + 0.5 * b, 0.0]
    view.CameraParallelProjection = 0
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 0.9 * b, centre[1] - 1.3 * b, centre[2] + 1.0 * b]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0


def wing_surface(run, view, coloured, cp_range=None, opacity=1.0):
    if coloured:
        d = pv.Show(run.surf_points, view)
        colour(d, view, "CoefPressure", "POINTS", CP_MAP, cp_range[0], cp_range[1], "C_p")
    else:
        d = pv.Show(run.surf_merged, view)
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = [0.6, 0.6, 0.6]
    d.Opacity = opacity
    return d


def q_criterion(run, a):
    run.need("QCriterion", "VorticitySpan")
    out = []
    for phase in a.q_phases:
        t, when = run.pick(phase, a.period)
        v = new_view()
        # Near the wing only: the box of one chord around it to two chords behind the tip.
        c, b = run.chord, run.span
        clip = pv.Clip(Input=run.points)
        clip.ClipType = "Box"
        clip.ClipType.Position = [run.x_le - 0.5 * c, run.y_root, -1.5 * c]
        clip.ClipType.Length = [4.5 * c, b + 1.5 * c, 3.0 * c]
        clip.Invert = 1
        iso = pv.Contour(Input=clip)
        iso.ContourBy = ["POINTS", "QCriterion"]
        iso.Isosurfaces = [a.q_level]
        iso.ComputeScalars = 1
        d = pv.Show(iso, v)
        colour(d, v, "VorticitySpan", "POINTS", VORTICITY_MAP, -a.vorticity_range,
               a.vorticity_range, "spanwise vorticity [1/s]")
        wing_surface(run, v, False)
        caption(v, f"Q = {a.q_level:g} 1/s^2 coloured by spanwise vorticity, {when}")
        oblique_view(run, v)
        path = os.path.join(a.out, f"q_t{phase:.2f}.png")
        iso.UpdatePipeline(t)
        RANGES[os.path.basename(path)] = {
            "array": "VorticitySpan", "range": list(iso.PointData["VorticitySpan"].GetRange())
            if "VorticitySpan" in iso.PointData.keys() else [0.0, 0.0],
            "cells": iso.GetDataInformation().GetNumberOfCells()}
        out.append(save(v, path, t))
        pv.Delete(v)
        pv.Delete(iso)
        pv.Delete(clip)
    return out


def outer_face_culling(run):
    """The culling that hides the faces turned away from the camera: 'Cull Backface' when the
    wall faces' winding gives normals out of the wing, 'Cull Frontface' when into it (the
    average of n . (x_face - x_mean) over the faces tells)."""
    n = pv.GenerateSurfaceNormals(Input=pv.ExtractSurface(Input=run.surf_merged))
    n.ComputeCellNormals = 1
    n.Splitting = 0
    n.Consistency = 0  # the faces' own winding, which the renderer sees
    n.UpdatePipeline(run.surf_times[0])
    d = sm.Fetch(n)
    normals = d.GetCellData().GetArray("Normals")
    m = [sum(d.GetPoint(i)[c] for i in range(d.GetNumberOfPoints())) / d.GetNumberOfPoints()
         for c in range(3)]
    outward = 0.0
    for k in range(d.GetNumberOfCells()):
        ids = d.GetCell(k).GetPointIds()
        x = [sum(d.GetPoint(ids.GetId(i))[c] for i in range(ids.GetNumberOfIds())) /
             ids.GetNumberOfIds() for c in range(3)]
        outward += sum(normals.GetComponent(k, c) * (x[c] - m[c]) for c in range(3))
    pv.Delete(n)
    return "Cull Backface" if outward > 0.0 else "Cull Frontface"


def beam_reader(run):
    if not os.path.exists(run.beam):
        return None
    return pv.OpenDataFile(run.beam)


def surface(run, a):
    out = []
    beam = beam_reader(run)
    if beam is None:
        print(f"  {run.beam}: none (a rigid wing): the surface without the beam line")
    for phase in a.q_phases:
        t, when = run.pick(phase, a.period, run.surf_times)
        v = new_view()
        w = wing_surface(run, v, True, a.cp_range)
        if beam is not None:
            # The beam lies inside the wing: the surface translucent, its faces turned away from
            # the camera (the lower surface) culled so that only the upper surface's C_p shows.
            w.Opacity = 0.7
            w.BackfaceRepresentation = outer_face_culling(run)
            tube = pv.Tube(Input=beam)
            tube.Radius = 0.015 * run.chord
            tube.NumberofSides = 24
            d = pv.Show(tube, v)
            d.ColorArrayName = ["POINTS", ""]
            d.AmbientColor = d.DiffuseColor = [0.0, 0.0, 0.0]
        caption(v, f"surface C_p{' and the beam line' if beam else ''}, {when}")
        oblique_view(run, v)
        path = os.path.join(a.out, f"surface_t{phase:.2f}.png")
        record_range(path, run.surf_merged, "CoefPressure", t, "CELLS")
        RANGES[os.path.basename(path)]["beam"] = beam is not None
        out.append(save(v, path, t))
        pv.Delete(v)
    return out


def state(run, a):
    """A ParaView state with the volume (a plane at the first span fraction coloured by the
    spanwise vorticity), the wing surface (C_p) and the beam, for `paraview --state=FILE`."""
    v = new_view()
    y = run.span_y(a.spans[0])
    if "VorticitySpan" in run.vol_arrays:
        s = plane(run, y)
        pv.RenameSource(f"vorticity plane {100 * a.spans[0]:.0f} % span", s)
        d = pv.Show(s, v)
        colour(d, v, "VorticitySpan", "POINTS", VORTICITY_MAP, -a.vorticity_range,
               a.vorticity_range, "spanwise vorticity [1/s]")
    pv.RenameSource("volume", run.vol)
    pv.RenameSource("volume, blocks merged", run.merged)
    pv.RenameSource("volume, point data", run.points)
    pv.RenameSource("surface", run.surf)
    pv.RenameSource("surface, blocks merged", run.surf_merged)
    pv.RenameSource("surface, point data", run.surf_points)
    if "CoefPressure" in run.surf.CellArrayStatus:
        wing_surface(run, v, True, a.cp_range)
    beam = beam_reader(run)
    if beam is not None:
        pv.RenameSource("beam", beam)
        d = pv.Show(beam, v)
        d.LineWidth = 4.0
        pv.ColorBy(d, ("POINTS", "twist"))
    oblique_view(run, v)
    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    path = os.path.join(a.out, os.path.basename(run.prefix) + ".pvsm")
    pv.Render(v)
    pv.SaveState(path)
    pv.Delete(v)  # before the interpreter's exit, which otherwise tears the GL context down late
    print(f"  wrote {path} (open it with: paraview --state={path})")
    return [path]


# --------------------------------------------------------------------------------------------


def floats(text):
    try:
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{text}' is not a comma-separated list of numbers")


def main(argv):
    pv._DisableFirstRenderCameraReset()  # the cameras below are set from the wing, not reset
    ap = argparse.ArgumentParser(prog="flapwing-post", description=__doc__.split("\n")[0])
    ap.add_argument("command", choices=["all", "vorticity", "cp", "q", "surface", "state"])
    ap.add_argument("run", help="output prefix of the run (output.directory/output.prefix)")
    ap.add_argument("-o", "--out", help="folder of the pictures (default: RUN's folder/figures)")
    ap.add_argument("--spans", type=floats, default=[0.3, 0.7], help="span fractions (0.3,0.7)")
    ap.add_argument("--phases", type=floats, default=[0.25, 0.5, 0.75, 1.0],
                    help="t/T of the vorticity planes (0.25,0.5,0.75,1.0)")
    ap.add_argument("--period", default="last", help="'last' (default) or a period number N >= 0")
    ap.add_argument("--cp-span", type=float, default=0.7, help="span fraction of the C_p plane")
    ap.add_argument("--cp-phase", type=float, default=0.5, help="t/T of the C_p pictures")
    ap.add_argument("--q-phases", type=floats, default=[0.5],
                    help="t/T of the Q-criterion and surface pictures (0.5)")
    ap.add_argument("--vorticity-range", type=float, default=60.0,
                    help="colour range +-W of the spanwise vorticity, 1/s (60)")
    ap.add_argument("--cp-range", type=floats, default=[-4.0, 2.0], help="C_p range (-4,2)")
    ap.add_argument("--q-level", type=float, default=400.0, help="Q iso-value, 1/s^2 (400)")
    ap.add_argument("--frequency", type=float, help="motion frequency, Hz (default: the history)")
    a = ap.parse_args(argv)
    if a.period != "last" and not a.period.isdigit():
        ap.error(f"--period {a.period}: 'last' or a period number")
    if len(a.cp_range) != 2 or a.cp_range[0] >= a.cp_range[1]:
        ap.error("--cp-range: two numbers, low,high")
    for f in a.spans + [a.cp_span]:
        if not 0.0 <= f <= 1.0:
            ap.error(f"span fraction {f} is not in [0, 1]")
    a.out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.run)), "figures")
    os.makedirs(a.out, exist_ok=True)
    try:
        run = Run(a.run, a.frequency)
        print(f"flapwing-post {a.command}: {a.run}, {len(run.times)} volume outputs, period "
              f"{run.period:.6g} s, chord {run.chord:.4g} m, span {run.span:.4g} m")
        jobs = {"vorticity": [vorticity], "cp": [cp], "q": [q_criterion], "surface": [surface],
                "state": [state], "all": [vorticity, cp, q_criterion, surface]}[a.command]
        written = []
        for job in jobs:
            written += job(run, a)
        # The index of every picture in the folder (earlier commands' entries are kept).
        index = os.path.join(a.out, "flapwing-post.json")
        old = {}
        if os.path.exists(index):
            with open(index) as i:
                old = json.load(i)
            if old.get("run") != run.prefix:
                old = {}
        files = [f for f in old.get("files", []) if f not in written] + written
        ranges = dict(old.get("ranges", {}), **RANGES)
        with open(index, "w") as o:
            json.dump({"run": run.prefix, "files": files, "ranges": ranges}, o, indent=1)
    except RunError as e:
        print(f"flapwing-post: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
