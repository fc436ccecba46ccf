"""pvpython test: a .vtu written by isotet-mesh reads back in this ParaView (Debian 12's
ParaView cannot read appended XML data, so the writer must use inline binary).

usage: pvpython TestReadMeshFile.py MESH.vtu
"""
import sys

from paraview.simple import XMLUnstructuredGridReader
from paraview import servermanager

reader = XMLUnstructuredGridReader(FileName=[sys.argv[1]])
reader.UpdatePipeline()
mesh = servermanager.Fetch(reader)
if mesh.GetNumberOfCells() == 0:
    raise AssertionError("no cells read from %s" % sys.argv[1])
for name in ("SubdomainId", "MinDihedralAngle", "RadiusEdgeRatio"):
    if mesh.GetCellData().GetArray(name) is None:
        raise AssertionError("%s lacks %s" % (sys.argv[1], name))
print("read %d cells from %s" % (mesh.GetNumberOfCells(), sys.argv[1]))
