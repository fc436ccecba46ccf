"""ParaView GUI test (run by `paraview --script=... --exit` under xvfb): the plugin loads
in the GUI, its properties panel builds without errors, and the meshed sphere renders.

Environment: ISOTET_PLUGIN (the plugin .so), ISOTET_SCREENSHOT (the image to write).
"""
import os

from paraview.simple import *  # noqa: F401,F403 (ParaView idiom)
from paraview import servermanager

LoadPlugin(os.environ["ISOTET_PLUGIN"], remote=False, ns=globals())

sphere = Sphere(Radius=1.0, ThetaResolution=24, PhiResolution=24)
mesher = IsotropicTetMesher(Input=sphere)
SetActiveSource(mesher)  # builds the properties panel from the XML
mesher.MaxEdgeLength = 0.3
mesher.Optimizer = "None"
mesher.PerturbSlivers = 0
for port in (0, 1):
    shown = Show(OutputPort(mesher, port))
    if shown.Representation != "Surface With Edges":
        raise RuntimeError("port %d shows as %s, not Surface With Edges" % (port, shown.Representation))
    Hide(OutputPort(mesher, port))
clip = Clip(Input=OutputPort(mesher, 0))
clip.ClipType = "Plane"
clip.Crinkleclip = 1
display = Show(clip)
ColorBy(display, ("CELLS", "MinDihedralAngle"))
display.SetScalarBarVisibility(GetActiveViewOrCreate("RenderView"), True)
Hide3DWidgets(proxy=clip.ClipType)
view = GetActiveViewOrCreate("RenderView")
view.CameraPosition = [3, 2, 4]
view.CameraFocalPoint = [0, 0, 0]
Render()
screenshot = os.environ["ISOTET_SCREENSHOT"]
SaveScreenshot(screenshot, view, ImageResolution=[640, 480])
tets = mesher.GetDataInformation(0).GetNumberOfCells()
if tets == 0:
    raise RuntimeError("no tetrahedra in the GUI")
if os.path.getsize(screenshot) < 10000:
    raise RuntimeError("screenshot %s looks empty" % screenshot)
print("IsoTet GUI: %d tets rendered to %s" % (tets, screenshot))
