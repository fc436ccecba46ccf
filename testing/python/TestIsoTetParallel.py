"""pvbatch test under MPI: the surface is distributed over the ranks (each holds a piece
of the sphere, an open surface on its own); the mesher must gather it and mesh it once.

usage: mpiexec -n 2 pvbatch TestIsoTetParallel.py PATH/TO/IsoTet.so
"""
import sys

from paraview.simple import *  # noqa: F401,F403 (pvbatch idiom)
from paraview import servermanager

LoadPlugin(sys.argv[1], remote=False, ns=globals())

ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
if ranks < 2:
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
if tets == 0:
    raise AssertionError("no tetrahedra")
print("IsoTet under MPI (%d ranks): %d triangles gathered, %d tets" % (ranks, triangles, tets))
