"""A mutation fuzzer of the `polysmooth` command's readers, and the replay of its findings.

    fuzz_polysmooth.py --polysmooth EXE --work DIR [--cases N | --seconds S] [--seed K]
                       [--keep DIR] [--timeout S] [--jobs J]
    fuzz_polysmooth.py --polysmooth EXE --work DIR --replay DIR

Seeds: small valid files of every format the command reads (PLY ASCII and binary of both byte
orders, STL ASCII and binary, OBJ, legacy VTK polydata ASCII and binary, unstructured grids of
every surface cell type in both cell layouts, structured, rectilinear and image grids, VTP ASCII,
binary and zlib-compressed, inline and appended), from make_hostile_corpus.py's writers, and the
regression inputs. Each case applies one to three mutations to a seed: byte flips, truncations,
inserted and deleted bytes, numbers replaced by huge, negative or non-finite ones (in text and
as binary words), cell types and cell sizes changed, DIMENSIONS that do not match, corrupted
compression headers. The command runs on it with a timeout.

A failure is a death by a signal, a sanitizer report (exit status 86, or its text on stderr), a
hang (no exit within the timeout) or an exit status other than 0 and 1. Each failing input is
kept in the --keep folder (default: DIR/failures), named by its kind and digest: copy it into
Testing/Fuzz/regressions/, whose files PolySmooth::Fuzz::Regressions replays (--replay): each
must end with exit 0, or exit 1 and one line naming the file. Exit status: 0 when no case failed.
"""
import argparse
import base64
import hashlib
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "CLI"))
import make_hostile_corpus as corpus  # noqa: E402

QUICK = ["--preset", "paper", "--iterations", "1", "--width", "2", "--no-report", "-q"]
SANITIZER_EXIT = 86
SANITIZER_TEXT = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                  "ERROR: UndefinedBehaviorSanitizer")
EXTENSIONS = (".ply", ".stl", ".obj", ".vtk", ".vtp")


# --- Seeds -------------------------------------------------------------------------------------

