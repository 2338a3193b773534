"""docs/parameters.md against the code: every parameter of every public filter, its range and its
default in each preset.

The parameters are read from the public headers Filters/vtk*.h (the classes with vtkTypeMacro
whose file does not start with vtkPolySmooth): every vtkSet*Macro and every hand-written
SetName(...) whose member Name has a default there. Ranges come from vtkSetClampMacro and
vtkPolySmoothSetClampMacro (the same, refusing NaN; enum constants resolved), defaults from the member initialisers; the presets are the class's
SetPresetToX() methods, and their defaults are read from the wrapped filter itself (import
polysmooth) after calling each. The ParaView proxies (Plugin/PolySmooth/*.xml) must agree: every
property that sets a parameter is documented, its default_values are the documented default of
the proxy's default preset, its range domain and enumeration entries are the documented range.

parameters.md has one "## vtkClass" section per filter with a table whose first columns are
| parameter | meaning | range | and then one column per preset (named as in SetPresetToX) or a
single "default" column. Range cells: "A to B" (clamped), "on/off" (booleans), "0 Label, 1
Label" (enumerations, labels as in the proxy's entries), "any" (not clamped); a bound may be a
VTK constant by name ("0 to VTK_INT_MAX"). Default cells: a number, on/off, an enumeration
label, or "(x, y, z)" for vectors; "not used (5)" where the preset does not use the parameter
(vtkPolynomialSmoothingFilter::GetPresetsUsingSetting; the value it holds in parentheses),
required exactly there; "off (ParaView: on)" where the proxy's default differs from the class's.
A new parameter needs a new row.

    python3 check_parameters.py --source REPO   (with the build's polysmooth on PYTHONPATH)
"""
import argparse
import math
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

# Constants of vtkAlgorithm and VTK used as clamp bounds or defaults.
KNOWN_CONSTANTS = {"SINGLE_PRECISION": 0, "DOUBLE_PRECISION": 1, "DEFAULT_PRECISION": 2,
                   "VTK_INT_MAX": 2147483647, "true": 1, "false": 0}


class Failures:
    def __init__(self):
        self.messages = []

    def __call__(self, message):
        self.messages.append(message)
        print("FAIL: " + message)


def number(text):
    value = float(text)
    return int(value) if value == int(value) else value


def same(a, b):
    if isinstance(a, (list, tuple)) or isinstance(b, (list, tuple)):
        a = a if isinstance(a, (list, tuple)) else [a]
        b = b if isinstance(b, (list, tuple)) else [b]
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-12)


def show(value):
    return str(list(value)) if isinstance(value, (list, tuple)) else repr(value)


# --- the headers -------------------------------------------------------------------------------
class Parameter:
    def __init__(self, name):
        self.name = name
        self.kind = None  # "bool", "scalar", "vector", "custom"
        self.range = None  # (min, max) from vtkSetClampMacro
        self.default = None  # the member initialiser, resolved


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def resolve(expression, constants):
    expression = expression.strip()
    if expression in constants:
        return constants[expression]
    try:
        return number(expression)
    except ValueError:
        raise ValueError("cannot resolve %r" % expression)


