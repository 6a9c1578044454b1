#!/usr/bin/env python3
"""lightlab-render --accuracy and --accuracy-report DIR as a user runs them.
--accuracy: stdout is the JSON alone, the PNG is the picture without it, the flags reach the choices it
marks current, and on a quad under a node scale of (0.4, 1, 1) the world-matrix error is the angle worked
out by hand. --accuracy-report, run twice: report.md, report.csv and the SVG plots are all written; the
CSV has its eight columns and every row of each section; the markdown's tables are whole and agree with
the CSV; the normal-matrix figures equal atan(k) - atan(1/k); every SVG parses as SVG with its data
inside its frame; and the second run gives the same errors (they are measured, not timed; the costs are
timings, checked only for lying within their own stated spread).
usage: accuracy_cli_test.py LIGHTLAB_RENDER WORK_DIR"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "pylib")]
import png  # noqa: E402
import expected_picture as ep  # noqa: E402

render, work = sys.argv[1], os.path.abspath(sys.argv[2])
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)
failures = checks = 0


def check(what, ok, detail=""):
    global failures, checks
    checks += 1
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else ": " + str(detail)), flush=True)
    failures += 0 if ok else 1
    return ok


def run(*args):
    return subprocess.run([render, *args], capture_output=True, text=True)


def ordered_stat(s):
    return s is None or (s["samples"] > 0 and 0 <= s["mean"] <= s["max"] + 1e-9 and s["p99"] <= s["max"] + 1e-9)


# ---- --accuracy ---------------------------------------------------------------------------------------
slope = ep.Model([(-1, -1, 1), (1, -1, -1), (1, 1, -1), (-1, 1, 1)], [(0, 1, 2), (0, 2, 3)],
                 [ep.unit((1, 0, 1))] * 4, node_scale=(0.4, 1, 1))
slope.write("slope.gltf")
view = ["--size", "96x72", "--camera-eye", "0,0,5", "--light-dir", "0,0,-1"]
flags = ["--normal-matrix", "world", "--msaa", "4", "--weighting", "angle"]
plain = run("slope.gltf", *view, *flags, "-o", "plain.png")
r = run("slope.gltf", *view, *flags, "--accuracy", "-o", "measured.png")
check("--accuracy runs", r.returncode == 0 and plain.returncode == 0, r.stderr)
try:
    report = json.loads(r.stdout)
except ValueError as e:
    report = None
check("--accuracy: stdout is the JSON alone, the 'wrote' line on stderr",
      report is not None and "wrote measured.png" in r.stderr, r.stdout[:200])
if report:
    a, b = png.read("plain.png"), png.read("measured.png")
    check("--accuracy: the PNG has the pixels of the one drawn without it",
          (a.width, a.height) == (96, 72) and a.rows == b.rows)
    options = {o["option"]: o for o in report["options"]}
    check("--accuracy: the five options measured",
          sorted(options) == sorted(["weighting", "weld", "shading", "msaa", "normal-matrix"]), sorted(options))
    check("--accuracy: measured at the picture's size", report["size"] == [96, 72], report["size"])
    current = {k: [c["choice"] for c in o["choices"] if c["current"]] for k, o in options.items()}
    check("--accuracy: the flags' choices are the current ones (world, 4, angle)",
          current.get("normal-matrix") == ["world"] and current.get("msaa") == ["4"]
          and current.get("weighting") == ["angle"], current)
    spread = all(c["cost_min_ms"] <= c["cost_ms"] <= c["cost_max_ms"] and ordered_stat(c["error"])
                 for o in options.values() for c in o["choices"])
    check("--accuracy: every cost within its own spread, every error's mean <= max and p99 <= max", spread)
    nm = {c["choice"]: c for c in options.get("normal-matrix", {"choices": []})["choices"]}
    # The file normal (1, 0, 1) under diag(0.4, 1, 1): the inverse transpose gives (2.5, 0, 1), the world
    # matrix (0.4, 0, 1); the angle between them everywhere on the quad.
    want = math.degrees(math.atan(2.5) - math.atan(0.4))
    world = nm.get("world", {}).get("error") or {}
    check("--accuracy: the world matrix's error %.4f deg is atan(2.5) - atan(0.4) = %.4f deg"
          % (world.get("mean", float("nan")), want),
          abs(world.get("mean", 0) - want) < 0.01 and abs(world.get("max", 0) - want) < 0.01)
    it = nm.get("inverse-transpose", {})
    check("--accuracy: the inverse transpose is the reference, error 0",
          it.get("reference") is True and (it.get("error") or {}).get("max", 1) < 1e-4, it)

# ---- --accuracy-report --------------------------------------------------------------------------------
SVGS = ["tessellation.svg", "shading.svg", "normal_matrix.svg", "pareto.svg", "msaa.svg"]
COLUMNS = ["section", "surface", "tessellation", "triangles", "choice", "metric", "value", "unit"]
SURFACES = ["uvsphere", "icosphere", "torus", "ellipsoid", "heightfield", "cylinder"]
WEIGHTINGS = ["uniform", "area", "angle", "max"]
TESSELLATION_SIZES = 6  # the report's tessellation sweep, 1000 to 1000000 triangles


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.reader(f))


def check_csv(rows):
    check("report.csv: the header names the eight columns", rows and rows[0] == COLUMNS, rows[:1])
    body = rows[1:]
    check("report.csv: every row has eight fields", body and all(len(r) == 8 for r in body),
          [r for r in body if len(r) != 8][:3])
    body = [dict(zip(COLUMNS, r)) for r in body if len(r) == 8]
    numbers = all(math.isfinite(float(r["value"])) and r["triangles"].isdigit() for r in body)
    check("report.csv: every value a finite number, every triangle count a whole number", numbers)
    units = {"mean_deg": "deg", "max_deg": "deg", "cost_ms": "ms", "cost_min_ms": "ms", "cost_max_ms": "ms",
             "mean": "1/255", "p99": "1/255", "max": "1/255", "pixel_error_mean": "1/255"}
    bad_units = [r for r in body if r["metric"] in units and r["unit"] != units[r["metric"]]]
    check("report.csv: each metric in its unit", not bad_units, bad_units[:3])
    tess = {}
    for r in body:
        if r["section"] == "tessellation":
            tess.setdefault((r["surface"], r["tessellation"], r["choice"], r["metric"]), []).append(
                (int(r["triangles"]), float(r["value"])))
    missing = [(s, t, w, m) for s in SURFACES for t in ("regular", "irregular") for w in WEIGHTINGS
               for m in ("mean_deg", "max_deg") if len(tess.get((s, t, w, m), [])) != TESSELLATION_SIZES]
    check("report.csv: tessellation rows for 6 surfaces x regular, irregular x 4 weightings x %d sizes"
          % TESSELLATION_SIZES, not missing, missing[:4])
    means_below_max = all(mean <= mx + 1e-9 for (s, t, w, m), v in tess.items() if m == "mean_deg"
                          for (_, mean), (_, mx) in zip(v, tess.get((s, t, w, "max_deg"), [])))
    check("report.csv: every tessellation mean at most its max", means_below_max)
    # Errors fall as the mesh is refined: the uniform weighting's mean on the regular sphere.
    sphere = [v for _, v in sorted(tess.get(("uvsphere", "regular", "uniform", "mean_deg"), []))]
    check("report.csv: the regular sphere's uniform error falls with every refinement",
          len(sphere) > 1 and all(b < a for a, b in zip(sphere, sphere[1:])), sphere)
    nm = [float(r["value"]) for r in body if r["section"] == "normal_matrix" and r["metric"] == "max_deg"]
    want = [math.degrees(math.atan(k) - math.atan(1 / k)) for k in range(1, 11)]
    check("report.csv: the normal-matrix maxima for k = 1..10 are atan(k) - atan(1/k) within 0.05 deg",
          len(nm) == 10 and all(abs(g - w) < 0.05 for g, w in zip(nm, want)), list(zip(nm, want)))
    shading = {}
    for r in body:
        if r["section"] == "shading":
            key = (r["surface"], r["tessellation"], r["triangles"], r["choice"])
            shading.setdefault(key, {})[r["metric"]] = float(r["value"])
    # A mean may pass the 99th percentile (a few large errors); neither passes the max.
    check("report.csv: shading rows for fragment and vertex, each mean and p99 at most its max",
          shading and {k[3] for k in shading} == {"fragment", "vertex"}
          and all(v.keys() == {"mean", "p99", "max"} and max(v["mean"], v["p99"]) <= v["max"]
                  for v in shading.values()))
    cost = {}
    for r in body:
        if r["section"] == "cost":
            cost.setdefault((r["surface"], r["choice"]), {})[r["metric"]] = float(r["value"])
    check("report.csv: %d cost rows, each choice's median within its own min and max" % len(cost),
          len(cost) >= 10 and all(c["cost_min_ms"] <= c["cost_ms"] <= c["cost_max_ms"] for c in cost.values()))
    return body, tess


def tables(md):
    """Each markdown table as a list of rows of cells."""
    out, current = [], None
    for line in md.splitlines():
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if current is None:
                current = []
                out.append(current)
            current.append(cells)
        else:
            current = None
    return out


def check_markdown(md, tess, dir_):
    for heading in ("# LightLab accuracy report", "## Error against tessellation", "## The normal-matrix shortcut",
                    "## Error against time", "## MSAA"):
        check("report.md: has '%s'" % heading, re.search("^" + re.escape(heading) + "$", md, re.M) is not None)
    for field in ("- machine: ", "- CPU: ", "- GL renderer: ", "- date: ", "- commit: "):
        check("report.md: says where it ran (%s)" % field.strip("- :"), field in md)
    all_tables = tables(md)
    whole = all(len(t) >= 3 and re.fullmatch(r"[-:|]+", "|".join(t[1])) and all(len(r) == len(t[0]) for r in t)
                for t in all_tables)
    check("report.md: %d tables, each a header, a rule and rows of the header's width" % len(all_tables),
          len(all_tables) >= 5 and whole)
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)
    check("report.md: its images are the SVGs written (%s)" % ", ".join(images),
          sorted(images) == sorted(SVGS) and all(os.path.isfile(os.path.join(dir_, i)) for i in images))
    tess_table = next((t for t in all_tables if t[0][:3] == ["surface", "tessellation", "triangles"]), [])
    agree = len(tess_table) == 2 + len(SURFACES) * 2 * TESSELLATION_SIZES
    for row in tess_table[2:]:
        surface, kind, tris = row[0], row[1], int(row[2])
        values = [float(c.strip("*")) for c in row[3:7]]
        for w, shown in zip(WEIGHTINGS, values):
            csv_value = dict(tess.get((surface, kind, w, "mean_deg"), [])).get(tris)
            agree = agree and csv_value is not None and abs(shown - csv_value) <= 0.0051 * abs(csv_value) + 1e-12
        bold = [c.startswith("**") for c in row[3:7]]
        agree = agree and bold.count(True) == 1 and values[bold.index(True)] == min(values)
    check("report.md: the tessellation table's %d rows show the CSV's means, the least in bold"
          % max(0, len(tess_table) - 2), agree)


def check_svg(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        return check("%s parses as XML" % os.path.basename(path), False, e)
    ns = "{http://www.w3.org/2000/svg}"
    w, h = float(root.get("width", 0)), float(root.get("height", 0))
    box = [float(v) for v in root.get("viewBox", "").split()]
    check("%s: an <svg> root of %gx%g with its viewBox" % (os.path.basename(path), w, h),
          root.tag == ns + "svg" and w > 0 and h > 0 and box == [0, 0, w, h])
    marks = [e for e in root.iter() if e.tag in (ns + "polyline", ns + "circle", ns + "path")]
    points = []
    for e in marks:
        if e.tag == ns + "polyline":
            points += [tuple(map(float, p.split(","))) for p in e.get("points", "").split()]
        elif e.tag == ns + "circle":
            points.append((float(e.get("cx")), float(e.get("cy"))))
    texts = [e.text for e in root.iter(ns + "text") if e.text]
    check("%s: %d data marks, all inside the picture, and labelled" % (os.path.basename(path), len(marks)),
          marks and points and all(0 <= x <= w and 0 <= y <= h for x, y in points) and len(texts) >= 3)


def report_run(name):
    r = run("--accuracy-report", name)
    written = re.findall(r"^lightlab-render: wrote (.+)$", r.stderr, re.M)
    want = [os.path.join(name, f) for f in ["report.md", "report.csv"] + SVGS]
    check("--accuracy-report %s: exit 0 and wrote %s" % (name, ", ".join(written)),
          r.returncode == 0 and sorted(written) == sorted(want) and all(os.path.isfile(p) for p in want),
          r.stderr[-400:])
    return r.returncode == 0


if report_run("first"):
    body, tess = check_csv(read_csv("first/report.csv"))
    with open("first/report.md") as f:
        check_markdown(f.read(), tess, "first")
    for name in SVGS:
        check_svg(os.path.join("first", name))
    if report_run("second"):
        timed = {"cost_ms", "cost_min_ms", "cost_max_ms"}
        measured = lambda rows: [r for r in rows[1:] if len(r) == 8 and r[5] not in timed]
        one, two = measured(read_csv("first/report.csv")), measured(read_csv("second/report.csv"))
        same = len(one) == len(two) and all(
            a[:6] == b[:6] and abs(float(a[6]) - float(b[6])) <= 1e-5 * max(1.0, abs(float(a[6])))
            for a, b in zip(one, two))
        check("the second report's %d measured figures equal the first's" % len(one), same,
              [(a, b) for a, b in zip(one, two) if a != b][:3])

print("%d of %d checks failed" % (failures, checks))
sys.exit(1 if failures or not checks else 0)
