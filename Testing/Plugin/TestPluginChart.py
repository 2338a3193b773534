"""The Convergence output shown in a line chart opens with Iteration on the x axis and the
displacement and move columns as its curves (Iteration, Width and UnmovedVertices hidden);
another table in a line chart keeps ParaView's defaults; a change the user makes stays. Under
the Auto preset the filter's Output Messages line and field data say what Auto chose.
"""
import polysmooth  # noqa: F401 (the wrapped classes)

from plugin_testing import Checker, load_plugin, parse_arguments

args = parse_arguments()
load_plugin(args.plugin)
from paraview.simple import (CreateView, OutputPort, PolynomialSmoothing,  # noqa: E402
                             ProgrammableSource, Show, SyntheticPanel)

check = Checker("TestPluginChart")

source = SyntheticPanel()
source.Resolution = [40, 30]
smooth = PolynomialSmoothing(Input=source)
smooth.UpdatePipeline()
chart = CreateView("XYChartView")
shown = Show(OutputPort(smooth, 1), chart)
check.expect(shown.GetXMLName() == "XYChartRepresentation", "a line chart representation")
check.expect(shown.UseIndexForXAxis == 0, "the x axis is an array, not the row index")
check.expect(shown.XArrayName == "Iteration", f"the x array is Iteration, not {shown.XArrayName}")
visible = set(shown.SeriesVisibility)  # paraview.simple lists the visible series
check.expect(visible == {"MeanDisplacement", "MaxDisplacement", "MeanMove", "MaxMove"},
             f"the curves are the displacement and move columns, not {sorted(visible)}")

# The user's choice stays.
shown.SeriesVisibility = ["Width"]
shown.UpdateVTKObjects()
check.expect(list(shown.SeriesVisibility) == ["Width"], "a user's series visibility stays")

# Another table keeps ParaView's defaults (index on x).
table = ProgrammableSource()
table.OutputDataSetType = "vtkTable"
table.Script = (
    "from vtkmodules.vtkCommonCore import vtkDoubleArray\n"
    "a = vtkDoubleArray(); a.SetName('Iteration'); a.InsertNextValue(1); a.InsertNextValue(2)\n"
    "self.GetOutput().AddColumn(a)\n")
other = Show(table, chart)
check.expect(other.UseIndexForXAxis == 1, "another table's chart keeps ParaView's defaults")

# What Auto chose, in the field data (the Information tab).
field = smooth.GetClientSideObject().GetOutputDataObject(0).GetFieldData()
choices = field.GetAbstractArray("AutoChoices")
check.expect(choices is not None and choices.GetValue(0).startswith("Auto: noise "),
             "the field data AutoChoices says what Auto chose")
check.expect(smooth.GetClientSideObject().GetReportAutoChoices() == 1,
             "the proxy writes Auto's choices to the Output Messages")
check.exit()
