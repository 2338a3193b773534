"""Writes the hostile-input corpus of the `polysmooth` command into a folder, with manifest.json:
for each file its class, its format and whether the command must refuse or accept it.

    /usr/bin/python3 Testing/CLI/make_hostile_corpus.py FOLDER

Every file is made here from a few lines of text or struct.pack (nothing binary is committed);
the random bytes come from a fixed seed. TestHostileInput.py runs the command on each.
"""
import base64
import json
import math
import os
import random
import struct
import sys

# A small valid surface: a 6 x 5 grid of points, slightly curved, split into triangles.
NX, NY = 6, 5


def grid():
    points = [(float(i), float(j), 0.05 * math.sin(i + 2 * j))
              for j in range(NY) for i in range(NX)]
    triangles = []
    for j in range(NY - 1):
        for i in range(NX - 1):
            a = j * NX + i
            triangles += [(a, a + 1, a + NX + 1), (a, a + NX + 1, a + NX)]
    return points, triangles


class Corpus:
    def __init__(self, folder):
        self.folder = folder
        self.entries = []
        os.makedirs(folder, exist_ok=True)

    def add(self, name, klass, expect, content, note="", reason=None):
        """reason: a text the refusal's message must hold (the check it fails, named)."""
        if isinstance(content, str):
            content = content.encode("latin-1")
        with open(os.path.join(self.folder, name), "wb") as stream:
            stream.write(content)
        entry = {"file": name, "class": klass, "expect": expect, "note": note}
        if reason:
            entry["reason"] = reason
        self.entries.append(entry)

    def finish(self):
        with open(os.path.join(self.folder, "manifest.json"), "w") as stream:
            json.dump(self.entries, stream, indent=1)


# --- PLY ---------------------------------------------------------------------------------------

TRIANGLE_LIST = "property list uchar int vertex_indices"


def ply_header(fmt, vertices, faces, vertex_props=None, face_prop=TRIANGLE_LIST, extra=""):
    vertex_props = vertex_props or ["property float x", "property float y", "property float z"]
    lines = ["ply", "format %s 1.0" % fmt, "comment hostile corpus", "element vertex %s" % vertices]
    lines += vertex_props
    if faces is not None:
        lines += ["element face %s" % faces, face_prop]
    if extra:
        lines.append(extra)
    lines.append("end_header")
    return "\n".join(lines) + "\n"


def ply_ascii(points, faces, header=None):
    text = header if header is not None else ply_header("ascii", len(points), len(faces))
    text += "".join("%r %r %r\n" % p for p in points)
    text += "".join("%d %s\n" % (len(f), " ".join(str(i) for i in f)) for f in faces)
    return text


def ply_binary(points, faces, big=False, header=None, count="B", index="i"):
    order = ">" if big else "<"
    fmt = "binary_big_endian" if big else "binary_little_endian"
    data = (header if header is not None else ply_header(fmt, len(points), len(faces))).encode()
    for p in points:
        data += struct.pack(order + "3f", *p)
    for f in faces:
        data += struct.pack(order + count, len(f))
        data += struct.pack(order + "%d%s" % (len(f), index), *f)
    return data


# --- STL ---------------------------------------------------------------------------------------

def stl_ascii(points, triangles):
    text = "solid corpus\n"
    for t in triangles:
        text += " facet normal 0 0 1\n  outer loop\n"
        text += "".join("   vertex %r %r %r\n" % points[i] for i in t)
        text += "  endloop\n endfacet\n"
    return text + "endsolid corpus\n"


def stl_binary(points, triangles, declared=None):
    data = b"corpus binary STL".ljust(80, b" ")
    data += struct.pack("<I", len(triangles) if declared is None else declared)
    for t in triangles:
        data += struct.pack("<3f", 0, 0, 1)
        for i in t:
            data += struct.pack("<3f", *points[i])
        data += b"\0\0"
    return data


# --- OBJ, legacy VTK, VTP ----------------------------------------------------------------------

def obj(points, faces):
    text = "# corpus\n" + "".join("v %r %r %r\n" % p for p in points)
    return text + "".join("f %s\n" % " ".join(str(i + 1) for i in f) for f in faces)


def vtk_ascii(points, faces, points_line=None, polygons_line=None):
    size = sum(len(f) + 1 for f in faces)
    text = "# vtk DataFile Version 4.2\ncorpus\nASCII\nDATASET POLYDATA\n"
    text += (points_line or "POINTS %d float" % len(points)) + "\n"
    text += "".join("%r %r %r\n" % p for p in points)
    text += (polygons_line or "POLYGONS %d %d" % (len(faces), size)) + "\n"
    text += "".join("%d %s\n" % (len(f), " ".join(str(i) for i in f)) for f in faces)
    return text


def vtk_binary(points, faces):
    size = sum(len(f) + 1 for f in faces)
    data = b"# vtk DataFile Version 4.2\ncorpus\nBINARY\nDATASET POLYDATA\n"
    data += b"POINTS %d float\n" % len(points)
    for p in points:
        data += struct.pack(">3f", *p)
    data += b"\nPOLYGONS %d %d\n" % (len(faces), size)
    for f in faces:
        data += struct.pack(">%di" % (len(f) + 1), len(f), *f)
    return data + b"\n"


