"""Render the IsoTet benchmark figures with ParaView, headless.

Usage:

    pvbatch --force-offscreen-rendering testing/bench/render_figures.py \\
        histogram OUT.png LABEL1=MESH1.vtu LABEL2=MESH2.vtu [...]
    pvbatch --force-offscreen-rendering testing/bench/render_figures.py \\
        cutaway OUT.png MESH.vtu [--normal X,Y,Z|auto]
    pvbatch --force-offscreen-rendering testing/bench/render_figures.py \\
        scaling OUT.png SCALING.csv

histogram  One chart with a histogram per mesh of the cell array
           MinDihedralAngle (degrees), 2-degree bins over the fixed range
           0..90 so that different meshes are directly comparable; the y axis
           is the number of tets. A dashed line marks 15 degrees.
cutaway    Crinkle clip of the tet mesh by a plane through its bounding-box
           centre, drawn as surface with edges and coloured by
           MinDihedralAngle on a fixed 0..70 degree scale. The default normal
           ("auto") is the thinnest bounding-box axis, which exposes the
           largest cut face.
scaling    Log-log plot of seconds against tets, one line per tool, read from
           a CSV with the header  tool,size,tets,seconds,peak_mb.

Every figure is written as a PNG of FIGURE_SIZE pixels. Errors (missing
files, missing arrays, malformed input) exit with status 1 and a message on
stderr; usage errors exit with status 2.

Headless use: the Debian ParaView build renders through GLX only, so it needs
an X server even offscreen. If DISPLAY is unset the script starts a private
Xvfb (package xvfb) for its own lifetime; nothing else is required.
"""

import argparse
import csv
import ctypes
import math
import os
import shutil
import signal
import subprocess
import sys

# paraview.simple is imported by main(), only after a display exists (see
# ensure_display); the figure functions reach it through this global.
pv = None

FIGURE_SIZE = [1200, 800]
ANGLE_ARRAY = "MinDihedralAngle"

# Histogram binning is fixed (not data-driven) so that histograms of
# different meshes, and of different runs, line up bin for bin.
HIST_RANGE = (0.0, 90.0)
HIST_BIN_WIDTH = 2.0
# Commonly quoted "bad tet" threshold for the minimum dihedral angle.
ANGLE_MARK = 15.0

# The colour scale of the cutaway is fixed for the same reason; 70.53 deg is
# the regular tetrahedron's dihedral angle, so 0..70 covers every tet.
CUTAWAY_RANGE = (0.0, 70.0)
# Red (bad, low angles) through yellow to blue (good): the few bad tets are
# the ones that must stand out against the bulk.
CUTAWAY_PRESET = "Spectral_lowBlue"

# Distinct, colour-blind-friendly series colours (Okabe-Ito palette).
SERIES_COLORS = [
    (0.000, 0.447, 0.698),  # blue
    (0.835, 0.369, 0.000),  # vermillion
    (0.000, 0.620, 0.451),  # bluish green
    (0.800, 0.475, 0.655),  # reddish purple
    (0.902, 0.624, 0.000),  # orange
    (0.337, 0.706, 0.914),  # sky blue
    (0.941, 0.894, 0.259),  # yellow
    (0.000, 0.000, 0.000),  # black
]

# vtkPlotPoints marker styles, in order of use: circle, square, diamond,
# cross, plus (the filled ones first: they read best at small sizes).
MARKER_STYLES = [4, 3, 5, 1, 2]

TITLE_FONT = 26
AXIS_TITLE_FONT = 22
AXIS_LABEL_FONT = 18
LEGEND_FONT = 18


class FigureError(Exception):
    """A user-facing error: reported as one line, no traceback."""


def fail(message):
    sys.stderr.write("render_figures.py: error: %s\n" % message)
    sys.exit(1)


