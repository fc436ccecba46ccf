"""Runs example_mesh_surface.py on a sphere written as STL, then reads the written .vtu
back in ParaView and compares it with what the example reported.

usage: pvpython TestExampleMeshSurface.py PATH/TO/pvpython PATH/TO/IsoTet.so WORK_DIRECTORY
"""
import os
import re
import subprocess
import sys

from paraview.simple import *  # noqa: F401,F403 (pvpython idiom)
from paraview import servermanager
from vtkmodules.vtkCommonDataModel import VTK_TETRA
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkSTLWriter


def check(condition, message):
    if not condition:
        raise AssertionError(message)


# sys.executable is vtkpython inside pvpython: the example needs pvpython itself.
pvpython, plugin, work = sys.argv[1:4]
os.makedirs(work, exist_ok=True)
surface = os.path.join(work, "sphere.stl")
output = os.path.join(work, "sphere.vtu")
if os.path.exists(output):
    os.remove(output)

sphere = vtkSphereSource()
sphere.SetRadius(2.0)
sphere.SetThetaResolution(32)
sphere.SetPhiResolution(32)
writer = vtkSTLWriter()
writer.SetInputConnection(sphere.GetOutputPort())
writer.SetFileName(surface)
writer.SetFileTypeToBinary()
check(writer.Write() == 1, "could not write %s" % surface)

example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "example_mesh_surface.py")
run = subprocess.run([pvpython, example, surface, output, "--plugin", plugin,
                      "--max-edge-length", "0.5"],
                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=300)
print(run.stdout)
check(run.returncode == 0, "example_mesh_surface.py failed with %d" % run.returncode)
reported = re.search(r"tetrahedra: (\d+), vertices: (\d+)", run.stdout)
check(reported is not None, "the example printed no tetrahedra count")
check("tets with a dihedral under 15 degrees" in run.stdout, "the example printed no quality summary")
check("Rounds:" in run.stdout, "the example printed no run statistics")
estimate = re.search(r"estimate: ~(\d+) vertices, ~(\d+) tets", run.stdout)
check(estimate is not None, "the example printed no estimate")
check(0.5 <= int(estimate.group(1)) / int(reported.group(2)) <= 2.0,
      "the estimate (%s vertices) is not within a factor 2 of the mesh's %s"
      % (estimate.group(1), reported.group(2)))
progress = re.findall(r"progress: +(\d+)% IsoTet: (\w+)", run.stdout)
check(any(phase == "refinement" for _, phase in progress), "the example printed no refinement progress")
check(run.stdout.index("estimate:") < run.stdout.index("progress:") < run.stdout.index("tetrahedra:"),
      "estimate, progress and summary are not in that order")

with open(output, "rb") as written:
    header = written.read(4096)
check(b'format="appended"' not in header, "%s has appended data (unreadable here)" % output)
mesh = servermanager.Fetch(OpenDataFile(output))
count = mesh.GetNumberOfCells()
check(count == int(reported.group(1)) and count > 0,
      "read back %d cells; the example reported %s" % (count, reported.group(1)))
check(mesh.GetNumberOfPoints() == int(reported.group(2)), "vertex count differs on reading back")
check(all(mesh.GetCellType(i) == VTK_TETRA for i in range(count)), "non-tetrahedral cells read back")
check(mesh.GetCellData().GetArray("MinDihedralAngle") is not None, "MinDihedralAngle lost on writing")
check(mesh.GetFieldData().GetArray("Rounds") is not None, "run statistics lost on writing")
print("IsoTet example: %s reads back with %d tets" % (output, count))