def vtp_ascii(points, faces, n_points=None, n_polys=None, coordinates=None):
    offsets, connectivity = [], []
    for f in faces:
        connectivity += list(f)
        offsets.append(len(connectivity))
    coordinates = coordinates or " ".join("%r %r %r" % p for p in points)
    return ('<?xml version="1.0"?>\n'
            '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n'
            ' <PolyData>\n'
            '  <Piece NumberOfPoints="%s" NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0" '
            'NumberOfPolys="%s">\n'
            '   <Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">%s'
            '</DataArray></Points>\n'
            '   <Polys>\n'
            '    <DataArray type="Int64" Name="connectivity" format="ascii">%s</DataArray>\n'
            '    <DataArray type="Int64" Name="offsets" format="ascii">%s</DataArray>\n'
            '   </Polys>\n'
            '  </Piece>\n'
            ' </PolyData>\n'
            '</VTKFile>\n') % (
                len(points) if n_points is None else n_points,
                len(faces) if n_polys is None else n_polys, coordinates,
                " ".join(str(i) for i in connectivity), " ".join(str(i) for i in offsets))


def vtp_binary(points, faces):
    """Inline binary (base64) data, uncompressed, as VTK writes it with SetDataModeToBinary."""
    def array(kind, count_components, raw, name=""):
        block = struct.pack("<Q", len(raw)) + raw
        return ('<DataArray type="%s" %s%s format="binary">%s</DataArray>' % (
            kind, ('Name="%s" ' % name) if name else "",
            ('NumberOfComponents="%d"' % count_components) if count_components else "",
            base64.b64encode(block).decode()))
    offsets, connectivity = [], []
    for f in faces:
        connectivity += list(f)
        offsets.append(len(connectivity))
    xyz = b"".join(struct.pack("<3f", *p) for p in points)
    return ('<?xml version="1.0"?>\n'
            '<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n'
            ' <PolyData>\n  <Piece NumberOfPoints="%d" NumberOfPolys="%d">\n'
            '   <Points>%s</Points>\n   <Polys>%s%s</Polys>\n  </Piece>\n </PolyData>\n'
            '</VTKFile>\n') % (
                len(points), len(faces), array("Float32", 3, xyz),
                array("Int64", 0, struct.pack("<%dq" % len(connectivity), *connectivity),
                      "connectivity"),
                array("Int64", 0, struct.pack("<%dq" % len(offsets), *offsets), "offsets"))


# --- Legacy grids, compressed VTP (the checks of cell sizes, DIMENSIONS and zlib headers) ------

# Every cell type with a fixed number of points, by VTK's numbers.
FIXED_SIZES = {1: 1, 3: 2, 5: 3, 8: 4, 9: 4, 10: 4, 11: 8, 12: 8, 13: 6, 14: 5, 15: 10, 16: 12,
               21: 3, 22: 6, 23: 8, 24: 10, 25: 20, 26: 15, 27: 13, 28: 9, 29: 27, 30: 6,
               31: 12, 32: 18, 33: 24, 34: 7, 35: 4, 37: 19}
# The variable ones: a size that is not one of theirs.
BAD_VARIABLE_SIZES = {2: 0, 4: 1, 6: 2, 7: 2, 36: 5, 68: 1, 69: 5, 70: 5, 75: 1, 76: 8, 77: 6}


def vtk_grid(points, cells, version="4.2", types=True):
    """A legacy unstructured grid (ASCII) of cells given as (type, ids)."""
    text = "# vtk DataFile Version %s\ncorpus\nASCII\nDATASET UNSTRUCTURED_GRID\n" % version
    text += "POINTS %d float\n" % len(points) + "".join("%r %r %r\n" % p for p in points)
    size = sum(len(ids) + 1 for _, ids in cells)
    text += "CELLS %d %d\n" % (len(cells), size)
    text += "".join("%d %s\n" % (len(ids), " ".join(str(i) for i in ids)) for _, ids in cells)
    if types:
        text += "CELL_TYPES %d\n" % len(cells) + "".join("%d\n" % t for t, _ in cells)
    return text


def vtk_structured(dims, points):
    text = "# vtk DataFile Version 4.2\ncorpus\nASCII\nDATASET STRUCTURED_GRID\n"
    text += "DIMENSIONS %d %d %d\n" % dims
    return text + "POINTS %d float\n" % len(points) + "".join("%r %r %r\n" % p for p in points)


def vtk_rectilinear(dims, coordinates):
    text = "# vtk DataFile Version 4.2\ncorpus\nASCII\nDATASET RECTILINEAR_GRID\n"
    text += "DIMENSIONS %d %d %d\n" % dims
    for axis, values in zip("XYZ", coordinates):
        text += "%s_COORDINATES %d float\n%s\n" % (axis, len(values),
                                                     " ".join("%r" % v for v in values))
    return text