def ensure_display():
    """Make sure an X display exists before ParaView opens a render window.

    Debian's ParaView is built against GLX only (no EGL or OSMesa), so even
    with --force-offscreen-rendering it needs an X server to create a GL
    context; without one, pvbatch aborts in vtkXOpenGLRenderWindow. When
    DISPLAY is unset we start a private Xvfb for the life of this process.
    """
    if os.environ.get("DISPLAY"):
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        raise FigureError("no X display (DISPLAY unset) and Xvfb not found; "
                          "this ParaView build needs an X server even for "
                          "offscreen rendering (install the xvfb package)")

    def die_with_parent():
        # Xvfb must outlive every X call pvbatch makes during shutdown (it
        # hangs if the server goes first), so it is not stopped explicitly:
        # the kernel sends it SIGTERM once pvbatch has exited, however it
        # exits. 1 == PR_SET_PDEATHSIG (Linux only).
        if sys.platform.startswith("linux"):
            ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)

    # -displayfd lets Xvfb pick a free display number and report it once it
    # accepts connections, avoiding both number races and sleep-polling.
    # -noreset: an X server resets when its last client disconnects, and
    # pvbatch connects, disconnects (the OpenGL capability probe) and connects
    # again; under load the second connection met the reset and pvbatch
    # aborted with "bad X server connection" (1 run in 3 with both cores
    # busy; none in 50 with -noreset).
    read_fd, write_fd = os.pipe()
    subprocess.Popen(
        [xvfb, "-noreset", "-displayfd", str(write_fd), "-screen", "0", "1600x1200x24",
         "-nolisten", "tcp"],
        pass_fds=(write_fd,), preexec_fn=die_with_parent,
        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL)
    os.close(write_fd)
    number = b""
    while not number.endswith(b"\n"):
        chunk = os.read(read_fd, 16)
        if not chunk:  # Xvfb exited before reporting a display
            break
        number += chunk
    os.close(read_fd)
    if not number.strip().isdigit():
        raise FigureError("could not start Xvfb for offscreen rendering")
    os.environ["DISPLAY"] = ":" + number.decode().strip()


def open_mesh(path):
    """Read a .vtu and check that it carries the MinDihedralAngle cell array."""
    if not os.path.isfile(path):
        raise FigureError("mesh file not found: %s" % path)
    reader = pv.XMLUnstructuredGridReader(FileName=[os.path.abspath(path)])
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    # The XML reader only logs (it does not raise) on unreadable files, so an
    # empty result is how a corrupt or non-VTU file shows up here.
    if info.GetNumberOfCells() == 0:
        raise FigureError("no cells read from %s (not a valid .vtu?)" % path)
    if ANGLE_ARRAY not in reader.CellData.keys():
        raise FigureError(
            "%s has no cell array '%s' (cell arrays: %s)"
            % (path, ANGLE_ARRAY, ", ".join(reader.CellData.keys()) or "none")
        )
    return reader


def style_chart(view, title, x_title, y_title):
    """Common look for the 2D charts: size, titles, large fonts."""
    view.ViewSize = FIGURE_SIZE
    view.ChartTitle = title
    view.ChartTitleFontSize = TITLE_FONT
    view.ChartTitleBold = 1
    view.BottomAxisTitle = x_title
    view.LeftAxisTitle = y_title
    for axis in ("Bottom", "Left"):
        setattr(view, axis + "AxisTitleFontSize", AXIS_TITLE_FONT)
        setattr(view, axis + "AxisLabelFontSize", AXIS_LABEL_FONT)
    view.LegendFontSize = LEGEND_FONT
    view.ShowLegend = 1


def table_source(columns):
    """A vtkTable source holding the given {name: [float, ...]} columns.

    A ProgrammableSource (rather than a client-side vtkTable) keeps the
    pipeline valid under client/server too; the data travels as a repr().
    """
    script = (
        "import vtk\n"
        "columns = %r\n"
        "out = self.GetTableOutput()\n"
        "for name, values in columns:\n"
        "    arr = vtk.vtkDoubleArray()\n"
        "    arr.SetName(name)\n"
        "    for v in values:\n"
        "        arr.InsertNextValue(v)\n"
        "    out.AddColumn(arr)\n"
    ) % (list(columns.items()),)
    return pv.ProgrammableSource(OutputDataSetType="vtkTable", Script=script)


