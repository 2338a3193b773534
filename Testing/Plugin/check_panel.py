"""The ParaView panel of Polynomial Smoothing shows the settings the chosen preset uses, and only
those: every property that calls a setter of vtkPolynomialSmoothingFilter is either used by
every preset (no decorator), or hidden by a GenericDecorator on Preset whose values are exactly
the presets that use it (vtkPolynomialSmoothingFilter.GetPresetsUsingSetting), and so is each
property group, whose properties must agree. Every setting the filter knows has a property.

    python3 check_panel.py --xml Plugin/PolySmooth/PolynomialSmoothing.xml
(with the build's polysmooth on PYTHONPATH)
"""
import argparse
import sys
import xml.etree.ElementTree as ElementTree

import polysmooth

parser = argparse.ArgumentParser()
parser.add_argument("--xml", required=True)
args = parser.parse_args()

Filter = polysmooth.vtkPolynomialSmoothingFilter
PRESETS = {Filter.PAPER: "Paper", Filter.ROBUST: "Robust", Filter.AUTO: "Auto"}
ALL = sum(1 << p for p in PRESETS)
failures = []


def fail(message):
    failures.append(message)
    print("FAIL: " + message)


def decorator_mask(element):
    """The presets a GenericDecorator on Preset shows @p element for (ALL without one)."""
    for hints in element.findall("Hints"):
        for decorator in hints.findall("PropertyWidgetDecorator"):
            if decorator.get("type") != "GenericDecorator" or decorator.get("property") != "Preset":
                continue
            if decorator.get("mode") != "visibility" or decorator.get("inverse") == "1":
                fail(f"{element.get('name') or element.get('label')}: the Preset decorator "
                     "must be a plain visibility decorator")
            values = decorator.get("values") or decorator.get("value") or ""
            return sum(1 << int(v) for v in values.split())
    return ALL


def names(mask):
    return "+".join(PRESETS[p] for p in PRESETS if mask & (1 << p)) or "none"


root = ElementTree.parse(args.xml).getroot()
proxy = next(p for p in root.iter("SourceProxy") if p.get("class") == "vtkPolynomialSmoothingFilter")
properties = {}
for element in proxy:
    command = element.get("command") or ""
    if element.tag.endswith("Property") and command.startswith("Set") and \
            element.get("information_only") != "1" and element.tag != "InputProperty":
        properties[element.get("name")] = element
        setting = command[len("Set"):]
        mask = Filter.GetPresetsUsingSetting(setting)
        if mask == 0:
            fail(f"{setting}: not a setting the filter knows (GetPresetsUsingSetting is 0)")
            continue
        shown = decorator_mask(element)
        if element.get("panel_visibility") == "never":
            continue
        if shown != mask:
            fail(f"{element.get('name')}: shown for {names(shown)}, used by {names(mask)}")

for group in proxy.findall("PropertyGroup"):
    shown = decorator_mask(group)
    for member in group.findall("Property"):
        element = properties.get(member.get("name"))
        if element is None:
            continue
        mask = Filter.GetPresetsUsingSetting(element.get("command")[len("Set"):])
        if shown != ALL and shown != mask:
            fail(f"group {group.get('label')}: shown for {names(shown)}, but its "
                 f"{member.get('name')} is used by {names(mask)}")

# Every setting of the filter (its Set...Macro setters) has a property.
known = {e.get("command")[len("Set"):] for e in properties.values()}
for name in dir(Filter):
    if name.startswith("Set") and Filter.GetPresetsUsingSetting(name[len("Set"):]):
        if name[len("Set"):] not in known:
            fail(f"{name[len('Set'):]}: a setting without a property")

# The check itself: a property used by Paper and Robust only, and one used by Auto only.
if Filter.GetPresetsUsingSetting("ErosionAngle") != (1 << Filter.PAPER) | (1 << Filter.ROBUST):
    fail("ErosionAngle should be used by Paper and Robust only")
if Filter.GetPresetsUsingSetting("AutoStrength") != 1 << Filter.AUTO:
    fail("AutoStrength should be used by Auto only")
print(f"{len(properties)} properties checked, {len(failures)} failures")
sys.exit(1 if failures else 0)