def vtp_compressed(points, faces, appended=False, header=None, word="Q"):
    """zlib-compressed binary VTP, inline (base64) or appended raw, with VTK's block headers
    (nblocks, block size, last block size, compressed sizes). header(name, words) may change
    an array's header words before they are written."""
    import zlib
    offsets, connectivity = [], []
    for f in faces:
        connectivity += list(f)
        offsets.append(len(connectivity))
    arrays = [("Points", "Float32", 3, b"".join(struct.pack("<3f", *p) for p in points)),
              ("connectivity", "Int64", 1, struct.pack("<%dq" % len(connectivity), *connectivity)),
              ("offsets", "Int64", 1, struct.pack("<%dq" % len(offsets), *offsets))]
    block = 32768
    tags, blob = {}, b""
    for name, kind, components, raw in arrays:
        chunks = [raw[k:k + block] for k in range(0, len(raw), block)] or [b""]
        packed = [zlib.compress(c) for c in chunks]
        words = [len(chunks), block, len(chunks[-1]) % block] + [len(c) for c in packed]
        if header:
            words = header(name, words)
        head = struct.pack("<%d%s" % (len(words), word), *words)
        data = b"".join(packed)
        attributes = 'type="%s" Name="%s" NumberOfComponents="%d"' % (kind, name, components)
        if appended:
            tags[name] = '<DataArray %s format="appended" offset="%d"/>' % (attributes, len(blob))
            blob += head + data
        else:
            tags[name] = '<DataArray %s format="binary">%s%s</DataArray>' % (
                attributes, base64.b64encode(head).decode(), base64.b64encode(data).decode())
    text = ('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="1.0" '
            'byte_order="LittleEndian" header_type="%s" compressor="vtkZLibDataCompressor">\n'
            ' <PolyData>\n  <Piece NumberOfPoints="%d" NumberOfPolys="%d">\n'
            '   <Points>%s</Points>\n   <Polys>%s%s</Polys>\n  </Piece>\n </PolyData>\n') % (
                "UInt64" if word == "Q" else "UInt32", len(points), len(faces), tags["Points"],
                tags["connectivity"], tags["offsets"])
    data = text.encode()
    if appended:
        data += b' <AppendedData encoding="raw">\n  _' + blob + b"\n </AppendedData>\n"
    return data + b"</VTKFile>\n"