def axis_labels(values, fmt):
    """Custom axis labels: the property takes (position, text) string pairs."""
    pairs = []
    for value in values:
        pairs += ["%r" % float(value),
                  fmt(value) if callable(fmt) else fmt % value]
    return pairs


def color_entry(series, rgb):
    return [series] + ["%g" % c for c in rgb]


def show_series(source, view, x_array, y_array, label, index):
    """Shows one table column against another in a chart view as the index-th
    series: its legend label and its colour from SERIES_COLORS."""
    rep = pv.Show(source, view)
    rep.XArrayName = x_array
    rep.UseIndexForXAxis = 0  # defaults to 1 for tables
    rep.SeriesVisibility = [y_array]
    rep.SeriesLabel = [y_array, label]
    rep.SeriesColor = color_entry(y_array, SERIES_COLORS[index % len(SERIES_COLORS)])
    return rep


# ---------------------------------------------------------------------------
# histogram


def parse_labelled_meshes(specs):
    meshes = []
    for spec in specs:
        label, sep, path = spec.partition("=")
        if not sep or not label or not path:
            raise FigureError("expected LABEL=MESH.vtu, got '%s'" % spec)
        meshes.append((label, path))
    labels = [label for label, _ in meshes]
    if len(set(labels)) != len(labels):
        raise FigureError("histogram labels must be unique: %s" % labels)
    return meshes


def render_histogram(out_png, meshes):
    bin_count = int(round((HIST_RANGE[1] - HIST_RANGE[0]) / HIST_BIN_WIDTH))

    view = pv.CreateView("XYBarChartView")
    style_chart(
        view,
        "Minimum dihedral angle per tet",
        "minimum dihedral angle (degrees, %g-degree bins)" % HIST_BIN_WIDTH,
        "number of tets",
    )
    # Pin the x axis to the bin range so an empty tail does not shift it.
    view.BottomAxisUseCustomRange = 1
    view.BottomAxisRangeMinimum = HIST_RANGE[0]
    view.BottomAxisRangeMaximum = HIST_RANGE[1]
    view.BottomAxisUseCustomLabels = 1
    view.BottomAxisLabels = axis_labels(range(0, 91, 10), "%g")
    view.LegendLocation = "TopRight"

    peak = 0.0
    for index, (label, path) in enumerate(meshes):
        hist = pv.Histogram(Input=open_mesh(path))
        hist.SelectInputArray = ["CELLS", ANGLE_ARRAY]
        hist.BinCount = bin_count
        hist.UseCustomBinRanges = 1
        hist.CustomBinRanges = list(HIST_RANGE)
        hist.UpdatePipeline()
        # The y range is set by hand (see below), so it needs the peak count.
        # 6 == vtkDataObject.ROW: the Histogram output is a vtkTable.
        rows = hist.GetDataInformation().DataInformation.GetAttributeInformation(6)
        peak = max(peak, rows.GetArrayInformation("bin_values")
                   .GetComponentRange(0)[1])

        show_series(hist, view, "bin_extents", "bin_values", label, index)

    # A bar chart view can also hold line representations; a two-point
    # vertical line is the simplest way to mark the threshold angle.
    peak = peak * 1.08 if peak > 0 else 1.0
    view.LeftAxisUseCustomRange = 1
    view.LeftAxisRangeMinimum = 0.0
    view.LeftAxisRangeMaximum = peak
    mark = table_source({"angle": [ANGLE_MARK, ANGLE_MARK],
                         "mark": [0.0, peak]})
    mark_rep = pv.Show(mark, view, "XYChartRepresentation")
    mark_rep.XArrayName = "angle"
    mark_rep.UseIndexForXAxis = 0  # defaults to 1 for tables
    mark_rep.SeriesVisibility = ["mark"]
    mark_rep.SeriesLabel = ["mark", "%g degrees" % ANGLE_MARK]
    mark_rep.SeriesColor = color_entry("mark", (0.3, 0.3, 0.3))
    mark_rep.SeriesLineStyle = ["mark", "2"]  # dashed
    mark_rep.SeriesLineThickness = ["mark", "2"]
    # Line series default to no particular corner in a bar chart view and
    # may land on the top/right axes; pin it to the bars' axes.
    mark_rep.SeriesPlotCorner = ["mark", "0"]

    pv.SaveScreenshot(out_png, view, ImageResolution=FIGURE_SIZE)


