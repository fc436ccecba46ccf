"""Client half of TestIsoTetClientServer.py: connects to the pvserver listening on
127.0.0.1:PORT, loads the IsoTet plugin on the server only, meshes a sphere there and
fetches the tetrahedra.

usage: pvpython IsoTetClientServerClient.py PORT PATH/TO/IsoTet.so
"""
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager
from vtkmodules.vtkCommonDataModel import VTK_TETRA


def check(condition, message):
    if not condition:
        raise AssertionError(message)


port, plugin_path = int(sys.argv[1]), sys.argv[2]
check(Connect("127.0.0.1", port, timeout=30) is not None,
      "could not connect to pvserver on 127.0.0.1:%d" % port)
check(servermanager.ActiveConnection.IsRemote(), "the connection is not client-server")

# remote=True: the filter is loaded and runs on the server; its proxy definitions reach
# the client through the session.
LoadPlugin(plugin_path, remote=True, ns=globals())
check("IsotropicTetMesher" in globals(), "LoadPlugin(remote=True) did not define IsotropicTetMesher")

sphere = Sphere(Radius=1.0, ThetaResolution=24, PhiResolution=24)
mesher = IsotropicTetMesher(Input=sphere)
mesher.MaxEdgeLength = 0.2
mesher.Optimizer = "None"
mesher.PerturbSlivers = 0
mesher.UpdatePipeline()

tets = servermanager.Fetch(mesher, idx=0)
count = tets.GetNumberOfCells()
check(count > 0, "no tetrahedra fetched from the server")
check(all(tets.GetCellType(i) == VTK_TETRA for i in range(count)),
      "non-tetrahedral cells fetched from the server")
check(tets.GetCellData().GetArray("MinDihedralAngle") is not None,
      "fetched mesh lacks MinDihedralAngle")
# The server's data information must agree with what was fetched.
informed = mesher.GetDataInformation(0).GetNumberOfCells()
check(informed == count, "data information (%d cells) and fetched mesh (%d) differ" % (informed, count))
print("IsoTet client-server: %d tets meshed on pvserver at 127.0.0.1:%d" % (count, port))