def add_reliability_cases(corpus, points, triangles):
    """The checks before VTK's filters: cell sizes of every type, DIMENSIONS against the points
    or coordinates, compression headers, the XML type, data past the counts, clear messages."""
    n = len(points)
    ids = list(range(n))
    klass = "wrong cell sizes"
    for cell_type, size in sorted(FIXED_SIZES.items()):
        for bad in (size - 1, size + 1):
            corpus.add("grid_type%d_%d_ids.vtk" % (cell_type, bad), klass, "refuse",
                       vtk_grid(points, [(5, triangles[0]), (cell_type, ids[:bad])]),
                       "a cell of type %d with %d ids (it has %d)" % (cell_type, bad, size),
                       reason="it needs")
    for cell_type, bad in sorted(BAD_VARIABLE_SIZES.items()):
        corpus.add("grid_type%d_%d_ids.vtk" % (cell_type, bad), klass, "refuse",
                   vtk_grid(points, [(5, triangles[0]), (cell_type, ids[:bad])]),
                   reason="it needs")
    # The same in the version 5 layout (offsets and connectivity).
    text = ("# vtk DataFile Version 5.1\ncorpus\nASCII\nDATASET UNSTRUCTURED_GRID\n"
            "POINTS %d float\n" % n + "".join("%r %r %r\n" % p for p in points) +
            "CELLS 3 8\nOFFSETS vtktypeint64\n0 3 8\nCONNECTIVITY vtktypeint64\n"
            "0 1 7 2 3 4 5 6\nCELL_TYPES 2\n5\n22\n")
    corpus.add("grid_v5_quadratic_triangle_5_ids.vtk", klass, "refuse", text, reason="it needs")
    corpus.add("grid_polyhedron_bad_faces.vtk", klass, "refuse",
               vtk_grid(points, [(5, triangles[0]), (42, [9, 4, 0, 1, 2])]),
               "a polyhedron whose face stream declares 9 faces in 5 values",
               reason="polyhedron")
    corpus.add("grid_parametric_type.vtk", klass, "refuse",
               vtk_grid(points, [(5, triangles[0]), (52, ids[:4])]),
               "a cell type VTK cannot instantiate", reason="does not read")
    # Valid higher-order surface cells: accepted, their surface linear.
    quadratic = [(22, (0, 2, 12, 1, 7, 6)), (22, (2, 14, 12, 8, 13, 7)),
                 (23, (2, 4, 16, 14, 3, 10, 15, 8)), (28, (12, 14, 26, 24, 13, 20, 25, 18, 19))]
    corpus.add("valid_quadratic_grid.vtk", "valid", "accept", vtk_grid(points, quadratic))
    corpus.add("valid_lagrange_grid.vtk", "valid", "accept",
               vtk_grid(points, [(69, (0, 2, 12, 1, 7, 6)), (70, (2, 4, 16, 14, 3, 10, 15, 8, 9))]))

    klass = "grids against DIMENSIONS"
    corpus.add("grid_no_cell_types.vtk", klass, "refuse",
               vtk_grid(points, [(5, t) for t in triangles], types=False), reason="CELL_TYPES")
    text = vtk_grid(points, [(5, t) for t in triangles])
    corpus.add("grid_too_few_cell_types.vtk", klass, "refuse",
               text.replace("CELL_TYPES %d\n" % len(triangles),
                            "CELL_TYPES %d\n" % (len(triangles) - 1)).rsplit("5\n", 1)[0],
               reason="CELL_TYPES")
    corpus.add("structured_too_few_points.vtk", klass, "refuse",
               vtk_structured((300, 300, 1), points[:3]), "DIMENSIONS 300 300 1, 3 points",
               reason="DIMENSIONS")
    corpus.add("structured_too_many_points.vtk", klass, "refuse",
               vtk_structured((NX, NY - 1, 1), points), reason="DIMENSIONS")
    corpus.add("valid_structured.vtk", "valid", "accept", vtk_structured((NX, NY, 1), points))
    xs, ys = [float(i) for i in range(NX)], [float(j) for j in range(NY)]
    corpus.add("rectilinear_too_few_x.vtk", klass, "refuse",
               vtk_rectilinear((NX, NY, 1), (xs[:2], ys, [0.0])), reason="X_COORDINATES")
    corpus.add("rectilinear_too_few_y.vtk", klass, "refuse",
               vtk_rectilinear((NX, NY, 1), (xs, ys[:3], [0.0])), reason="Y_COORDINATES")
    corpus.add("rectilinear_nan.vtk", "non-finite coordinates", "refuse",
               vtk_rectilinear((NX, NY, 1), (xs[:-1] + [float("nan")], ys, [0.0])),
               reason="not finite")
    corpus.add("nan_binary_points.vtk", "non-finite coordinates", "refuse",
               vtk_binary([(float("nan"), 0.0, 0.0)] + points[1:], triangles),
               reason="not finite")
    corpus.add("valid_rectilinear.vtk", "valid", "accept",
               vtk_rectilinear((NX, NY, 1), (xs, ys, [0.0])))
    image = "# vtk DataFile Version 3.0\ncorpus\nASCII\nDATASET STRUCTURED_POINTS\n"
    corpus.add("image_nan_spacing.vtk", "non-finite coordinates", "refuse",
               image + "DIMENSIONS 6 5 1\nORIGIN 0 0 0\nSPACING 1 nan 1\n", reason="finite")
    corpus.add("short_point_data.vtk", klass, "refuse",
               vtk_ascii(points, triangles) + "POINT_DATA 5\nSCALARS s float 1\n"
               "LOOKUP_TABLE default\n0 1 2 3 4\n", "5 values for 30 points")
    corpus.add("short_field_cell_data.vtk", klass, "refuse",
               vtk_ascii(points, triangles) + "CELL_DATA %d\nFIELD FieldData 1\n"
               "w 1 2 float\n0.5 0.25\n" % len(triangles),
               "a cell data array of 2 values for 40 cells, which VTK's reader takes",
               reason="cell data array")

    klass = "clear messages"
    corpus.add("unknown_dataset.vtk", klass, "refuse",
               vtk_ascii(points, triangles).replace("POLYDATA", "HYPERCUBE"),
               reason="unknown dataset type")
    corpus.add("fewer_points_than_declared.vtk", klass, "refuse",
               vtk_ascii(points[:-1], triangles, points_line="POINTS %d float" % n),
               reason="fewer values than declared")
    corpus.add("more_points_than_declared.vtk", klass, "refuse",
               vtk_ascii(points, triangles, points_line="POINTS %d float" % (n - 1)),
               reason="more values than it declares")
    grid_text = vtk_grid(points, [(5, t) for t in triangles])
    corpus.add("keyword_prefix.vtk", klass, "refuse",
               grid_text.replace("CELLS %d" % len(triangles), "CELLSX %d" % len(triangles)),
               "a word VTK's reader takes for CELLS", reason="is not a keyword")
    corpus.add("fractional_cell_type.vtk", klass, "refuse",
               grid_text.replace("CELL_TYPES %d\n5\n" % len(triangles),
                                 "CELL_TYPES %d\n5.5\n" % len(triangles)),
               "a cell type of 5.5, which VTK's reader fails on (and leaks)",
               reason="not a whole number")
    corpus.add("unknown_keyword.vtk", klass, "refuse",
               vtk_ascii(points, triangles) + "WIBBLE 3\n1 2 3\n",
               "a keyword neither VTK nor polysmooth knows", reason="unknown keyword")
    corpus.add("unknown_data_type.vtk", klass, "refuse",
               vtk_ascii(points, triangles, points_line="POINTS %d floaty" % n),
               reason="unknown data type")
    corpus.add("unstructured_type.vtp", klass, "refuse",
               vtp_ascii(points, triangles).replace('type="PolyData"', 'type="UnstructuredGrid"'),
               "a VTKFile type that is not PolyData around PolyData", reason="not VTK XML PolyData")
    corpus.add("data_past_counts.ply", klass, "refuse",
               ply_ascii(points, triangles, ply_header("ascii", n, len(triangles) - 2)),
               "two faces beyond the declared count", reason="past the declared counts")
    corpus.add("data_past_counts_le.ply", klass, "refuse",
               ply_binary(points, triangles, header=ply_header("binary_little_endian", n,
                                                               len(triangles) - 2)),
               reason="past the declared counts")

    klass = "compression headers"
    corpus.add("valid_zlib.vtp", "valid", "accept", vtp_compressed(points, triangles))
    corpus.add("valid_zlib_uint32.vtp", "valid", "accept",
               vtp_compressed(points, triangles, word="I"))
    corpus.add("valid_zlib_appended.vtp", "valid", "accept",
               vtp_compressed(points, triangles, appended=True))

    def corrupt(target, changes):
        def change(name, words):
            if name == target:
                words = list(words)
                for index, value in changes:
                    words[index] = value
            return words
        return change
    for label, target, changes, reason in (
            ("blocks", "Points", [(0, 0x7fffffff)], "compression header"),
            ("blocks_huge", "connectivity", [(0, 2 ** 62)], "compression header"),
            ("block_size", "Points", [(1, 2 ** 40), (2, 0)], "compression header"),
            ("connectivity_block_size", "connectivity", [(1, 2 ** 36), (2, 0)],
             "compression header"),
            ("last_block", "offsets", [(2, 2 ** 40)], "compression header"),
            ("compressed_size", "Points", [(3, 2 ** 40)], "compressed bytes")):
        for appended in (False, True):
            corpus.add("zlib_%s%s.vtp" % (label, "_appended" if appended else ""), klass,
                       "refuse", vtp_compressed(points, triangles, appended=appended,
                                                header=corrupt(target, changes)),
                       reason=reason)
    offsets = [3 * (k + 1) for k in range(len(triangles))]
    binary = vtp_binary(points, triangles)
    raw = struct.pack("<%dq" % len(offsets), *offsets)
    bad = struct.pack("<%dq" % len(offsets), *(offsets[:-1] + [2 ** 40]))
    encoded = base64.b64encode(struct.pack("<Q", len(raw)) + raw).decode()
    corpus.add("huge_offset_binary.vtp", "huge counts", "refuse",
               binary.replace(encoded, base64.b64encode(struct.pack("<Q", len(bad)) + bad)
                              .decode()), "the last offset 2^40 in binary", reason="offsets")