# ---------------------------------------------------------------------------
# cutaway


def parse_normal(text):
    """'auto' -> None (choose from the mesh), else a unit vector."""
    if text == "auto":
        return None
    try:
        normal = [float(x) for x in text.split(",")]
    except ValueError:
        normal = []
    if len(normal) != 3 or not all(math.isfinite(c) for c in normal):
        raise FigureError("--normal expects X,Y,Z or auto, got '%s'" % text)
    length = norm(normal)
    if length == 0.0:
        raise FigureError("--normal must not be the zero vector")
    return scale(normal, 1.0 / length)


def auto_normal(bounds):
    """Normal along the thinnest bounding-box axis.

    Cutting across the thinnest direction exposes the largest cut face, i.e.
    the most interior tets, for flat-ish parts; for a cube it is simply x.
    """
    extents = [bounds[2 * i + 1] - bounds[2 * i] for i in range(3)]
    axis = extents.index(min(extents))
    return [1.0 if i == axis else 0.0 for i in range(3)]


def oblique_camera(normal):
    """(direction from focal point to camera, view-up) for a cut face.

    Mostly along the plane normal, so the cut face (which looks along
    +normal) is seen nearly face-on, but tilted sideways and from above so
    the depth of the remaining half, and that it is a solid, reads too.
    """
    # Keep "up" as close to +z as the normal allows (else +y), so parts
    # modelled z-up are not shown lying on their side or upside down.
    helper = [0.0, 0.0, 1.0] if abs(normal[2]) < 0.9 else [0.0, 1.0, 0.0]
    up = [h - dot(helper, normal) * n for h, n in zip(helper, normal)]
    up = scale(up, 1.0 / norm(up))
    side = cross(up, normal)
    direction = [n + 0.6 * s + 0.35 * u for n, s, u in zip(normal, side, up)]
    return scale(direction, 1.0 / norm(direction)), up


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def scale(a, s):
    return [c * s for c in a]