def read_header(path):
    """(class name, {parameter: Parameter}, [preset names]) of one public filter header."""
    code = strip_comments(open(path).read())
    name = os.path.splitext(os.path.basename(path))[0]
    constants = dict(KNOWN_CONSTANTS)
    for body in re.findall(r"enum\s+\w*\s*\{([^}]*)\}", code):
        value = -1
        for entry in body.split(","):
            entry = entry.strip()
            if not entry:
                continue
            key, _, given = entry.partition("=")
            value = resolve(given, constants) if given.strip() else value + 1
            constants[key.strip()] = value
    parameters = {}
    macros = r"\b(vtkSet\w*Macro|vtkPolySmoothSetClampMacro|vtkBooleanMacro)\s*\(([^;]*?)\)\s*;"
    for macro, arguments in re.findall(macros, code):
        fields = [field.strip() for field in arguments.split(",")]
        parameter = parameters.setdefault(fields[0], Parameter(fields[0]))
        if macro in ("vtkSetClampMacro", "vtkPolySmoothSetClampMacro"):
            parameter.kind = "scalar"
            parameter.range = (resolve(fields[2], constants), resolve(fields[3], constants))
        elif macro == "vtkBooleanMacro" or (macro == "vtkSetMacro" and
                                            fields[1] in ("vtkTypeBool", "bool")):
            parameter.kind = "bool"
        elif re.match(r"vtkSetVector\dMacro", macro):
            parameter.kind = "vector"
        elif macro == "vtkSetMacro":
            parameter.kind = "scalar"
        else:
            raise ValueError("%s: %s is not understood" % (path, macro))
    members = {}
    for member, size, value in re.findall(
            r"^\s*(?:int|double|float|vtkTypeBool|bool|vtkIdType)\s+(\w+)(\[\d+\])?\s*=\s*"
            r"([^;]+);", code, flags=re.M):
        if size:
            members[member] = [resolve(v, constants) for v in value.strip("{} ").split(",")]
        else:
            members[member] = resolve(value, constants)
    # Hand-written setters of a member with a default: SetPreset(int), SetResolution(int, int).
    for setter in re.findall(r"\bvoid\s+Set(\w+)\s*\(", code):
        if setter in members and setter not in parameters:
            parameters[setter] = Parameter(setter)
            parameters[setter].kind = "custom"
    for parameter in parameters.values():
        if parameter.name not in members:
            raise ValueError("%s: %s has no default in the header" % (path, parameter.name))
        parameter.default = members[parameter.name]
    presets = re.findall(r"\bvoid\s+SetPresetTo(\w+)\s*\(", code)
    return name, parameters, presets


def public_headers(source):
    folder = os.path.join(source, "Filters")
    for entry in sorted(os.listdir(folder)):
        if entry.startswith("vtk") and entry.endswith(".h") and \
                not entry.startswith("vtkPolySmooth"):
            if "vtkTypeMacro" in open(os.path.join(folder, entry)).read():
                yield os.path.join(folder, entry)


# --- parameters.md -----------------------------------------------------------------------------
def read_document(path):
    """{class: (column names, {parameter: {column: cell}})}."""
    sections = {}
    current = None
    columns = None
    for line in open(path):
        line = line.rstrip("\n")
        heading = re.match(r"^##\s+`?(vtk\w+)`?", line)
        if heading:
            current = heading.group(1)
            sections[current] = (None, {})
            columns = None
            continue
        if current is None or not line.startswith("|"):
            continue
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if columns is None:
            columns = [cell.lower() for cell in cells]
            sections[current] = (cells, sections[current][1])
            continue
        if set(cells[0]) <= set("-: "):
            continue
        name = cells[0].strip("`")
        sections[current][1][name] = dict(zip(columns, cells))
    return sections


def parse_range(cell):
    """("bool",), ("any",), ("range", a, b) or ("enum", [(value, label), ...])."""
    cell = cell.strip()
    if cell == "on/off":
        return ("bool",)
    if cell.startswith("any"):
        return ("any",)
    # A bound is a number or one of VTK's constants by name ("0 to VTK_INT_MAX").
    match = re.match(r"^(-?[0-9.e+]+|[A-Z_]+) to (-?[0-9.e+]+|[A-Z_]+)", cell)
    if match:
        bounds = [KNOWN_CONSTANTS[b] if b in KNOWN_CONSTANTS else number(b)
                  for b in match.groups()]
        return ("range", bounds[0], bounds[1])
    entries = re.findall(r"(\d+) ([^,]+)", cell)
    if entries:
        return ("enum", [(int(value), label.strip()) for value, label in entries])
    raise ValueError("range %r is none of 'A to B', 'on/off', '0 Label, 1 Label', 'any'" % cell)


NOT_USED = "not used"


def proxy_override(cell):
    """The value in "off (ParaView: on)": the ParaView proxy's own default, or None."""
    match = re.search(r"\(ParaView: ([^)]*)\)", cell)
    return match.group(1).strip() if match else None


