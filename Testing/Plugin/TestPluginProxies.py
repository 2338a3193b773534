"""The plugin's proxies mirror the C++ classes one to one.

For each proxy, against a fresh instance of its C++ class from `import polysmooth`:
  - every setter of the class (besides those of vtkPolyDataAlgorithm) has its property with
    command Set<Name>, or is an enumeration shortcut Set<Name>To<Value> of an enumerated
    property, or is one of the few documented exceptions below; every property's command exists;
  - every property's default equals the C++ getter's value in a new object (but Preset, Auto in
    the proxy and Paper in the class, and ReportAutoChoices, on in the proxy);
  - range domains are the C++ clamps (setting beyond a bound gives the bound), enumerations list
    exactly the values the C++ accepts, booleans hold 0 or 1;
  - the proxy and every property are documented, the proxy is in the PolySmooth menu category,
    and the smoothing filter's port 1 is named Convergence and opens in a line chart view.
"""
import polysmooth
from paraview import servermanager
from paraview.modules.vtkRemotingViews import vtkSMParaViewPipelineControllerWithRendering
from vtkmodules.vtkCommonExecutionModel import vtkPolyDataAlgorithm

from plugin_testing import Checker, load_plugin, parse_arguments

args = parse_arguments()
load_plugin(args.plugin)
check = Checker("TestPluginProxies")

# (proxy group, proxy name, C++ class, {setter: why it has no property of its own})
PROXIES = [
    ("filters", "PolynomialSmoothing", "vtkPolynomialSmoothingFilter",
     {"SetWidth": "shorthand for StartWidth = EndWidth"}),
    ("filters", "MeshCurvatures", "vtkMeshCurvatures", {}),
    ("filters", "VertexDisplacement", "vtkVertexDisplacementFilter",
     {"SetReferenceConnection": "input property Reference (port 0)",
      "SetReferenceData": "input property Reference (port 0)",
      "SetDeformedConnection": "input property Deformed (port 1)",
      "SetDeformedData": "input property Deformed (port 1)"}),
    ("filters", "ReflectionLines", "vtkReflectionLinesFilter", {}),
    ("sources", "SyntheticPanelSource", "vtkSyntheticPanelSource", {}),
]
INHERITED = set(dir(vtkPolyDataAlgorithm))
INT_MAX = 2**31 - 1


def properties(proxy):
    """(name, vtkSMProperty) of every property of the proxy, in XML order."""
    result = []
    it = proxy.NewPropertyIterator()
    it.Begin()
    while not it.IsAtEnd():
        result.append((it.GetKey(), it.GetProperty()))
        it.Next()
    return result


def domains(prop):
    result = []
    it = prop.NewDomainIterator()
    it.Begin()
    while not it.IsAtEnd():
        result.append(it.GetDomain())
        it.Next()
    return result


def elements(prop):
    return tuple(prop.GetElement(i) for i in range(prop.GetNumberOfElements()))


def cxx_value(obj, name):
    value = getattr(obj, "Get" + name)()
    return tuple(value) if isinstance(value, (tuple, list)) else (value,)


def cxx_set(obj, name, values):
    getattr(obj, "Set" + name)(*values)
    return cxx_value(obj, name)


def check_range(where, cls, name, domain, count, is_int):
    """Setting the C++ object beyond each bound of the domain must give that bound."""
    for bound, exists, beyond in (("minimum", domain.GetMinimumExists, -1),
                                  ("maximum", domain.GetMaximumExists, +1)):
        if not all(exists(i) for i in range(count)):
            continue
        limits = tuple((domain.GetMinimum if beyond < 0 else domain.GetMaximum)(i)
                       for i in range(count))
        if is_int:
            probe = tuple(max(-INT_MAX, min(INT_MAX, v + 1000 * beyond)) for v in limits)
        else:
            probe = tuple(v + 1e6 * beyond for v in limits)
        got = cxx_set(cls(), name, probe)
        check.expect(got == limits, "%s: the domain's %s %s must be the C++ clamp (C++ gives %s)"
                     % (where, bound, limits, got))


def check_enumeration(where, cls, name, domain):
    values = sorted(domain.GetEntryValue(i) for i in range(domain.GetNumberOfEntries()))
    low = cxx_set(cls(), name, (-1000,))[0]
    high = cxx_set(cls(), name, (1000,))[0]
    check.expect(values == list(range(low, high + 1)),
                 "%s: the enumeration %s must list the values %d..%d the C++ accepts"
                 % (where, values, low, high))