def render_cutaway(out_png, mesh_path, normal):
    """normal: unit vector, or None to pick one from the mesh's bounds."""
    mesh = open_mesh(mesh_path)
    bounds = mesh.GetDataInformation().GetBounds()
    centre = [(bounds[2 * i] + bounds[2 * i + 1]) / 2.0 for i in range(3)]
    if normal is None:
        normal = auto_normal(bounds)

    # Crinkle clip keeps whole tets, which is the point: the figure shows the
    # actual elements, not slices through them. Invert=1 keeps the half
    # behind the plane, so the cut face looks along +normal.
    clip = pv.Clip(Input=mesh)
    clip.ClipType = "Plane"
    clip.ClipType.Origin = centre
    clip.ClipType.Normal = normal
    clip.Crinkleclip = 1
    clip.Invert = 1
    clip.UpdatePipeline()
    if clip.GetDataInformation().GetNumberOfCells() == 0:
        raise FigureError("the clip plane leaves no cells of %s" % mesh_path)

    view = pv.CreateView("RenderView")
    view.ViewSize = FIGURE_SIZE
    view.OrientationAxesVisibility = 1
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.UseFXAA = 1  # tet edges are dense; avoids jagged, aliased lines
    # The default light kit is warm-tinted and dim for faces seen head-on,
    # which turns the colour map's greens khaki so the surface no longer
    # matches the colour bar; a plain headlight keeps colours true.
    view.UseLight = 0

    rep = pv.Show(clip, view)
    rep.Representation = "Surface With Edges"
    rep.EdgeColor = [0.2, 0.2, 0.2]
    # A little ambient light keeps faces turned away from the headlight
    # (the crinkled cut face has many) from going dark, while the diffuse
    # fall-off still shows the part's shape.
    rep.Ambient = 0.15
    rep.Diffuse = 0.85
    pv.ColorBy(rep, ("CELLS", ANGLE_ARRAY))

    lut = pv.GetColorTransferFunction(ANGLE_ARRAY)
    lut.ApplyPreset(CUTAWAY_PRESET, True)
    lut.InvertTransferFunction()  # the preset runs blue-low; want red-low
    lut.RescaleTransferFunction(*CUTAWAY_RANGE)
    lut.AutomaticRescaleRangeMode = "Never"

    bar = pv.GetScalarBar(lut, view)
    bar.Title = "Min dihedral angle (deg)"
    bar.ComponentTitle = ""
    bar.TitleColor = [0.0, 0.0, 0.0]
    bar.LabelColor = [0.0, 0.0, 0.0]
    bar.TitleFontSize = 20
    bar.LabelFontSize = 18
    bar.ScalarBarThickness = 20
    bar.ScalarBarLength = 0.5
    bar.WindowLocation = "Any Location"
    bar.Position = [0.87, 0.25]
    bar.RangeLabelFormat = "%.0f"
    rep.SetScalarBarVisibility(view, True)

    caption = pv.Text(Text="%s: crinkle clip, plane normal (%s)" % (
        os.path.basename(mesh_path), ", ".join("%.3g" % c for c in normal)))
    caption_rep = pv.Show(caption, view)
    caption_rep.WindowLocation = "Upper Left Corner"
    caption_rep.Color = [0.0, 0.0, 0.0]
    caption_rep.FontSize = 20

    # Render once first: paraview.simple resets the camera on the very first
    # render, which would undo the view set up below.
    pv.Render(view)
    direction, up = oblique_camera(normal)
    view.CameraFocalPoint = centre
    view.CameraPosition = [c + d for c, d in zip(centre, direction)]
    view.CameraViewUp = up
    # closest=True fits the bounding box as seen on screen rather than its
    # bounding sphere, which would leave wide margins round elongated parts.
    view.ResetCamera(True)
    # That fit still leaves a wide margin; fill most of the frame height.
    view.GetActiveCamera().Zoom(1.15)

    pv.SaveScreenshot(out_png, view, ImageResolution=FIGURE_SIZE)


# ---------------------------------------------------------------------------
# scaling


def read_scaling_csv(path):
    """Return {tool: [(tets, seconds), ...]} in first-seen tool order."""
    if not os.path.isfile(path):
        raise FigureError("CSV file not found: %s" % path)
    required = ("tool", "tets", "seconds")
    series = {}
    with open(path, newline="") as handle:
        reader = csv.DictReader(handle)
        fields = [f.strip() for f in (reader.fieldnames or [])]
        missing = [c for c in required if c not in fields]
        if missing:
            raise FigureError("%s: missing column(s) %s (header: %s)"
                              % (path, ", ".join(missing), ",".join(fields)))
        reader.fieldnames = fields
        for line, row in enumerate(reader, start=2):
            try:
                tets = float(row["tets"])
                seconds = float(row["seconds"])
            except (TypeError, ValueError):
                raise FigureError("%s:%d: non-numeric tets/seconds" % (path, line))
            # Log axes cannot show non-positive values; such rows would only
            # break the axis range, so drop them with a warning.
            if tets <= 0 or seconds <= 0:
                sys.stderr.write("render_figures.py: warning: %s:%d: skipping "
                                 "non-positive value\n" % (path, line))
                continue
            series.setdefault(row["tool"].strip(), []).append((tets, seconds))
    if not series:
        raise FigureError("%s: no usable data rows" % path)
    return series


def log_ticks(lo, hi):
    """Tick positions for a log axis over [lo, hi].

    Every decade; when the data span too few decades for that to label the
    axis usefully, add the 2x and 5x steps as well.
    """
    first = math.floor(math.log10(lo))
    last = math.ceil(math.log10(hi))
    for mantissas in ((1,), (1, 2, 5), (1, 2, 3, 4, 5, 6, 7, 8, 9)):
        ticks = [m * 10.0 ** e for e in range(first, last + 1)
                 for m in mantissas if lo <= m * 10.0 ** e <= hi]
        if len(ticks) >= 3:
            break
    return ticks


