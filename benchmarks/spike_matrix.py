#!/usr/bin/env python3
"""The spike matrix: cdsp_edit with its defaults on eight meshes the solver's
tests do not use, times six edits, and each result's σ beside its shape
sanity (stretch contrast, displacement roughness, new creases), smallest
angle, how far it moved (as it is, and past the best similarity) and cost.

    benchmarks/spike_matrix.py --out=DIR [--jobs=2] [--meshes=camel,...]
        [--edits=clamp,...] [--programs=DIR] [-- EXTRA cdsp_edit FLAGS]

cdsp_check and cdsp_curvature must sit beside cdsp_edit. The meshes come
from Debian's libcgal-demo (unpacked by the build into
build/data/cgal/meshes): camel (thin legs and ears, slivers down to 0.23°),
man (a 17k-vertex scanned figure with slivers down to 0.03°), head (an open
mesh with three boundary loops), part (a CAD part), knot1 (a good mesh, a
thin tube), elephant (thin ears and trunk), lion-head (an open head with
thin ear rims) and bear (ears, claws). Every run writes
DIR/MESH_EDIT/ (mesh, report, plots with the flagged vertices marked); the table goes to standard output and to
DIR/matrix.json. The targets: every max contrast and max roughness ≤ 10,
median σ ≥ 0.93, new creases on at most 0.2 % of the edges (docs/solver.md,
"Spikes" and "Thin parts").
"""

import argparse
import concurrent.futures
import json
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESHES = ["camel", "man", "head", "part", "knot1", "elephant", "lion-head",
          "bear"]
EDITS = {
    "clamp": None,  # [p5 κ2, p95 κ1] of the mesh, filled in per mesh
    "scale": ["--op=scale", "--factor=0.5"],
    "enhance": ["--op=enhance"],
    "cross_scale": ["--op=cross_scale"],
    "bilateral": ["--op=bilateral"],
    "negate_k2": ["--op=negate", "--which=k2"],
}
BOUND = 10
CREASE_SHARE = 0.002  # core/shape_sanity.h, kCreaseShareLimit


def percentiles(programs, mesh, out):
    """p5 of κ2 and p95 of κ1, as cdsp_curvature prints them."""
    text = subprocess.run(
        [os.path.join(programs, "cdsp_curvature"), "--input=" + mesh,
         "--out=" + out, "--png=false"],
        check=True, capture_output=True, text=True).stdout
    k1 = re.search(r"k1 .*p95\s+(\S+)", text).group(1)
    k2 = re.search(r"k2 .*p5\s+(\S+)", text).group(1)
    return k2, k1


def smallest_input_angle(programs, mesh):
    """The mesh's smallest inner angle in degrees, as cdsp_check prints it."""
    text = subprocess.run(
        [os.path.join(programs, "cdsp_check"), "--input=" + mesh],
        check=True, capture_output=True, text=True).stdout
    return float(re.search(r"min angle\s+(\S+) deg", text).group(1))


def within_bounds(r):
    """The targets of docs/solver.md, "Spikes", for one result."""
    return (r["max_stretch_contrast"] <= BOUND and
            r["max_displacement_roughness"] <= BOUND and
            r["new_crease_share"] <= CREASE_SHARE and
            r["smallest_angle_degrees"] >=
            min(5, r["input_smallest_angle_degrees"] / 2))


def run(programs, mesh_path, run_dir, flags, extra):
    os.makedirs(run_dir, exist_ok=True)
    report = os.path.join(run_dir, "report.json")
    command = [os.path.join(programs, "cdsp_edit"),
               "--input=" + mesh_path,
               "--output=" + os.path.join(run_dir, "result.off"),
               "--report=" + report, "--plots=" + run_dir, "--quiet",
               "--threads=1"] + flags + extra
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        return {"error": (done.stderr or done.stdout).strip()}
    with open(report) as f:
        r = json.load(f)
    keys = ["sigma", "max_stretch_contrast", "stretched_edges",
            "max_displacement_roughness", "rough_vertices",
            "new_creases", "new_crease_share", "smallest_angle_degrees", "factorizations", "outer_iterations",
            "max_displacement_relative", "max_shape_change_relative",
            "similarity_scale", "total_seconds"]
    result = {k: r[k] for k in keys}
    result["remeshed"] = r["remesh"]["used"]
    result["input_smallest_angle_degrees"] = smallest_input_angle(
        programs, mesh_path)
    return result


def table(rows):
    lines = ["| mesh | edit | σ | max contrast (> 3) | max roughness (> 5) "
             "| new creases (share) | smallest angle (input's) "
             "| factorizations | largest move "
             "| past a similarity (its scale) | s |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        r = row["result"]
        if "error" in r:
            lines.append(f"| {row['mesh']} | {row['edit']} | failed: "
                         f"{r['error'][:80]} |||||||||")
            continue
        lines.append(
            f"| {row['mesh']} | {row['edit']} | {r['sigma']:.3f} | "
            f"{r['max_stretch_contrast']:.1f} ({r['stretched_edges']}) | "
            f"{r['max_displacement_roughness']:.1f} ({r['rough_vertices']}) | "
            f"{r['new_creases']} ({100 * r['new_crease_share']:.2f} %) | "
            f"{r['smallest_angle_degrees']:.3g}° "
            f"({r['input_smallest_angle_degrees']:.3g}°) | "
            f"{r['factorizations']} | "
            f"{100 * r['max_displacement_relative']:.1f} % | "
            f"{100 * r['max_shape_change_relative']:.1f} % "
            f"({r['similarity_scale']:.2f}) | "
            f"{r['total_seconds']:.0f} |")
    good = [row["result"] for row in rows if "error" not in row["result"]]
    if good:
        within = sum(within_bounds(r) for r in good)
        lines.append("")
        lines.append(
            f"median σ {statistics.median(r['sigma'] for r in good):.3f}; "
            f"{within} of {len(rows)} within the bounds (contrast and "
            f"roughness ≤ {BOUND}, new creases ≤ {100 * CREASE_SHARE:g} % "
            f"of the edges, smallest angle ≥ min(5°, half the input's)); "
            f"{sum(r['factorizations'] for r in good)} factorizations")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument(
        "--programs", default=None,
        help="folder with cdsp_edit, cdsp_curvature and cdsp_check (default: "
        "the build's "
        "examples/; a copy keeps a long run safe from rebuilds)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--meshes", default=",".join(MESHES))
    parser.add_argument("--edits", default=",".join(EDITS))
    parser.add_argument("extra", nargs="*", help="more cdsp_edit flags")
    args = parser.parse_args()
    mesh_dir = os.path.join(args.build, "data", "cgal", "meshes")
    programs = args.programs or os.path.join(args.build, "examples")
    os.makedirs(args.out, exist_ok=True)
    jobs = []
    for mesh in args.meshes.split(","):
        path = os.path.join(mesh_dir, mesh + ".off")
        for edit in args.edits.split(","):
            flags = EDITS[edit]
            if flags is None:
                low, high = percentiles(programs, path, args.out)
                flags = ["--op=clamp", "--min=" + low, "--max=" + high]
            jobs.append((mesh, edit, path, flags))
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run, programs, path,
                               os.path.join(args.out, f"{mesh}_{edit}"),
                               flags, args.extra)
                   for mesh, edit, path, flags in jobs]
        rows = [{"mesh": m, "edit": e, "flags": f + args.extra,
                 "result": future.result()}
                for (m, e, _, f), future in zip(jobs, futures)]
    with open(os.path.join(args.out, "matrix.json"), "w") as f:
        json.dump(rows, f, indent=1)
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