def seeds():
    """(name, bytes) of small valid files of every format and layout."""
    points, triangles = corpus.grid()
    n = len(points)
    quads = [(j * corpus.NX + i, j * corpus.NX + i + 1, (j + 1) * corpus.NX + i + 1,
              (j + 1) * corpus.NX + i) for j in range(corpus.NY - 1) for i in range(corpus.NX - 1)]
    out = [
        ("ascii.ply", corpus.ply_ascii(points, triangles)),
        ("quads.ply", corpus.ply_ascii(points, quads)),
        ("le.ply", corpus.ply_binary(points, triangles)),
        ("be.ply", corpus.ply_binary(points, triangles, big=True)),
        ("ascii.stl", corpus.stl_ascii(points, triangles)),
        ("binary.stl", corpus.stl_binary(points, triangles)),
        ("mesh.obj", corpus.obj(points, triangles)),
        ("ascii.vtk", corpus.vtk_ascii(points, triangles)),
        ("binary.vtk", corpus.vtk_binary(points, triangles)),
        ("grid.vtk", corpus.vtk_grid(points, [(5, t) for t in triangles])),
        ("grid_quads.vtk", corpus.vtk_grid(points, [(9, q) for q in quads])),
        ("structured.vtk", corpus.vtk_structured((corpus.NX, corpus.NY, 1), points)),
        ("rectilinear.vtk", corpus.vtk_rectilinear(
            (corpus.NX, corpus.NY, 1),
            ([float(i) for i in range(corpus.NX)], [float(j) for j in range(corpus.NY)], [0.0]))),
        ("image.vtk", "# vtk DataFile Version 3.0\nimage\nASCII\nDATASET STRUCTURED_POINTS\n"
                      "DIMENSIONS 6 5 1\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 30\n"
                      "SCALARS s float 1\nLOOKUP_TABLE default\n" + " ".join(["1"] * 30) + "\n"),
        ("ascii.vtp", corpus.vtp_ascii(points, triangles)),
        ("binary.vtp", corpus.vtp_binary(points, triangles)),
        ("zlib.vtp", corpus.vtp_compressed(points, triangles)),
        ("zlib32.vtp", corpus.vtp_compressed(points, triangles, word="I")),
        ("zlib_appended.vtp", corpus.vtp_compressed(points, triangles, appended=True)),
    ]
    # Every surface cell type, linear and higher-order, in a grid of its own.
    higher = [(22, (0, 2, 12, 1, 7, 6)), (23, (2, 4, 16, 14, 3, 10, 15, 8)),
              (28, (12, 14, 26, 24, 13, 20, 25, 18, 19)), (30, (2, 4, 16, 14, 3, 15)),
              (34, (0, 2, 12, 1, 7, 6, 13)), (36, (0, 2, 14, 12, 1, 8, 13, 6)),
              (69, (0, 2, 12, 1, 7, 6)), (70, (2, 4, 16, 14, 3, 10, 15, 8, 9)),
              (76, (0, 2, 12, 1, 7, 6)), (77, (2, 4, 16, 14, 3, 10, 15, 8, 9)),
              (8, (0, 1, 6, 7)), (7, (0, 1, 7, 6)), (6, (0, 1, 6, 7)), (4, (0, 1, 2)),
              (21, (0, 2, 1)), (68, (0, 2, 1)), (1, (3,)), (2, (3, 4))]
    out.append(("higher_order.vtk", corpus.vtk_grid(points, [(5, triangles[-1])] + higher)))
    text = ("# vtk DataFile Version 5.1\nv5\nASCII\nDATASET UNSTRUCTURED_GRID\n"
            "POINTS %d float\n" % n + "".join("%r %r %r\n" % p for p in points))
    connectivity = [i for t in triangles for i in t]
    text += "CELLS %d %d\nOFFSETS vtktypeint64\n%s\nCONNECTIVITY vtktypeint64\n%s\n" % (
        len(triangles) + 1, len(connectivity),
        " ".join(str(3 * k) for k in range(len(triangles) + 1)),
        " ".join(str(i) for i in connectivity))
    text += "CELL_TYPES %d\n%s\n" % (len(triangles), " ".join(["5"] * len(triangles)))
    out.append(("grid_v5.vtk", text))
    # Attributes of every kind in a legacy file; a binary grid; every cell array of a VTP.
    attributes = corpus.vtk_ascii(points, triangles) + "POINT_DATA %d\n" % n
    attributes += "SCALARS s float 1\nLOOKUP_TABLE table\n" + " ".join(["0.5"] * n) + "\n"
    attributes += "LOOKUP_TABLE table 2\n0 0 0 1\n1 1 1 1\n"
    attributes += "NORMALS nrm float\n" + " ".join(["0 0 1"] * n) + "\n"
    attributes += "CELL_DATA %d\nVECTORS v double\n" % len(triangles)
    attributes += " ".join(["1 0 0"] * len(triangles)) + "\n"
    attributes += "FIELD FieldData 2\nids 1 %d int\n%s\nw 2 %d float\n%s\n" % (
        len(triangles), " ".join(str(k) for k in range(len(triangles))), len(triangles),
        " ".join(["0.25"] * (2 * len(triangles))))
    out.append(("attributes.vtk", attributes))
    binary = b"# vtk DataFile Version 4.2\nbin\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
    binary += b"POINTS %d float\n" % n + b"".join(struct.pack(">3f", *p) for p in points)
    binary += b"\nCELLS %d %d\n" % (len(higher), sum(len(c) + 1 for _, c in higher))
    binary += b"".join(struct.pack(">%di" % (len(c) + 1), len(c), *c) for _, c in higher)
    binary += b"\nCELL_TYPES %d\n" % len(higher)
    binary += b"".join(struct.pack(">i", t) for t, _ in higher) + b"\n"
    out.append(("binary_grid.vtk", binary))
    mixed = corpus.vtp_ascii(points, triangles).replace(
        'NumberOfVerts="0" NumberOfLines="0" NumberOfStrips="0"',
        'NumberOfVerts="1" NumberOfLines="1" NumberOfStrips="1"').replace(
        "   <Polys>",
        '   <PointData Scalars="s"><DataArray type="Float64" Name="s" format="ascii">%s'
        '</DataArray></PointData>\n'
        '   <CellData><DataArray type="Int32" Name="c" format="ascii">%s</DataArray></CellData>\n'
        '   <Verts><DataArray type="Int64" Name="connectivity" format="ascii">0</DataArray>'
        '<DataArray type="Int64" Name="offsets" format="ascii">1</DataArray></Verts>\n'
        '   <Lines><DataArray type="Int64" Name="connectivity" format="ascii">0 1 2</DataArray>'
        '<DataArray type="Int64" Name="offsets" format="ascii">3</DataArray></Lines>\n'
        '   <Strips><DataArray type="Int64" Name="connectivity" format="ascii">0 1 6 7'
        '</DataArray><DataArray type="Int64" Name="offsets" format="ascii">4</DataArray>'
        '</Strips>\n   <Polys>' % (" ".join(["1.5"] * n), " ".join(["3"] * (len(triangles) + 3))))
    out.append(("mixed.vtp", mixed))
    return [(name, content.encode("latin-1") if isinstance(content, str) else content)
            for name, content in out]


