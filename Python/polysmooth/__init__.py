"""PolySmooth: polynomial smoothing with neighbourhood erosion, and the measures it is judged by.

    import polysmooth
    f = polysmooth.vtkPolynomialSmoothingFilter()  # the class's default: the paper's preset
    f.SetPresetToAuto()  # every setting chosen from the input: what to use by default
    # f.SetPresetToRobust()  # or the robust preset, for strong noise on sharp parts

Works in pvpython, pvbatch and Debian's /usr/bin/python3 (vtkmodules). The classes come from the
wrapped VTK module PolySmooth::Filters; importing this package imports the VTK modules they need.
"""
from vtkmodules import vtkCommonCore as _vtkCommonCore  # noqa: F401 (loads VTK's Python types)
from vtkmodules import vtkCommonDataModel as _vtkCommonDataModel  # noqa: F401
from vtkmodules import vtkCommonExecutionModel as _vtkCommonExecutionModel  # noqa: F401

from .PolySmoothFilters import *  # noqa: F401,F403

__version__ = "@PROJECT_VERSION@"