def make(folder):
    """Writes the corpus into folder; returns the manifest's entries."""
    corpus = Corpus(folder)
    points, triangles = grid()
    quads = [(j * NX + i, j * NX + i + 1, (j + 1) * NX + i + 1, (j + 1) * NX + i)
             for j in range(NY - 1) for i in range(NX - 1)]
    n = len(points)
    random.seed(19)

    # Valid files (the control group): accepted.
    corpus.add("valid_ascii.ply", "valid", "accept", ply_ascii(points, triangles))
    corpus.add("valid_le.ply", "valid", "accept", ply_binary(points, triangles))
    corpus.add("valid_be.ply", "valid", "accept", ply_binary(points, triangles, big=True))
    extra_header = ply_header("binary_little_endian", n, len(triangles),
                              vertex_props=["property double x", "property uchar flag",
                                            "property double y", "property list uchar float junk",
                                            "property double z"],
                              face_prop="property list uint uint vertex_index\nproperty short tag",
                              extra="element edge 2\nproperty int vertex1\nproperty int vertex2")
    data = extra_header.encode()
    for p in points:
        data += struct.pack("<dBdBffd", p[0], 7, p[1], 2, 0.5, 0.25, p[2])
    for t in triangles:
        data += struct.pack("<I3Ih", 3, *t, -1)
    data += struct.pack("<4i", 0, 1, 1, 2)
    corpus.add("valid_other_props.ply", "valid", "accept", data,
               "double x/y/z, uint counts, skipped properties, lists and elements")
    corpus.add("valid_quads.ply", "valid", "accept", ply_ascii(points, quads))
    corpus.add("valid_underflow.ply", "valid", "accept",
               ply_ascii(points, triangles).replace("%r %r %r\n" % points[0], "0 1e-400 0\n", 1),
               "a coordinate below the smallest double: 0")
    corpus.add("valid_ascii.stl", "valid", "accept", stl_ascii(points, triangles))
    corpus.add("valid_binary.stl", "valid", "accept", stl_binary(points, triangles))
    text = "# forms\n" + "".join("v %r %r %r\n" % p for p in points) + "vt 0 0\nvn 0 0 1\n"
    for k, t in enumerate(triangles):
        if k % 3 == 0:
            text += "f %d/1 %d/1 %d/1\n" % tuple(i + 1 for i in t)
        elif k % 3 == 1:
            text += "f %d//1 %d//1 %d//1\n" % tuple(i + 1 for i in t)
        else:
            text += "f %d/1/1 %d %d\n" % tuple(i - n for i in t)  # negative: relative
    corpus.add("valid_forms.obj", "valid", "accept", text, "v/vt, v//vn, v/vt/vn, negative indices")
    corpus.add("valid_ascii.vtk", "valid", "accept", vtk_ascii(points, triangles))
    corpus.add("valid_binary.vtk", "valid", "accept", vtk_binary(points, triangles))
    corpus.add("valid_ascii.vtp", "valid", "accept", vtp_ascii(points, triangles))
    corpus.add("valid_binary.vtp", "valid", "accept", vtp_binary(points, triangles))

    # A valid PLY with one face of 5000 vertices (a disc fan around it would not be needed):
    # accepted, however the smoothing treats it.
    ring = [(math.cos(2 * math.pi * k / 5000), math.sin(2 * math.pi * k / 5000), 0.0)
            for k in range(5000)]
    corpus.add("big_face_ascii.ply", "5000-vertex face", "accept",
               ply_ascii(ring, [tuple(range(5000))],
                         ply_header("ascii", 5000, 1,
                                    face_prop="property list ushort int vertex_indices")))
    corpus.add("big_face_le.ply", "5000-vertex face", "accept",
               ply_binary(ring, [tuple(range(5000))],
                          header=ply_header("binary_little_endian", 5000, 1,
                                            face_prop="property list ushort int vertex_indices"),
                          count="H"))

    # Truncated files: cut inside the data.
    def cut(content, fraction):
        return content[:int(len(content) * fraction)]
    corpus.add("truncated_ascii.ply", "truncated", "refuse", cut(ply_ascii(points, triangles), 0.6))
    corpus.add("truncated_le.ply", "truncated", "refuse", cut(ply_binary(points, triangles), 0.6))
    corpus.add("truncated_in_vertices.ply", "truncated", "refuse",
               cut(ply_binary(points, triangles, big=True), 0.25))
    corpus.add("truncated_ascii.stl", "truncated", "refuse", cut(stl_ascii(points, triangles), 0.5))
    corpus.add("truncated_binary.stl", "truncated", "refuse",
               cut(stl_binary(points, triangles), 0.5))
    text = obj(points, triangles)
    corpus.add("truncated_in_vertex.obj", "truncated", "refuse",
               text[:text.index("v %r %r %r\n" % points[10])] + "v 1.5 2",
               "cut inside vertex 11")
    corpus.add("truncated_in_face.obj", "truncated", "refuse", text.rstrip("\n").rsplit(" ", 1)[0],
               "the last face cut to two vertices")
    corpus.add("truncated_ascii.vtk", "truncated", "refuse", cut(vtk_ascii(points, triangles), 0.5))
    corpus.add("truncated_binary.vtk", "truncated", "refuse",
               cut(vtk_binary(points, triangles), 0.6))
    corpus.add("truncated_ascii.vtp", "truncated", "refuse", cut(vtp_ascii(points, triangles), 0.5))
    corpus.add("truncated_binary.vtp", "truncated", "refuse",
               cut(vtp_binary(points, triangles), 0.7))

    # Bad headers.
    body = ply_ascii(points, triangles)
    corpus.add("no_end_header.ply", "bad header", "refuse", body.replace("end_header\n", ""))
    corpus.add("no_end_header_binary.ply", "bad header", "refuse",
               ply_binary(points, triangles).replace(b"end_header\n", b""))
    corpus.add("no_xyz.ply", "bad header", "refuse",
               ply_ascii(points, triangles, ply_header("ascii", n, len(triangles), vertex_props=[
                   "property float a", "property float b", "property float c"])))
    corpus.add("no_format.ply", "bad header", "refuse", body.replace("format ascii 1.0\n", ""))
    corpus.add("unknown_format.ply", "bad header", "refuse", body.replace("ascii 1.0", "utf9 1.0"))
    corpus.add("bad_count.ply", "bad header", "refuse", body.replace("element vertex %d" % n,
                                                                     "element vertex thirty"))
    corpus.add("negative_count.ply", "bad header", "refuse", body.replace("element vertex %d" % n,
                                                                          "element vertex -30"))
    corpus.add("infinite_count.ply", "bad header", "refuse", body.replace("element vertex %d" % n,
                                                                          "element vertex 1e999"))
    corpus.add("float_list_count.ply", "bad header", "refuse",
               body.replace("list uchar int", "list float int"))
    corpus.add("unknown_type.ply", "bad header", "refuse", body.replace("float x", "quad x"))
    corpus.add("bad_first_line.vtk", "bad header", "refuse",
               vtk_ascii(points, triangles).replace("# vtk DataFile Version 4.2", "# vtk"))
    corpus.add("bad_mode.vtk", "bad header", "refuse",
               vtk_ascii(points, triangles).replace("ASCII", "BINARYISH"))
    corpus.add("bad_points_type.vtk", "bad header", "refuse",
               vtk_ascii(points, triangles, points_line="POINTS %d quaternion" % n))
    corpus.add("bad_count.vtp", "bad header", "refuse",
               vtp_ascii(points, triangles, n_points="lots"))
    corpus.add("negative_count.vtp", "bad header", "refuse",
               vtp_ascii(points, triangles, n_points=-5))
    corpus.add("no_vtkfile.vtp", "bad header", "refuse",
               vtp_ascii(points, triangles).replace("VTKFile", "VTKFiel"))
    corpus.add("bad_vertex.obj", "bad header", "refuse",
               obj(points, triangles).replace("v %r %r %r\n" % points[0], "v x 0 0\n", 1),
               "a vertex line whose first number is 'x'")
    corpus.add("bad_facet.stl", "bad header", "refuse",
               stl_ascii(points, triangles).replace("outer loop", "outer ring", 1))
    corpus.add("header_only.ply", "bad header", "refuse", ply_header("ascii", n, len(triangles)),
               "a header without data")

    # Point ids out of range, negative, huge (2^60).
    big = 2 ** 60
    for label, bad in (("out_of_range", n), ("negative", -1), ("huge", big)):
        klass = {"out_of_range": "ids out of range", "negative": "negative ids",
                 "huge": "huge ids (2^60)"}[label]
        faces = list(triangles)
        faces[3] = (faces[3][0], bad, faces[3][2])
        corpus.add("%s_ids_ascii.ply" % label, klass, "refuse", ply_ascii(points, faces))
        if label != "negative":  # OBJ's negative ids are relative: see below
            corpus.add("%s_ids.obj" % label, klass, "refuse", obj(points, faces))
        corpus.add("%s_ids.vtk" % label, klass, "refuse", vtk_ascii(points, faces))
        corpus.add("%s_ids.vtp" % label, klass, "refuse", vtp_ascii(points, faces))
        if label != "huge":
            corpus.add("%s_ids_le.ply" % label, klass, "refuse", ply_binary(points, faces))
    faces = list(triangles)
    faces[0] = (0, 4000000000, 2)
    corpus.add("huge_ids_uint.ply", "huge ids (2^60)", "refuse",
               ply_binary(points, faces, header=ply_header(
                   "binary_little_endian", n, len(faces),
                   face_prop="property list uchar uint vertex_indices"), index="I"),
               "a uint index of 4e9")
    faces[0] = (0, float(big), 2)
    corpus.add("huge_ids_double.ply", "huge ids (2^60)", "refuse",
               ply_binary(points, faces, header=ply_header(
                   "binary_little_endian", n, len(faces),
                   face_prop="property list uchar double vertex_indices"), index="d"),
               "a double index of 2^60")
    faces[0] = (0, 1.5, 2)
    corpus.add("fractional_ids_double.ply", "ids out of range", "refuse",
               ply_binary(points, faces, header=ply_header(
                   "binary_little_endian", n, len(faces),
                   face_prop="property list uchar double vertex_indices"), index="d"),
               "a double index of 1.5")
    corpus.add("negative_ids_relative.obj", "negative ids", "refuse",
               obj(points, triangles) + "f -1 -2 -%d\n" % (n + 5), "relative index before vertex 1")
    corpus.add("zero_id.obj", "ids out of range", "refuse", obj(points, triangles) + "f 0 1 2\n")

    # Faces of fewer than 3 points.
    for size in (2, 1, 0):
        faces = list(triangles)
        faces[5] = faces[5][:size]
        corpus.add("face_of_%d_ascii.ply" % size, "faces of <3 points", "refuse",
                   ply_ascii(points, faces))
    faces = list(triangles)
    faces[5] = faces[5][:2]
    corpus.add("face_of_2_le.ply", "faces of <3 points", "refuse", ply_binary(points, faces))
    corpus.add("face_of_2.obj", "faces of <3 points", "refuse", obj(points, faces))
    corpus.add("face_of_2.vtk", "faces of <3 points", "refuse", vtk_ascii(points, faces))
    corpus.add("face_of_2.vtp", "faces of <3 points", "refuse", vtp_ascii(points, faces))
    corpus.add("facet_of_2.stl", "faces of <3 points", "refuse",
               stl_ascii(points, triangles).replace(
                   "   vertex %r %r %r\n" % points[triangles[0][2]], "", 1))
    negative = ply_header("binary_little_endian", n, len(triangles),
                          face_prop="property list char int vertex_indices").encode()
    negative += b"".join(struct.pack("<3f", *p) for p in points)
    negative += b"".join(struct.pack("<b3i", -3 if k == 2 else 3, *t)
                         for k, t in enumerate(triangles))
    corpus.add("negative_face_count.ply", "faces of <3 points", "refuse", negative,
               "a signed face count of -3")

    # Huge counts: headers far beyond the data.
    corpus.add("huge_empty_element.ply", "huge counts", "accept",
               ply_ascii(points, triangles, ply_header("ascii", n, len(triangles),
                                                       extra="element nothing 1000000000000000")),
               "an element of 10^15 items without properties: no data, no time")
    corpus.add("huge_vertex_count.ply", "huge counts", "refuse",
               ply_binary(points, triangles, header=ply_header("binary_little_endian", 2 ** 40,
                                                                 len(triangles))))
    corpus.add("huge_face_count_ascii.ply", "huge counts", "refuse",
               ply_ascii(points, triangles, ply_header("ascii", n, 10 ** 15)))
    huge_list = ply_header("binary_little_endian", n, 1,
                           face_prop="property list uint int vertex_indices").encode()
    huge_list += b"".join(struct.pack("<3f", *p) for p in points)
    huge_list += struct.pack("<I3i", 4000000000, 0, 1, 2)
    corpus.add("huge_list_count.ply", "huge counts", "refuse", huge_list, "a face of 4e9 indices")
    corpus.add("huge_count_binary.stl", "huge counts", "refuse",
               stl_binary(points, triangles, declared=4000000000))
    corpus.add("huge_points.vtk", "huge counts", "refuse",
               vtk_ascii(points, triangles, points_line="POINTS 1000000000000 float"))
    corpus.add("huge_polygons.vtk", "huge counts", "refuse",
               vtk_ascii(points, triangles, polygons_line="POLYGONS 100000000000 400000000000"))
    binary_huge = vtk_binary(points, triangles).replace(b"POINTS %d float" % n,
                                                        b"POINTS 5000000000 float")
    corpus.add("huge_points_binary.vtk", "huge counts", "refuse", binary_huge)
    corpus.add("huge_points.vtp", "huge counts", "refuse",
               vtp_ascii(points, triangles, n_points=10 ** 12))
    corpus.add("huge_polys.vtp", "huge counts", "refuse",
               vtp_ascii(points, triangles, n_polys=10 ** 12))

    # Legacy cell streams (before version 5) whose counts of points do not add up, whose VTK
    # reader would read past its buffer.
    legacy = vtk_ascii(points, triangles)
    size = 4 * len(triangles)
    corpus.add("cell_size_beyond.vtk", "huge counts", "refuse",
               legacy.replace("\n3 %d %d %d\n" % triangles[0],
                              "\n300 %d %d %d\n" % triangles[0], 1),
               "a polygon declaring 300 points in POLYGONS")
    corpus.add("cell_size_negative.vtk", "faces of <3 points", "refuse",
               legacy.replace("\n3 %d %d %d\n" % triangles[0], "\n-3 %d %d %d\n" % triangles[0], 1))
    corpus.add("cell_count_mismatch.vtk", "bad header", "refuse",
               legacy.replace("POLYGONS %d %d" % (len(triangles), size),
                              "POLYGONS %d %d" % (len(triangles) + 5, size)))
    grid_text = ("# vtk DataFile Version 4.2\ncorpus\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                 "POINTS %d float\n" % n + "".join("%r %r %r\n" % p for p in points))
    corpus.add("valid_grid.vtk", "valid", "accept",
               grid_text + "CELLS %d %d\n" % (len(triangles), size)
               + "".join("3 %d %d %d\n" % t for t in triangles)
               + "CELL_TYPES %d\n" % len(triangles) + "5\n" * len(triangles))
    corpus.add("grid_cell_size_beyond.vtk", "huge counts", "refuse",
               grid_text + "CELLS 1 4\n1000 0 1 2\nCELL_TYPES 1\n5\n")
    corpus.add("grid_unknown_type.vtk", "bad header", "refuse",
               grid_text + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n250\n")
    image = "# vtk DataFile Version 3.0\ncorpus\nASCII\nDATASET STRUCTURED_POINTS\n"
    corpus.add("huge_image.vtk", "huge counts", "refuse",
               image + "DIMENSIONS 1000 1000 1000\nORIGIN 0 0 0\nSPACING 1 1 1\n",
               "10^9 voxels declared in a few bytes")
    corpus.add("huge_dimensions.vtk", "huge counts", "refuse",
               image + "DIMENSIONS 100000 100000 100000\nORIGIN 0 0 0\nSPACING 1 1 1\n")
    corpus.add("huge_scalar_components.vtk", "huge counts", "refuse",
               legacy + "POINT_DATA %d\nSCALARS s float 1000000000\nLOOKUP_TABLE default\n0\n" % n)
    # VTP arrays declaring more than the file holds; offsets far beyond the connectivity (VTK's
    # reader aborts on them: polysmooth's last resort turns that into a refusal).
    vtp = vtp_ascii(points, triangles)
    corpus.add("huge_components.vtp", "huge counts", "refuse",
               vtp.replace('NumberOfComponents="3"', 'NumberOfComponents="1000000000"'))
    corpus.add("huge_field_tuples.vtp", "huge counts", "refuse",
               vtp.replace("<PolyData>\n", '<PolyData>\n<FieldData><DataArray type="Float32" '
                           'Name="f" NumberOfTuples="100000000000" format="ascii">1</DataArray>'
                           "</FieldData>\n"))
    offsets = " ".join(str(3 * (k + 1)) for k in range(len(triangles)))
    corpus.add("huge_offset.vtp", "huge counts", "refuse",
               vtp.replace(offsets, offsets.rsplit(" ", 1)[0] + " " + str(2 ** 40)))
    corpus.add("decreasing_offsets.vtp", "bad header", "refuse",
               vtp.replace(offsets, "6 3 " + offsets.split(" ", 2)[2]))

    # Non-finite coordinates.
    bad_points = list(points)
    bad_points[7] = (float("nan"), 0.0, 0.0)
    inf_points = list(points)
    inf_points[7] = (0.0, float("inf"), 0.0)
    corpus.add("nan_ascii.ply", "non-finite coordinates", "refuse",
               ply_ascii(bad_points, triangles))
    corpus.add("inf_le.ply", "non-finite coordinates", "refuse", ply_binary(inf_points, triangles))
    corpus.add("overflow_ascii.ply", "non-finite coordinates", "refuse",
               ply_ascii(points, triangles).replace("%r %r %r\n" % points[7], "1e999 0 0\n", 1))
    corpus.add("nan_binary.stl", "non-finite coordinates", "refuse",
               stl_binary(bad_points, triangles))
    corpus.add("inf_ascii.stl", "non-finite coordinates", "refuse",
               stl_ascii(inf_points, triangles))
    corpus.add("nan.obj", "non-finite coordinates", "refuse", obj(bad_points, triangles))
    corpus.add("nan.vtk", "non-finite coordinates", "refuse", vtk_ascii(bad_points, triangles))
    corpus.add("nan.vtp", "non-finite coordinates", "refuse", vtp_ascii(bad_points, triangles))

    # Random bytes, bare and behind a valid-looking first line.
    for extension in (".ply", ".stl", ".obj", ".vtk", ".vtp"):
        corpus.add("random" + extension, "random bytes", "refuse",
                   bytes(random.getrandbits(8) for _ in range(4096)))
    starts = (("random_after_magic.ply", b"ply\n"),
              ("random_after_header.ply",
               ply_header("binary_little_endian", 100, 100).encode()),
              ("random_after_solid.stl", b"solid x\n"),
              ("random_after_magic.vtk", b"# vtk DataFile Version 3.0\nx\nBINARY\n"),
              ("random_after_magic.vtp", b'<?xml version="1.0"?>\n<VTKFile type="PolyData">'))
    for name, start in starts:
        corpus.add(name, "random bytes", "refuse",
                   start + bytes(random.getrandbits(8) for _ in range(4096)))
    add_reliability_cases(corpus, points, triangles)
    corpus.finish()
    return corpus.entries


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_hostile_corpus.py FOLDER")
    print("%d files in %s" % (len(make(sys.argv[1])), sys.argv[1]))