# --- Mutations ---------------------------------------------------------------------------------

INTERESTING = [0, 1, -1, 2, 3, 7, 255, 256, 65535, 2 ** 31 - 1, 2 ** 31, 2 ** 32 - 1, 2 ** 32,
               2 ** 40, 2 ** 62, 2 ** 63 - 1, -2 ** 31, -2 ** 63, 10 ** 12]
NUMBER = re.compile(rb"(?<![A-Za-z_])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def replacement_number(rng):
    choice = rng.random()
    if choice < 0.15:
        return rng.choice([b"nan", b"inf", b"-inf", b"1e999", b"-nan", b"1e-400"])
    if choice < 0.8:
        return str(rng.choice(INTERESTING)).encode()
    return str(rng.randint(-1000, 100000)).encode()


def flip_bytes(data, rng):
    data = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        if data:
            data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
    return bytes(data)


def truncate(data, rng):
    return data[:rng.randrange(len(data))] if data else data


def insert_or_delete(data, rng):
    if not data:
        return data
    at = rng.randrange(len(data))
    if rng.random() < 0.5:
        return data[:at] + data[at:at + rng.randint(1, 64)] * rng.randint(1, 4) + data[at:]
    return data[:at] + data[at + rng.randint(1, 256):]


def replace_number(data, rng):
    found = list(NUMBER.finditer(data[:200000]))
    if not found:
        return flip_bytes(data, rng)
    match = rng.choice(found)
    return data[:match.start()] + replacement_number(rng) + data[match.end():]


def binary_word(data, rng):
    """A huge, negative or non-finite 4- or 8-byte value at an aligned place of the data."""
    if len(data) < 16:
        return flip_bytes(data, rng)
    size = rng.choice([4, 8])
    at = rng.randrange(0, len(data) - size) // size * size
    order = rng.choice("<>")
    if rng.random() < 0.3:
        word = struct.pack(order + ("f" if size == 4 else "d"),
                           rng.choice([float("nan"), float("inf"), -float("inf"), 1e38]))
    else:
        value = rng.choice(INTERESTING) % (1 << (8 * size))
        word = struct.pack(order + ("I" if size == 4 else "Q"), value)
    return data[:at] + word + data[at + size:]


def line_edit(data, rng):
    """A line duplicated, deleted or swapped with the next (sections out of place)."""
    lines = data.split(b"\n")
    if len(lines) < 3:
        return flip_bytes(data, rng)
    k = rng.randrange(len(lines) - 1)
    choice = rng.random()
    if choice < 0.4:
        lines.insert(k, lines[k])
    elif choice < 0.7:
        del lines[k]
    else:
        lines[k], lines[k + 1] = lines[k + 1], lines[k]
    return b"\n".join(lines)


def section_numbers(data, keyword, rng, values):
    """Replaces one number of the section after a legacy keyword line with one of values."""
    at = data.find(b"\n" + keyword)
    if at < 0:
        return None
    line_end = data.find(b"\n", at + 1)
    end = data.find(b"\n", line_end + 1 + 1)
    for _ in range(rng.randint(1, 40)):  # a few lines into the section
        following = data.find(b"\n", end + 1)
        if following < 0:
            break
        end = following
    found = list(NUMBER.finditer(data, line_end, end if end > 0 else len(data)))
    if not found:
        return None
    match = rng.choice(found)
    return data[:match.start()] + str(rng.choice(values)).encode() + data[match.end():]


def cell_type(data, rng):
    """A cell type changed to any of VTK's (0 to 90): sizes that do not fit their type."""
    changed = section_numbers(data, b"CELL_TYPES", rng, list(range(0, 91)))
    return changed if changed is not None else replace_number(data, rng)


def cell_size(data, rng):
    """A cell's number of points (or an offset) one more or less, or an id removed."""
    for keyword in (b"CELLS", b"POLYGONS", b"OFFSETS", b"TRIANGLE_STRIPS", b"LINES"):
        if b"\n" + keyword in data:
            at = data.find(b"\n" + keyword)
            line_end = data.find(b"\n", at + 1)
            match = next(NUMBER.finditer(data, line_end + 1 + rng.randrange(40)), None)
            if match is None:
                break
            value = int(float(match.group())) if b"." not in match.group() else 3
            return data[:match.start()] + str(value + rng.choice([-2, -1, 1, 2])).encode() + \
                data[match.end():]
    return replace_number(data, rng)


def dimensions(data, rng):
    match = re.search(rb"DIMENSIONS (\d+) (\d+) (\d+)", data)
    if match is None:
        return replace_number(data, rng)
    values = [int(v) for v in match.groups()]
    k = rng.randrange(3)
    values[k] = rng.choice([0, 1, values[k] - 1, values[k] + 1, 300, 100000, 2 ** 31 - 1])
    return data[:match.start()] + b"DIMENSIONS %d %d %d" % tuple(values) + data[match.end():]


def compression_header(data, rng):
    """One word of a zlib block header (inline base64 or appended raw) changed."""
    if b"compressor=" not in data:
        return binary_word(data, rng)
    word = 8 if b'header_type="UInt64"' in data else 4
    code = "Q" if word == 8 else "I"
    inline = [m for m in re.finditer(rb'format="binary">([A-Za-z0-9+/=]+)', data)]
    if inline:
        match = rng.choice(inline)
        text = match.group(1)
        blocks = struct.unpack("<" + code, base64.b64decode(text[:(word + 2) // 3 * 4])[:word])[0]
        header_chars = (word * (3 + blocks) + 2) // 3 * 4
        if blocks > 1000 or header_chars > len(text):
            return flip_bytes(data, rng)
        header = list(struct.unpack("<%d%s" % (3 + blocks, code),
                                    base64.b64decode(text[:header_chars])[:word * (3 + blocks)]))
        k = rng.randrange(len(header))
        header[k] = rng.choice(INTERESTING) % (1 << (8 * word))
        encoded = base64.b64encode(struct.pack("<%d%s" % (len(header), code), *header))
        return data[:match.start(1)] + encoded + text[header_chars:] + data[match.end(1):]
    underscore = data.find(b"_", data.find(b"<AppendedData"))
    offsets = [int(m.group(1)) for m in re.finditer(rb'offset="(\d+)"', data)]
    if underscore < 0 or not offsets:
        return binary_word(data, rng)
    at = underscore + 1 + rng.choice(offsets) + word * rng.randrange(4)
    value = rng.choice(INTERESTING) % (1 << (8 * word))
    return data[:at] + struct.pack("<" + code, value) + data[at + word:]


MUTATIONS = [flip_bytes, truncate, insert_or_delete, replace_number, replace_number,
             binary_word, line_edit, cell_type, cell_type, cell_size, dimensions,
             compression_header]


def mutate(seed, rng):
    data = seed
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        mutation = rng.choice(MUTATIONS)
        try:
            data = mutation(data, rng)
        except (ValueError, struct.error, IndexError, OverflowError):
            data = flip_bytes(data, rng)
    return data


# --- Running the command -----------------------------------------------------------------------

def environment():
    """The sanitizer options of .ci/sanitizer-env.sh where they are not set: a report must end
    the process with exit status 86, never look like a refusal (1)."""
    env = dict(os.environ)
    env.setdefault("ASAN_OPTIONS", "exitcode=86:detect_leaks=1:allocator_may_return_null=1")
    env.setdefault("UBSAN_OPTIONS", "exitcode=86:halt_on_error=1:print_stacktrace=1")
    env.setdefault("VTK_SMP_BACKEND_IN_USE", "STDThread")
    env.setdefault("LP_NUM_THREADS", "0")
    return env


def run_case(polysmooth, path, work, timeout, env):
    """(outcome, detail): outcome is 'accepted', 'refused' or a failure's kind."""
    output = path + ".out.vtp"
    try:
        completed = subprocess.run([polysmooth, path, "-o", output] + QUICK, cwd=work,
                                   capture_output=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return "hang", "no exit within %g s" % timeout
    finally:
        if os.path.exists(output):
            os.remove(output)
    err = completed.stderr.decode("latin-1")
    code = completed.returncode
    if code < 0:
        return "signal", "killed by signal %d: %s" % (-code, err[-400:])
    if code == SANITIZER_EXIT or any(text in err for text in SANITIZER_TEXT):
        return "sanitizer", "exit %d: %s" % (code, err[-1200:])
    if code not in (0, 1):
        return "exit%d" % code, err[-400:]
    return ("accepted" if code == 0 else "refused"), err.strip()


def keep(folder, kind, data, extension):
    os.makedirs(folder, exist_ok=True)
    name = "%s-%s%s" % (kind, hashlib.sha1(data).hexdigest()[:12], extension)
    with open(os.path.join(folder, name), "wb") as stream:
        stream.write(data)
    return name


def fuzz(args):
    rng = random.Random(args.seed)
    pool = seeds()
    if os.path.isdir(args.regressions):
        for name in sorted(os.listdir(args.regressions)):
            if os.path.splitext(name)[1].lower() in EXTENSIONS:
                with open(os.path.join(args.regressions, name), "rb") as stream:
                    pool.append((name, stream.read()))
    cases_folder = os.path.join(args.work, "cases")
    os.makedirs(cases_folder, exist_ok=True)
    keep_folder = args.keep or os.path.join(args.work, "failures")
    env = environment()
    start = time.time()
    counts = {}
    failures = 0

    def one(case):
        index, case_seed = case
        case_rng = random.Random(case_seed)
        name, seed = pool[index % len(pool)] if index < len(pool) else case_rng.choice(pool)
        data = seed if index < len(pool) else mutate(seed, case_rng)
        extension = os.path.splitext(name)[1].lower()
        path = os.path.join(cases_folder, "case%06d%s" % (index, extension))
        with open(path, "wb") as stream:
            stream.write(data)
        outcome, detail = run_case(args.polysmooth, path, cases_folder, args.timeout, env)
        os.remove(path)
        return name, data, extension, outcome, detail

    index = 0
    with ThreadPoolExecutor(max_workers=args.jobs) as executor:
        while True:
            if args.seconds is not None and time.time() - start > args.seconds:
                break
            if args.seconds is None and index >= args.cases:
                break
            batch = [index + k for k in range(args.jobs * 4)]
            if args.seconds is None:
                batch = [k for k in batch if k < args.cases]
            # Each case's random seed is drawn here, in order: --seed gives the same cases.
            batch = [(k, rng.random()) for k in batch]
            for name, data, extension, outcome, detail in executor.map(one, batch):
                counts[outcome] = counts.get(outcome, 0) + 1
                if outcome not in ("accepted", "refused"):
                    failures += 1
                    kept = keep(keep_folder, outcome, data, extension)
                    print("FAIL (%s) from seed %s, kept as %s: %s" % (outcome, name,
                                                                     os.path.join(keep_folder, kept),
                                                                     detail[-600:]), flush=True)
            index += len(batch)
    seconds = time.time() - start
    print("fuzz: %d cases in %.0f s (seed %d): %s" % (
        index, seconds, args.seed, ", ".join("%s %d" % item for item in sorted(counts.items()))))
    return 1 if failures else 0


def replay(args):
    """Every regression input: exit 0, or exit 1 with one line that names it."""
    env = environment()
    names = sorted(n for n in os.listdir(args.replay)
                   if os.path.splitext(n)[1].lower() in EXTENSIONS)
    folder = os.path.join(args.work, "replay")
    os.makedirs(folder, exist_ok=True)
    failed = 0
    for name in names:
        path = os.path.join(folder, name)
        shutil.copyfile(os.path.join(args.replay, name), path)
        outcome, detail = run_case(args.polysmooth, path, folder, args.timeout, env)
        lines = detail.splitlines()
        good = outcome == "accepted" or (outcome == "refused" and len(lines) == 1 and
                                         name in lines[0] and
                                         lines[0].startswith("polysmooth: error: "))
        if not good:
            failed += 1
            print("FAIL: %s: %s: %s" % (name, outcome, detail[-600:]), flush=True)
        os.remove(path)
    print("replay: %d inputs, %d failed" % (len(names), failed))
    return 1 if failed or not names else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--polysmooth", required=True)
    parser.add_argument("--work", required=True, help="a folder for the cases (emptied first)")
    parser.add_argument("--cases", type=int, default=200, help="how many cases (default 200)")
    parser.add_argument("--seconds", type=float, help="run for this long instead of --cases")
    parser.add_argument("--seed", type=int, default=1, help="the random seed (default 1)")
    parser.add_argument("--keep", help="where failing inputs go (default WORK/failures)")
    parser.add_argument("--timeout", type=float, default=60, help="seconds before a hang")
    parser.add_argument("--jobs", type=int, default=1, help="commands run at once")
    parser.add_argument("--regressions", default=os.path.join(HERE, "regressions"),
                        help="regression inputs, also seeds")
    parser.add_argument("--replay", help="replay the inputs of this folder instead of fuzzing")
    args = parser.parse_args()
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    sys.exit(replay(args) if args.replay else fuzz(args))


if __name__ == "__main__":
    main()