def parse_default(cell, range_cell):
    """The value of a default cell: "3", "on", "(1, 2, 3)", an enumeration label, "not used (3)"
    (a setting the preset does not use, with the value it holds), "off (ParaView: on)"."""
    cell = re.sub(r"\s*\(ParaView: [^)]*\)", "", cell.strip())
    if cell.startswith(NOT_USED):
        cell = cell[len(NOT_USED):].strip()
        if cell.startswith("(") and cell.endswith(")") and "," not in cell:
            cell = cell[1:-1]
    cell = cell.strip().strip("`")
    if cell in ("on", "off"):
        return 1 if cell == "on" else 0
    if cell.startswith("("):
        return [number(v) for v in cell.strip("()").split(",")]
    if range_cell[0] == "enum":
        for value, label in range_cell[1]:
            if label == cell:
                return value
    return number(cell)


# --- the proxies -------------------------------------------------------------------------------
def read_proxies(source):
    """{class: [the elements of its properties that set a parameter]}."""
    proxies = {}
    folder = os.path.join(source, "Plugin", "PolySmooth")
    for entry in sorted(os.listdir(folder)):
        if not entry.endswith(".xml"):
            continue
        for proxy in ElementTree.parse(os.path.join(folder, entry)).iter("SourceProxy"):
            proxies.setdefault(proxy.get("class"), []).extend(
                element for element in proxy
                if element.tag.endswith("VectorProperty") and element.get("command", "")
                .startswith("Set") and element.get("information_only") != "1")
    return proxies


def xml_default_preset(properties):
    for element in properties:
        if element.get("command") == "SetPreset":
            value = int(element.get("default_values"))
            for entry in element.iter("Entry"):
                if int(entry.get("value")) == value:
                    return entry.get("text")
    return None


# --- the checks --------------------------------------------------------------------------------
def check(source):
    fail = Failures()
    import polysmooth

    document = read_document(os.path.join(source, "docs", "parameters.md"))
    proxies = read_proxies(source)
    filters = 0
    rows = 0
    for header in public_headers(source):
        name, parameters, presets = read_header(header)
        filters += 1
        if name not in document:
            fail("parameters.md has no section '## %s'" % name)
            continue
        columns, table = document[name]
        columns = [column.lower() for column in (columns or [])]
        default_columns = [p.lower() for p in presets] if presets else ["default"]
        for column in ["parameter", "meaning", "range"] + default_columns:
            if column not in columns:
                fail("%s: parameters.md's table has no column '%s' (columns: %s)"
                     % (name, column, columns))
        live_class = getattr(polysmooth, name)
        for parameter in parameters.values():
            if parameter.name not in table:
                fail("%s: parameter %s is not in parameters.md" % (name, parameter.name))
                continue
            row = table[parameter.name]
            rows += 1
            if not row.get("meaning"):
                fail("%s.%s: no meaning" % (name, parameter.name))
            try:
                documented = parse_range(row.get("range", ""))
            except ValueError as error:
                fail("%s.%s: %s" % (name, parameter.name, error))
                continue
            check_range(fail, name, parameter, documented, live_class())
            for column in default_columns:
                if column not in row:
                    fail("%s.%s: no %s cell" % (name, parameter.name, column))
                    continue
                try:
                    value = parse_default(row[column], documented)
                except ValueError:
                    fail("%s.%s: default %r in column %s is not a value"
                         % (name, parameter.name, row[column], column))
                    continue
                live = live_class()
                if presets:
                    preset = presets[default_columns.index(column)]
                    getattr(live, "SetPresetTo" + preset)()
                    # A setting the preset does not use says so.
                    if hasattr(live, "GetPresetsUsingSetting"):
                        used = live.GetPresetsUsingSetting(parameter.name) & (1 << live.GetPreset())
                        says = row[column].strip().startswith(NOT_USED)
                        if used and says:
                            fail("%s.%s: the %s preset uses it, parameters.md says '%s'"
                                 % (name, parameter.name, preset, row[column]))
                        elif not used and not says:
                            fail("%s.%s: the %s preset does not use it: write '%s (%s)'"
                                 % (name, parameter.name, preset, NOT_USED, row[column]))
                actual = getattr(live, "Get" + parameter.name)()
                if not same(value, actual):
                    fail("%s.%s: parameters.md says %s (%s), the filter has %s"
                         % (name, parameter.name, show(value), column, show(actual)))
            # The header's initialiser is the constructor's preset (or the one default).
            constructor = default_columns[0]
            if presets:
                preset_of_constructor = live_class().GetPreset()
                constructor = default_columns[preset_of_constructor]
            if constructor in row:
                value = parse_default(row[constructor], documented)
                if not same(value, parameter.default):
                    fail("%s.%s: parameters.md says %s (%s), the header's default is %s"
                         % (name, parameter.name, show(value), constructor,
                            show(parameter.default)))
        for documented_name in table:
            if documented_name not in parameters:
                fail("%s: parameters.md documents %s, which the header does not set"
                     % (name, documented_name))
        check_proxy(fail, name, parameters, table, proxies.get(name, []), presets)
    print("checked %d parameters of %d filters against their headers, the wrapped filters and "
          "the ParaView proxies" % (rows, filters))
    return fail.messages