def short_number(value):
    """1000 -> '1k', 1e6 -> '1M', 0.01 -> '0.01': compact decade labels."""
    for factor, suffix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if value >= factor:
            return "%g%s" % (value / factor, suffix)
    return "%g" % value


def render_scaling(out_png, csv_path):
    series = read_scaling_csv(csv_path)

    view = pv.CreateView("XYChartView")
    style_chart(view, "Run time against mesh size", "tets", "seconds")
    view.LeftAxisLogScale = 1
    view.BottomAxisLogScale = 1
    view.LegendLocation = "TopLeft"

    all_tets = [t for pts in series.values() for t, _ in pts]
    all_secs = [s for pts in series.values() for _, s in pts]
    # Pad the range by a fraction of a decade so end markers are not clipped.
    pad = 10.0 ** 0.15
    for axis, values in (("Bottom", all_tets), ("Left", all_secs)):
        lo, hi = min(values) / pad, max(values) * pad
        setattr(view, axis + "AxisUseCustomRange", 1)
        setattr(view, axis + "AxisRangeMinimum", lo)
        setattr(view, axis + "AxisRangeMaximum", hi)
        setattr(view, axis + "AxisUseCustomLabels", 1)
        # The automatic log-axis ticks are sparse and oddly formatted.
        setattr(view, axis + "AxisLabels",
                axis_labels(log_ticks(lo, hi), short_number))

    for index, (tool, points) in enumerate(series.items()):
        points.sort()
        source = table_source({"tets": [t for t, _ in points],
                               "seconds": [s for _, s in points]})
        rep = show_series(source, view, "tets", "seconds", tool, index)
        rep.SeriesLineThickness = ["seconds", "3"]
        rep.SeriesMarkerStyle = [
            "seconds", str(MARKER_STYLES[index % len(MARKER_STYLES)])]
        rep.SeriesMarkerSize = ["seconds", "12"]

    pv.SaveScreenshot(out_png, view, ImageResolution=FIGURE_SIZE)


# ---------------------------------------------------------------------------


def main(argv):
    parser = argparse.ArgumentParser(
        prog="render_figures.py",
        description="Render IsoTet benchmark figures (run under pvbatch "
                    "--force-offscreen-rendering).")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("histogram", help="MinDihedralAngle histograms")
    p.add_argument("out", metavar="OUT.png")
    p.add_argument("meshes", metavar="LABEL=MESH.vtu", nargs="+")

    p = sub.add_parser("cutaway", help="crinkle-clipped mesh view")
    p.add_argument("out", metavar="OUT.png")
    p.add_argument("mesh", metavar="MESH.vtu")
    p.add_argument("--normal", default="auto", metavar="X,Y,Z",
                   help="clip plane normal, or 'auto' (the default) for the "
                        "thinnest bounding-box axis")

    p = sub.add_parser("scaling", help="log-log time against tets")
    p.add_argument("out", metavar="OUT.png")
    p.add_argument("csv", metavar="SCALING.csv")

    args = parser.parse_args(argv)

    # Validate what can be checked without ParaView before starting Xvfb.
    if args.command == "histogram":
        meshes = parse_labelled_meshes(args.meshes)
    elif args.command == "cutaway":
        normal = parse_normal(args.normal)

    out_dir = os.path.dirname(os.path.abspath(args.out))
    if not os.path.isdir(out_dir):
        raise FigureError("output directory does not exist: %s" % out_dir)
    # A stale figure from an earlier run must not pass the final check.
    if os.path.exists(args.out):
        os.remove(args.out)

    ensure_display()
    global pv
    import paraview.simple
    pv = paraview.simple

    if args.command == "histogram":
        render_histogram(args.out, meshes)
    elif args.command == "cutaway":
        render_cutaway(args.out, args.mesh, normal)
    elif args.command == "scaling":
        render_scaling(args.out, args.csv)

    # SaveScreenshot reports failures only through the log; check the result.
    if not os.path.isfile(args.out) or os.path.getsize(args.out) == 0:
        raise FigureError("failed to write %s" % args.out)
    print("wrote %s" % args.out)


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except FigureError as error:
        fail(str(error))
