"""Mesh a closed surface file with the IsoTet plugin and save the tetrahedra.

usage:
  pvpython example_mesh_surface.py SURFACE OUTPUT.vtu [--plugin IsoTet.so]
           [--max-edge-length L] [--approximation-error E] [--feature-angle DEG]
           [--optimizer nodt|lloyd|none] [--no-perturb] [--quiet]
  mpiexec -n 3 pvbatch example_mesh_surface.py SURFACE OUTPUT.vtu ...

SURFACE is any surface ParaView reads: .stl, .vtp, .vtk (legacy), .ply, .obj (ParaView 5.11
has no .off reader: convert with isotet-mesh or another tool). Lengths are in the
surface's units; 0 or omitted means automatic (a fraction of the bounding box).
The plugin is found from --plugin, else from $ISOTET_PLUGIN. By default the mesh is
refined and optimized with Natural ODT, then its slivers are perturbed (the paper's
pipeline); --optimizer none --no-perturb refines only, which is faster but leaves slivers.

Before meshing it prints the filter's estimate of the run (from an analysis-only pass),
then the filter's progress as it goes, a line per phase or every few seconds (--quiet: no
progress).

The .vtu is written inline binary: Debian 12's ParaView 5.11 cannot read the XML writer's
default appended data back.
"""
import argparse
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter


# --optimizer values -> the Optimizer property's entries.
OPTIMIZERS = {"nodt": "Natural ODT", "lloyd": "Lloyd", "none": "None"}


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("surface", help="closed triangle surface (.stl, .vtp, .vtk, ...)")
    parser.add_argument("output", help="tetrahedral mesh to write (.vtu)")
    parser.add_argument("--plugin", default=os.environ.get("ISOTET_PLUGIN"),
                        help="path to IsoTet.so (default: $ISOTET_PLUGIN)")
    parser.add_argument("--max-edge-length", type=float, default=0.0)
    parser.add_argument("--approximation-error", type=float, default=0.0)
    parser.add_argument("--feature-angle", type=float, default=60.0)
    parser.add_argument("--optimizer", choices=sorted(OPTIMIZERS),
                        help="default: the filter's, Natural ODT")
    parser.add_argument("--no-perturb", action="store_true",
                        help="no sliver perturbation after the optimization")
    parser.add_argument("--quiet", action="store_true", help="print no progress")
    arguments = parser.parse_args()
    if not arguments.plugin:
        parser.error("give --plugin PATH/TO/IsoTet.so or set ISOTET_PLUGIN")
    return arguments


def read_surface(path):
    reader = OpenDataFile(path)
    if reader is None:
        sys.exit("ParaView has no reader for %s" % path)
    reader.UpdatePipeline()
    # Legacy .vtk and other readers may give a non-polygonal dataset: take its surface.
    if reader.GetDataInformation().GetDataSetTypeAsString() != "vtkPolyData":
        return ExtractSurface(Input=reader)
    return reader


def print_progress(seconds_between_lines=5.0):
    """Prints the filters' progress texts: a line when the phase changes, else at most one
    every few seconds. ParaView relays the progress events of the server side (builtin,
    pvserver or pvbatch) through the session's progress handler."""
    handler = servermanager.ActiveConnection.Session.GetProgressHandler()
    last = {"phase": None, "time": 0.0}

    def on_progress(handler, event):
        text = handler.GetLastProgressText() or ""
        phase = text.split(",")[0]
        now = time.time()
        if phase == last["phase"] and now - last["time"] < seconds_between_lines:
            return
        last.update(phase=phase, time=now)
        print("progress: %3d%% %s" % (handler.GetLastProgress(), text), flush=True)

    handler.AddObserver("ProgressEvent", on_progress)


def print_estimate(mesher):
    """Runs the analysis alone and prints what meshing will cost, before it starts."""
    mesher.GenerateMesh = 0
    mesher.UpdatePipeline()
    fields = servermanager.Fetch(mesher, idx=2).GetFieldData()
    mesher.GenerateMesh = 1
    estimate = fields.GetArray("EstimatedVertices")
    if estimate is None:
        return  # the analysis failed: meshing reports why
    print("estimate: ~%d vertices, ~%d tets, ~%.0f s, ~%.0f MB (2-core reference machine)"
          % (estimate.GetValue(0), fields.GetArray("EstimatedTets").GetValue(0),
             fields.GetArray("EstimatedSeconds").GetValue(0),
             fields.GetArray("EstimatedMegabytes").GetValue(0)), flush=True)


def print_quality_summary(mesh):
    cells = mesh.GetCellData()
    angles = cells.GetArray("MinDihedralAngle")
    count = mesh.GetNumberOfCells()
    print("tetrahedra: %d, vertices: %d" % (count, mesh.GetNumberOfPoints()))
    if angles is not None and count > 0:
        values = [angles.GetValue(i) for i in range(count)]
        largest = cells.GetArray("MaxDihedralAngle").GetRange()[1]
        print("dihedral angles: min %.2f, max %.2f degrees" % (min(values), largest))
        for bound in (5, 10, 15):
            print("  tets with a dihedral under %2d degrees: %d"
                  % (bound, sum(1 for v in values if v < bound)))
    fields = mesh.GetFieldData()
    print("run statistics:")
    for i in range(fields.GetNumberOfArrays()):
        array = fields.GetAbstractArray(i)
        print("  %s: %s" % (array.GetName(), array.GetVariantValue(0).ToString()))


arguments = parse_arguments()
LoadPlugin(arguments.plugin, remote=False, ns=globals())

surface = read_surface(arguments.surface)
mesher = IsotropicTetMesher(Input=surface)
mesher.MaxEdgeLength = arguments.max_edge_length
mesher.ApproximationError = arguments.approximation_error
mesher.FeatureAngle = arguments.feature_angle
mesher.FacetShapeBound = 2.0
mesher.TetShapeBound = 2.0
# Optimization and perturbation keep the filter's defaults unless asked otherwise.
if arguments.optimizer:
    mesher.Optimizer = OPTIMIZERS[arguments.optimizer]
if arguments.no_perturb:
    mesher.PerturbSlivers = 0
print_estimate(mesher)
if not arguments.quiet:
    print_progress()
mesher.UpdatePipeline()

mesh = servermanager.Fetch(mesher, idx=0)
if mesh.GetNumberOfCells() == 0:
    sys.exit("meshing %s gave no tetrahedra (see the messages above)" % arguments.surface)
# Written from the fetched copy with VTK's writer: the same code works in pvpython, against
# a pvserver (the file lands on this machine) and under pvbatch with MPI, where
# ParaView's SaveData only offers the partitioned .pvtu.
writer = vtkXMLUnstructuredGridWriter()
writer.SetFileName(arguments.output)
writer.SetInputData(mesh)
writer.SetDataModeToBinary()
if writer.Write() != 1:
    sys.exit("could not write %s" % arguments.output)
print("wrote %s" % arguments.output)
print_quality_summary(mesh)