pxm = servermanager.ProxyManager().SMProxyManager
for group, name, class_name, exceptions in PROXIES:
    proxy = pxm.NewProxy(group, name)
    if not check.expect(proxy is not None, "proxy %s/%s" % (group, name)):
        continue
    cls = getattr(polysmooth, class_name)
    defaults = cls()
    check.expect(proxy.GetVTKClassName() == class_name, "%s wraps %s" % (name, class_name))
    doc = proxy.GetDocumentation()
    check.expect(doc.GetDescription() and doc.GetShortHelp() and doc.GetLongHelp(),
                 "%s: proxy documentation, short and long help" % name)
    menu = proxy.GetHints().FindNestedElementByName("ShowInMenu") if proxy.GetHints() else None
    check.expect(menu is not None and menu.GetAttribute("category") == "PolySmooth",
                 "%s is listed under the PolySmooth menu category" % name)

    covered = set()
    enumerated = set()
    for key, prop in properties(proxy):
        where = "%s.%s" % (name, key)
        check.expect(prop.GetDocumentation() is not None and
                     prop.GetDocumentation().GetDescription().strip(), where + " is documented")
        command = prop.GetCommand()
        if prop.IsA("vtkSMInputProperty"):
            continue
        if prop.GetInformationOnly():
            check.expect(command == "Get" + key and hasattr(cls, command),
                         "%s: information property reads C++ %s" % (where, command))
            continue
        if not check.expect(command == "Set" + key and hasattr(cls, command),
                            "%s: command %s must be the C++ setter Set%s" % (where, command, key)):
            continue
        covered.add(command)
        expected = cxx_value(defaults, key)
        if name == "PolynomialSmoothing" and key == "Preset":
            # The intended differences: the proxy defaults to Auto, the class to Paper, and the
            # proxy (hidden property) writes Auto's choices to the Output Messages.
            expected = (2,)
        if name == "PolynomialSmoothing" and key == "ReportAutoChoices":
            expected = (1,)
        got = elements(prop)
        if all(isinstance(v, float) for v in expected):
            same = len(got) == len(expected) and all(abs(a - b) <= 1e-12 * max(1.0, abs(b))
                                                    for a, b in zip(got, expected))
        else:
            same = tuple(int(v) for v in got) == tuple(int(v) for v in expected)
        check.expect(same, "%s: XML default %s, C++ default %s" % (where, got, expected))
        for domain in domains(prop):
            if domain.IsA("vtkSMIntRangeDomain"):
                check_range(where, cls, key, domain, prop.GetNumberOfElements(), True)
            elif domain.IsA("vtkSMDoubleRangeDomain"):
                check_range(where, cls, key, domain, prop.GetNumberOfElements(), False)
            elif domain.IsA("vtkSMEnumerationDomain"):
                enumerated.add(key)
                check_enumeration(where, cls, key, domain)
            elif domain.IsA("vtkSMBooleanDomain"):
                check.expect(got in ((0,), (1,)), where + ": a boolean holds 0 or 1")

    inputs = [key for key, prop in properties(proxy) if prop.IsA("vtkSMInputProperty")]
    for setter in sorted(m for m in dir(cls) if m.startswith("Set") and m not in INHERITED):
        if setter in covered:
            continue
        if setter in exceptions:
            check.info("%s.%s: no property (%s)" % (name, setter, exceptions[setter]))
            continue
        shortcut = [e for e in enumerated if setter.startswith("Set" + e + "To")]
        check.expect(shortcut, "%s: C++ setter %s has no property" % (name, setter))
    if name == "VertexDisplacement":
        ports = {key: proxy.GetProperty(key).GetPortIndex() for key in inputs}
        check.expect(ports == {"Reference": 0, "Deformed": 1},
                     "two inputs, Reference (port 0) and Deformed (port 1): %s" % ports)
    check.info("%s: %d properties mirror %s" % (name, len(covered), class_name))

smoothing = pxm.NewProxy("filters", "PolynomialSmoothing")
check.expect(smoothing.GetNumberOfOutputPorts() == 2 and
             smoothing.GetOutputPortName(1) == "Convergence",
             "port 1 of Polynomial Smoothing is named Convergence")
controller = vtkSMParaViewPipelineControllerWithRendering()
check.expect(controller.GetPreferredViewType(smoothing, 1) ==
             "XYChartView", "the convergence table opens in a line chart view")
check.exit()