def check_range(fail, name, parameter, documented, live):
    where = "%s.%s" % (name, parameter.name)
    if parameter.kind == "bool":
        if documented[0] != "bool":
            fail("%s: a boolean, documented as %s (write on/off)" % (where, documented))
        return
    if parameter.range is not None:
        low, high = parameter.range
        if not (same(getattr(live, "Get%sMinValue" % parameter.name)(), low) and
                same(getattr(live, "Get%sMaxValue" % parameter.name)(), high)):
            fail("%s: the header was misread (range %s to %s)" % (where, low, high))
        if documented[0] == "range":
            if not (same(documented[1], low) and same(documented[2], high)):
                fail("%s: parameters.md says %s to %s, the header clamps to %s to %s"
                     % (where, documented[1], documented[2], low, high))
        elif documented[0] == "enum":
            values = [value for value, _ in documented[1]]
            if values != list(range(int(low), int(high) + 1)):
                fail("%s: parameters.md lists %s, the header clamps to %s to %s"
                     % (where, values, low, high))
        else:
            fail("%s: clamped to %s to %s, documented as %s" % (where, low, high, documented))
    elif parameter.kind in ("scalar", "vector") and documented[0] != "any":
        fail("%s: not clamped in the header, documented as %s (write any)" % (where, documented))


def check_proxy(fail, name, parameters, table, properties, presets):
    preset = xml_default_preset(properties)
    column = preset.lower() if preset else "default"
    for element in properties:
        parameter = element.get("command")[len("Set"):]
        where = "%s proxy property %s" % (name, element.get("name"))
        if parameter not in parameters or parameter not in table:
            fail("%s sets %s, which parameters.md does not document" % (where, parameter))
            continue
        row = table[parameter]
        documented = parse_range(row["range"])
        defaults = [number(v) for v in element.get("default_values", "").split()]
        if column not in row:
            fail("%s: parameters.md has no %s cell (the proxy's default)" % (where, column))
        else:
            override = proxy_override(row[column])
            value = parse_default(override if override is not None else row[column], documented)
            if not same(defaults if len(defaults) > 1 else defaults[0], value):
                fail("%s: default_values %s, parameters.md says %s (%s)"
                     % (where, defaults, show(value), column))
        for domain in element:
            if domain.tag in ("IntRangeDomain", "DoubleRangeDomain") and domain.get("min"):
                low = [number(v) for v in domain.get("min").split()]
                high = [number(v) for v in domain.get("max").split()]
                if documented[0] != "range" or not (
                        all(same(v, documented[1]) for v in low) and
                        all(same(v, documented[2]) for v in high)):
                    fail("%s: range %s to %s, parameters.md says %s"
                         % (where, low, high, row["range"]))
            elif domain.tag == "EnumerationDomain":
                entries = [(int(e.get("value")), e.get("text")) for e in domain.iter("Entry")]
                if documented[0] != "enum" or documented[1] != entries:
                    fail("%s: entries %s, parameters.md says %s" % (where, entries, row["range"]))
            elif domain.tag == "BooleanDomain" and documented[0] != "bool":
                fail("%s: a boolean, parameters.md says %s" % (where, row["range"]))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--source", required=True, help="the repository root")
    args = parser.parse_args()
    failures = check(os.path.abspath(args.source))
    print("check_parameters: %d failed" % len(failures))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
