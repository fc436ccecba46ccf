"""pvpython test of the IsoTet plugin: loads the built plugin, analyses a sphere (Surface
Features), meshes it (Tetrahedra, Boundary) and checks what ParaView receives.

usage: pvpython TestIsoTetPlugin.py PATH/TO/IsoTet.so
"""
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager
from vtkmodules.vtkCommonDataModel import VTK_TETRA


def check(condition, message):
    if not condition:
        raise AssertionError(message)


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    check(array is not None, "field data lacks %s" % name)
    return int(array.GetTuple1(0))


plugin_path = sys.argv[1]
LoadPlugin(plugin_path, remote=False, ns=globals())
check("IsotropicTetMesher" in globals(), "LoadPlugin did not define IsotropicTetMesher")

sphere = Sphere(Radius=1.0, ThetaResolution=24, PhiResolution=24)
sphere.UpdatePipeline()
mesher = IsotropicTetMesher(Input=sphere)
# BoundsDomain defaults: 5% and 0.2% of the input's largest extent (2 for this sphere).
check(abs(mesher.MaxEdgeLength - 0.1) < 1e-9, "MaxEdgeLength default %s" % mesher.MaxEdgeLength)
check(abs(mesher.ApproximationError - 0.004) < 1e-9,
      "ApproximationError default %s" % mesher.ApproximationError)
# The paper's pipeline by default (the filter test checks every XML default against the
# filter's).
check(mesher.Optimizer == "Natural ODT", "Optimizer default %s" % mesher.Optimizer)
check(mesher.PerturbSlivers == 1, "PerturbSlivers default %s" % mesher.PerturbSlivers)
check(list(mesher.LockingInterval) == [45, 95], "LockingInterval default %s" % mesher.LockingInterval)
names = [mesher.SMProxy.GetOutputPortName(i) for i in range(3)]
check(names == ["Tetrahedra", "Boundary", "Surface Features"], "output ports: %s" % names)

# Analysis only.
mesher.GenerateMesh = 0
mesher.UpdatePipeline()
features = servermanager.Fetch(mesher, idx=2)
check(field_value(features, "Patches") == 1, "sphere should have 1 patch")
check(field_value(features, "Creases") == 0, "sphere should have no creases")
check(features.GetNumberOfPolys() == sphere.GetDataInformation().GetNumberOfCells(),
      "Surface Features should hold every input triangle")
check(servermanager.Fetch(mesher, idx=0).GetNumberOfCells() == 0,
      "GenerateMesh off must give no tetrahedra")

# Meshing.
mesher.GenerateMesh = 1
mesher.MaxEdgeLength = 0.3
# Refinement only, for speed; the optimization and perturbation properties still reach
# the filter (a wrong command would log an error).
mesher.Optimizer = "None"
mesher.PerturbSlivers = 0
mesher.OptimizationIterations = 0
mesher.FinalOptimizationIterations = 5
mesher.LockingInterval = [40, 100]
mesher.SizingGradation = 2
mesher.SliverBound = 10
mesher.MaxPerturbationRounds = 3
mesher.UpdatePipeline()
tets = servermanager.Fetch(mesher, idx=0)
check(tets.GetNumberOfCells() > 0, "no tetrahedra")
check(all(tets.GetCellType(i) == VTK_TETRA for i in range(tets.GetNumberOfCells())),
      "non-tetrahedral cells in the Tetrahedra output")
for name in ("SubdomainId", "MinDihedralAngle", "MaxDihedralAngle", "RadiusEdgeRatio"):
    check(tets.GetCellData().GetArray(name) is not None, "Tetrahedra lacks cell array %s" % name)
for name in ("Dimension", "FeatureIndex"):
    check(tets.GetPointData().GetArray(name) is not None, "Tetrahedra lacks point array %s" % name)
for name in ("OptimizationPasses", "VerticesMoved", "LockedFraction", "SliversFound",
             "SliversRemoved", "SliversLeft", "PerturbationMoves", "DroppedTets"):
    field_value(tets, name)
check(field_value(tets, "OptimizationPasses") == 0, "Optimizer None ran optimizer passes")
boundary = servermanager.Fetch(mesher, idx=1)
check(boundary.GetNumberOfPolys() > 0, "empty Boundary output")
check(boundary.GetCellData().GetArray("PatchId") is not None, "Boundary lacks PatchId")
print("IsoTet plugin: %d tets, %d boundary triangles" % (tets.GetNumberOfCells(),
                                                         boundary.GetNumberOfPolys()))

# Sizing field on input port 1: a uniform 0.25 must mesh like the constant 0.25, not like
# the constant 0.6 that applies where no field is given.
def mesh_points():
    mesher.UpdatePipeline()
    return mesher.GetDataInformation(0).GetNumberOfPoints()


mesher.MaxEdgeLength = 0.25
reference = mesh_points()
mesher.MaxEdgeLength = 0.6
coarse = mesh_points()
field = Calculator(Input=Wavelet(), Function="0.25", ResultArrayName="size")
mesher.SizingField = field
mesher.SizingArray = "size"
fine = mesh_points()
check(abs(fine - reference) < 0.1 * reference and fine > 1.2 * coarse,
      "sizing field: %d points; constant 0.25: %d, constant 0.6: %d" % (fine, reference, coarse))
print("IsoTet plugin sizing field: %d points (constant 0.25: %d, 0.6: %d)"
      % (fine, reference, coarse))
