"""Smooth the bundled sample and write what a person inspects it by, as .vtp files that open in
ParaView coloured by the right array (each file's active scalars):

    noisy_curvature.vtp, smoothed_curvature.vtp    fitted mean curvature (Mean_Curvature)
    noisy_reflection.vtp, smoothed_reflection.vtp  reflection lines (ReflectionStripe)
    displacement.vtp                               smoothed vs noisy (NormalDisplacement)

Run from the repository root with the build tree's package on PYTHONPATH:
    PYTHONPATH=build/lib/python3/dist-packages pvpython Applications/Python/smooth_and_inspect.py [OUTDIR]
(/usr/bin/python3 works as well as pvpython and pvbatch.)
"""
import os
import sys

import polysmooth
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

here = os.path.dirname(os.path.abspath(__file__))
sample = os.path.join(here, "..", "..", "Data", "panel_noisy.vtp")
outdir = sys.argv[1] if len(sys.argv) > 1 else "polysmooth-inspect"
os.makedirs(outdir, exist_ok=True)


def write(data, name, scalars):
    data.GetPointData().SetActiveScalars(scalars)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(os.path.join(outdir, name))
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    if not writer.Write() or data.GetNumberOfPoints() == 0:
        sys.exit("could not write " + writer.GetFileName())
    print("wrote", writer.GetFileName(), "coloured by", scalars)


reader = vtkXMLPolyDataReader()
reader.SetFileName(sample)

smooth = polysmooth.vtkPolynomialSmoothingFilter()  # the paper's settings
smooth.SetInputConnection(reader.GetOutputPort())

for label, port in (("noisy", reader.GetOutputPort()), ("smoothed", smooth.GetOutputPort())):
    curvature = polysmooth.vtkMeshCurvatures()
    curvature.SetInputConnection(port)
    curvature.Update()
    write(curvature.GetOutput(), label + "_curvature.vtp", "Mean_Curvature")

    # The panel lies roughly in the xy plane, seen from above; light lines along x.
    reflection = polysmooth.vtkReflectionLinesFilter()
    reflection.SetInputConnection(port)
    reflection.SetViewDirection(0.3, 0.2, -1.0)
    reflection.SetLightDirection(1.0, 0.0, 0.0)
    reflection.SetNormalSourceToFittedNormals()
    reflection.Update()
    write(reflection.GetOutput(), label + "_reflection.vtp", "ReflectionStripe")

displacement = polysmooth.vtkVertexDisplacementFilter()
displacement.SetReferenceConnection(reader.GetOutputPort())
displacement.SetDeformedConnection(smooth.GetOutputPort())
displacement.Update()
write(displacement.GetOutput(), "displacement.vtp", "NormalDisplacement")
print("mean displacement %.4g, max %.4g, 95th percentile %.4g"
      % (displacement.GetMeanDisplacement(), displacement.GetMaxDisplacement(),
         displacement.GetP95Displacement()))
