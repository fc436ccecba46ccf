"""pvbatch test under MPI: the surface is distributed over the ranks (each holds a piece
of the sphere, an open surface on its own); the mesher must gather it and mesh it once.

usage: pvpython TestIsoTetParallel.py PATH/TO/IsoTet.so --write-reference COUNTS.txt
       mpiexec -n 3 pvbatch TestIsoTetParallel.py PATH/TO/IsoTet.so --expect-reference COUNTS.txt
The first (serial) run records the mesh's vertex and tet counts; the MPI run must give
the same counts.
"""
import sys

from paraview.simple import *  # noqa: F401,F403 (pvbatch idiom)
from paraview import servermanager

LoadPlugin(sys.argv[1], remote=False, ns=globals())

mode, reference = sys.argv[2], sys.argv[3]
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
if mode == "--expect-reference" and ranks < 2:
    raise AssertionError("run under MPI with at least 2 ranks (got %d)" % ranks)

sphere = Sphere(Radius=1.0, ThetaResolution=24, PhiResolution=24)
sphere.UpdatePipeline()
triangles = sphere.GetDataInformation().GetNumberOfCells()

mesher = IsotropicTetMesher(Input=sphere)
mesher.GenerateMesh = 0
mesher.UpdatePipeline()
features = mesher.GetDataInformation(2)
if features.GetNumberOfCells() != triangles:
    raise AssertionError("Surface Features: %d cells over all ranks, expected the sphere's %d"
                         % (features.GetNumberOfCells(), triangles))

mesher.GenerateMesh = 1
mesher.MaxEdgeLength = 0.3
mesher.Optimizer = "None"
mesher.PerturbSlivers = 0
mesher.UpdatePipeline()
tets = mesher.GetDataInformation(0).GetNumberOfCells()
vertices = mesher.GetDataInformation(0).GetNumberOfPoints()
if tets == 0:
    raise AssertionError("no tetrahedra")
print("IsoTet on %d rank(s): %d triangles, %d vertices, %d tets" % (ranks, triangles, vertices, tets))
if mode == "--write-reference":
    with open(reference, "w") as f:
        f.write("%d %d\n" % (vertices, tets))
else:
    with open(reference) as f:
        expected = tuple(int(x) for x in f.read().split())
    if (vertices, tets) != expected:
        raise AssertionError("MPI run gave %d vertices, %d tets; the serial run %d, %d"
                             % ((vertices, tets) + expected))
