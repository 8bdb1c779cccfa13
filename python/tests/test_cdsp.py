"""The Python module against the C++ library and programs it wraps."""
import _thread
import csv
import json
import os
import re
import subprocess
import threading

import numpy as np
import pytest

import cdsp

MESHES = os.environ.get("CDSP_CGAL_MESH_DIR", "")
ELEPHANT = os.path.join(MESHES, "elephant.off")
CDSP_EDIT = os.environ.get("CDSP_EDIT", "")
CDSP_CURVATURE = os.environ.get("CDSP_CURVATURE", "")


@pytest.fixture(scope="module")
def elephant():
    return cdsp.read_mesh(ELEPHANT)


def tetrahedron():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    return V, F


def test_read_mesh_gives_float64_vertices_and_integer_faces(elephant):
    V, F = elephant
    assert V.shape == (2775, 3) and V.dtype == np.float64
    assert F.shape == (5558, 3) and F.dtype.kind == "i"
    assert F.min() == 0 and F.max() == 2774


def test_write_mesh_round_trips_bit_for_bit(tmp_path, elephant):
    V, F = elephant
    for name, binary in (("e.ply", True), ("e.off", False)):
        path = str(tmp_path / name)
        cdsp.write_mesh(path, V, F, binary=binary)
        V2, F2 = cdsp.read_mesh(path)
        assert np.array_equal(V, V2) and np.array_equal(F, F2)


@pytest.mark.skipif(not CDSP_CURVATURE, reason="needs the programs")
def test_curvatures_equal_the_libraries_bit_for_bit(tmp_path, elephant):
    subprocess.run([CDSP_CURVATURE, "--input=" + ELEPHANT, "--scale=2",
                    "--out=" + str(tmp_path), "--png=false"], check=True,
                   capture_output=True)
    with open(tmp_path / "elephant_curvature.csv") as table:
        rows = list(csv.DictReader(table))
    c = cdsp.principal_curvatures(*elephant, scale=2)
    assert np.array_equal(c.k1, [float(r["k1"]) for r in rows])
    assert np.array_equal(c.k2, [float(r["k2"]) for r in rows])
    assert np.array_equal(c.normal[:, 2], [float(r["nz"]) for r in rows])
    assert np.all(c.k1 >= c.k2)
    assert c.d1.shape == c.d2.shape == c.normal.shape == (2775, 3)
    assert c.area.shape == (2775,) and np.all(c.area > 0)


def test_regions_reach_along_the_surface_as_the_program_does(tmp_path,
                                                           elephant):
    subprocess.run([CDSP_CURVATURE, "--input=" + ELEPHANT, "--scale=4",
                    "--region_reach=geodesic", "--out=" + str(tmp_path),
                    "--png=false"], check=True, capture_output=True)
    with open(tmp_path / "elephant_curvature.csv") as table:
        rows = list(csv.DictReader(table))
    V, F = elephant
    geodesic = cdsp.principal_curvatures(V, F, scale=4, reach="geodesic")
    assert np.array_equal(geodesic.k1, [float(r["k1"]) for r in rows])
    in_space = cdsp.principal_curvatures(V, F, scale=4)
    # The ears and the trunk are thinner than the regions: the two differ.
    assert not np.array_equal(geodesic.k1, in_space.k1)
    with pytest.raises(ValueError, match="euclidean or geodesic"):
        cdsp.principal_curvatures(V, F, scale=4, reach="manhattan")


def test_scale_or_radius_sets_the_regions(elephant):
    V, F = elephant
    smallest = cdsp.principal_curvatures(V, F)
    by_scale = cdsp.principal_curvatures(V, F, scale=2)
    by_radius = cdsp.principal_curvatures(V, F, radius=by_scale.radius)
    assert smallest.radius == 0 and by_scale.radius > 0
    assert np.array_equal(by_scale.k1, by_radius.k1)
    # Larger regions smooth the estimate.
    assert np.std(by_scale.k1) < np.std(smallest.k1)
    paper = cdsp.principal_curvatures(V, F, rule="smallest_eigenvalue")
    assert not np.array_equal(paper.k1, smallest.k1)
    with pytest.raises(ValueError, match="tangent_plane, normal_eigenvector"):
        cdsp.principal_curvatures(V, F, rule="closest")


@pytest.mark.skipif(not CDSP_EDIT, reason="needs the programs")
def test_a_numpy_clamp_rebuilds_to_cdsp_edits_sigma(tmp_path, elephant):
    V, F = elephant
    report_path = tmp_path / "report.json"
    subprocess.run([CDSP_EDIT, "--input=" + ELEPHANT, "--op=clamp",
                    "--min=-10", "--max=10", "--fix_below=y:-0.45",
                    "--output=" + str(tmp_path / "out.ply"),
                    "--report=" + str(report_path), "--quiet"],
                   check=True, capture_output=True)
    expected = json.loads(report_path.read_text())
    c = cdsp.principal_curvatures(V, F)
    V2, report = cdsp.reconstruct(V, F, np.clip(c.k1, -10, 10),
                                  np.clip(c.k2, -10, 10),
                                  fixed=V[:, 1] < -0.45)
    assert report["sigma"] == expected["sigma"]
    assert report["lm_iterations"] == expected["lm_iterations"]
    V3, F3 = cdsp.read_mesh(str(tmp_path / "out.ply"))
    assert np.array_equal(V2, V3)
    fixed = V[:, 1] < -0.45
    assert np.array_equal(V2[fixed], V[fixed])


def page_data(path):
    """The data of a viewer page (web/viewer_page.h)."""
    html = path.read_text()
    start = html.index('<script type="application/json" id="cdsp-data">')
    start = html.index(">", start) + 1
    return json.loads(html[start:html.index("</script>", start)])


def test_write_html_shows_what_cdsp_edit_html_shows(tmp_path, elephant):
    V, F = elephant
    subprocess.run([CDSP_EDIT, "--input=" + ELEPHANT, "--op=clamp",
                    "--min=-10", "--max=10", "--fix_below=y:-0.45",
                    "--output=" + str(tmp_path / "out.ply"),
                    "--html=" + str(tmp_path / "edit.html"), "--quiet"],
                   check=True, capture_output=True)
    c = cdsp.principal_curvatures(V, F)
    k1, k2 = np.clip(c.k1, -10, 10), np.clip(c.k2, -10, 10)
    fixed = V[:, 1] < -0.45
    V2, report = cdsp.reconstruct(V, F, k1, k2, fixed=fixed)
    cdsp.write_html(str(tmp_path / "python.html"), V, F, V2, report, k1=k1,
                    k2=k2, fixed=fixed, title="elephant")
    ours, theirs = page_data(tmp_path / "python.html"), page_data(
        tmp_path / "edit.html")
    assert ours["before"] == theirs["before"]
    assert ours["after"] == theirs["after"]
    names = [f["name"] for f in ours["fields"]]
    assert names == ["k1", "k2", "H", "K", "target_H", "error"]
    assert ours["fields"][:4] == theirs["fields"][:4]
    assert ours["marks"][0] == theirs["marks"][0]  # the fixed vertices
    assert ours["marks"][0]["vertices"] == list(np.flatnonzero(fixed))
    assert ours["report"]["sigma"] == report["sigma"]
    # Only the input: its curvatures, no result.
    cdsp.write_html(str(tmp_path / "input.html"), V, F)
    alone = page_data(tmp_path / "input.html")
    assert alone["after"] is None and len(alone["fields"]) == 4
    with pytest.raises(ValueError, match="fixed"):
        cdsp.write_html(str(tmp_path / "bad.html"), V, F, V2,
                        fixed=fixed[:-1])
    with pytest.raises(ValueError, match="report"):
        cdsp.write_html(str(tmp_path / "bad.html"), V, F, V2, report=[1])
    assert not (tmp_path / "bad.html").exists()


SPEC = """{"scales": [
    {"scale": 0, "edits": [{"op": "clamp", "min": -10, "max": 10,
                            "region": {"center": [0, 0.3, 0], "radius": 0.3}}]},
    {"scale": 3, "region": {"center": [0, 0.3, 0], "radius": 0.2},
     "edits": [{"op": "scale", "which": "k2", "factor": 0.5}]}]}"""


@pytest.mark.skipif(not CDSP_EDIT, reason="needs the programs")
def test_a_spec_gives_cdsp_edits_targets_and_sigma(tmp_path, elephant):
    spec = tmp_path / "spec.json"
    spec.write_text(SPEC)
    report_path = tmp_path / "report.json"
    subprocess.run([CDSP_EDIT, "--input=" + ELEPHANT, "--spec=" + str(spec),
                    "--fix_below=y:-0.45", "--max_outer_iterations=3",
                    "--output=" + str(tmp_path / "out.ply"),
                    "--report=" + str(report_path), "--quiet"],
                   check=True, capture_output=True)
    expected = json.loads(report_path.read_text())
    V, F = elephant
    scales = cdsp.targets_from_spec(V, F, SPEC)
    assert len(scales) == 2
    (k1, k2, radius), coarse = scales
    assert radius == 0 and coarse[2] > 0
    # The coarse scale has targets in its region only.
    assert 0 < np.count_nonzero(~np.isnan(coarse[0])) < len(V)
    assert np.array_equal(np.isnan(coarse[0]), np.isnan(coarse[1]))
    V2, report = cdsp.reconstruct(V, F, k1, k2, radius=radius,
                                  more_scales=[coarse],
                                  fixed=V[:, 1] < -0.45,
                                  max_outer_iterations=3)
    assert report["sigma"] == expected["sigma"]
    assert report["sigma_per_scale"] == expected["sigma_per_scale"]
    V3, _ = cdsp.read_mesh(str(tmp_path / "out.ply"))
    assert np.array_equal(V2, V3)
    with pytest.raises(ValueError, match=r"mine.json: scales\[1\]: unknown "
                                         "key 'scael'"):
        cdsp.targets_from_spec(V, F, '{"scales": [{}, {"scael": 2}]}',
                               source="mine.json")


def test_options_by_keyword_with_the_solvers_defaults(elephant):
    defaults = cdsp.default_options()
    assert defaults["metric_weight"] == 1000 and defaults["metric"] == "conformal"
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    _, report = cdsp.reconstruct(V, F, 0.9 * c.k1, 0.9 * c.k2,
                                 max_outer_iterations=1, max_lm_iterations=2,
                                 metric="isometric", threads=1)
    assert report["outer_iterations"] == 1 and report["lm_iterations"] <= 2
    with pytest.raises(ValueError, match="no option 'metric_wieght'"):
        cdsp.reconstruct(V, F, c.k1, c.k2, metric_wieght=1)
    with pytest.raises(ValueError, match="conformal or isometric"):
        cdsp.reconstruct(V, F, c.k1, c.k2, metric="rigid")


def test_the_option_table_checks_every_keyword(elephant):
    rows = cdsp.options()
    defaults = cdsp.default_options()
    assert [row["name"] for row in rows] == list(defaults)
    assert all(row["default"] == defaults[row["name"]] for row in rows)
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    # What the programs refuse, the keywords refuse, before any solve.
    for name, bad in (("threads", -1), ("memory_limit_mb", -5.0),
                      ("floor_angle_degrees", 70.0), ("epsilon", 0.0)):
        row = next(r for r in rows if r["name"] == name)
        message = "option " + name + " must be " + row["accepts"]
        with pytest.raises(ValueError, match=re.escape(message)):
            cdsp.reconstruct(V, F, c.k1, c.k2, **{name: bad})


def test_nan_targets_are_no_targets(elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    k1 = np.full(len(V), np.nan)
    k1[:10] = 2 * c.k1[:10]
    _, report = cdsp.reconstruct(V, F, k1, np.full(len(V), np.nan),
                                 max_outer_iterations=1, threads=1)
    assert 0 < report["sigma"] <= 1


def test_a_result_far_short_of_its_targets_warns(elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    with pytest.warns(RuntimeWarning, match="the solve fell short: sigma "):
        _, report = cdsp.reconstruct(V, F, 0.5 * c.k1, 0.5 * c.k2,
                                     max_outer_iterations=1,
                                     initial_trust_radius=1e-6, threads=1)
    assert report["sigma"] < 0.5
    assert report["shortfall"].startswith("sigma ")
    assert report["stop_reason"] == "outer_iteration_limit"


def smallest_angle_degrees(V, F):
    smallest = 180.0
    for k in range(3):
        u = V[F[:, (k + 1) % 3]] - V[F[:, k]]
        w = V[F[:, (k + 2) % 3]] - V[F[:, k]]
        angle = np.arctan2(np.linalg.norm(np.cross(u, w), axis=1),
                           np.sum(u * w, axis=1))
        smallest = min(smallest, np.degrees(angle.min()))
    return smallest


def test_remesh_gives_a_poor_mesh_triangles_a_solve_can_move():
    V, F = cdsp.read_mesh(os.path.join(MESHES, "ChineseDragon-10kv.off"))
    assert smallest_angle_degrees(V, F) < 0.1
    W, G = cdsp.remesh(V, F)
    assert W.dtype == np.float64 and G.shape[1] == 3
    assert smallest_angle_degrees(W, G) > 20
    assert len(V) / 2 < len(W) < 2 * len(V)
    c = cdsp.principal_curvatures(W, G)
    _, report = cdsp.reconstruct(W, G, 0.5 * c.k1, 0.5 * c.k2,
                                 max_outer_iterations=3, threads=1)
    assert report["sigma"] > 0.9
    assert not report["stalled_by_triangles"]
    with pytest.raises(ValueError, match="iterations must be at least 1"):
        cdsp.remesh(V, F, iterations=0)


def test_edits_come_from_the_library_table(elephant):
    c = cdsp.principal_curvatures(*elephant)
    names = [e["name"] for e in cdsp.edit_table()]
    assert names[:3] == ["scale", "set", "negate"] and "bilateral" in names
    k1, k2 = cdsp.edit(c, "set", value=0.5, which="k2")
    assert np.all(np.maximum(c.k1, 0.5) == k1) and np.all(np.minimum(c.k1, 0.5) == k2)
    region = np.zeros(len(c.k1), dtype=bool)
    region[:5] = True
    k1, k2 = cdsp.edit(c, "negate", region=region)
    assert np.array_equal(k1[5:], c.k1[5:]) and np.array_equal(k1[:5], -c.k2[:5])
    smooth1, _ = cdsp.edit(c, "bilateral", filter_iterations=2)
    assert np.std(smooth1) < np.std(c.k1)
    # The tensors' average narrows κ1 − κ2 where κ1, κ2 alone cannot.
    wide = dict(filter_iterations=2, range_sigma=1e9)
    t1, t2 = cdsp.edit(c, "tensor_bilateral", **wide)
    s1, s2 = cdsp.edit(c, "bilateral", **wide)
    assert np.all(t1 >= t2) and np.mean(t1 - t2) < np.mean(s1 - s2)
    with pytest.raises(ValueError, match="the edit must be scale, set"):
        cdsp.edit(c, "twist")
    with pytest.raises(ValueError, match="negate takes no parameter 'factor'"):
        cdsp.edit(c, "negate", factor=2)
    with pytest.raises(ValueError, match="factor must be a finite number"):
        cdsp.edit(c, "scale", factor=float("inf"))


def test_bad_arrays_are_value_errors_before_any_work(elephant):
    V, F = elephant
    bad = [
        (V[:, :2], F, "shape \\(n, 3\\)"),
        (V.astype(str), F, "real numbers"),
        (V, F.astype(float), "integers"),
        (np.where(np.arange(len(V))[:, None] == 3, np.nan, V), F, "finite"),
        (V, F + len(V), "refers to vertex"),
        (V, -F - 1, "refers to vertex"),
    ]
    for vertices, faces, message in bad:
        with pytest.raises(ValueError, match=message):
            cdsp.principal_curvatures(vertices, faces)
    degenerate = np.array([[0, 1, 2]]), np.zeros((3, 3))
    with pytest.raises(ValueError, match="invalid mesh"):
        cdsp.principal_curvatures(degenerate[1], degenerate[0])
    c = cdsp.principal_curvatures(V, F)
    with pytest.raises(ValueError, match="one value per vertex"):
        cdsp.reconstruct(V, F, c.k1[:-1], c.k2)
    with pytest.raises(ValueError, match="booleans"):
        cdsp.reconstruct(V, F, c.k1, c.k2, fixed=np.zeros(len(V)))
    with pytest.raises(ValueError, match="finite or NaN"):
        cdsp.reconstruct(V, F, np.full(len(V), np.inf), c.k2)
    with pytest.raises(ValueError, match="scale"):
        cdsp.principal_curvatures(V, F, scale=-1)


def test_file_and_memory_errors(tmp_path):
    with pytest.raises(OSError, match="cannot open"):
        cdsp.read_mesh(str(tmp_path / "absent.off"))
    broken = tmp_path / "broken.off"
    broken.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n")
    with pytest.raises(ValueError, match="broken.off:4: the file ends"):
        cdsp.read_mesh(str(broken))
    V, F = tetrahedron()
    with pytest.raises(OSError):
        cdsp.write_mesh(str(tmp_path / "absent" / "t.off"), V, F)
    V, F = cdsp.read_mesh(ELEPHANT)
    c = cdsp.principal_curvatures(V, F)
    with pytest.raises(MemoryError, match="limit is 1 MB"):
        cdsp.reconstruct(V, F, c.k1, c.k2, memory_limit_mb=1)


def test_progress_is_called_and_its_exceptions_stop_the_solve(elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    events = []
    cdsp.reconstruct(V, F, 0.8 * c.k1, 0.8 * c.k2, max_outer_iterations=2,
                     threads=1, progress=events.append)
    assert [e["outer_iteration"] for e in events if e["outer"]][:1] == [0]
    assert any(not e["outer"] for e in events)

    def stop(event):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        cdsp.reconstruct(V, F, 0.8 * c.k1, 0.8 * c.k2, progress=stop)


def test_a_solve_on_two_levels_reports_each_level(elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    events = []
    V2, report = cdsp.reconstruct(V, F, 0.8 * c.k1, 0.8 * c.k2, levels=2,
                                  coarsest_vertices=len(V) // 8,
                                  max_outer_iterations=2, threads=1,
                                  progress=events.append)
    assert [level["vertices"] for level in report["levels"]] == \
        [len(V) // 8, len(V)]
    assert report["lm_iterations"] == sum(
        level["lm_iterations"] for level in report["levels"])
    outer = [e for e in events if e["outer"]]
    assert outer[0]["level"] == 0 and outer[0]["levels"] == 2
    assert outer[-1]["level"] == 1 and outer[-1]["level_vertices"] == len(V)
    assert V2.shape == V.shape and report["sigma"] > 0


def test_ctrl_c_stops_a_solve_that_runs_without_the_gil(elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    # The timer's thread needs the GIL to raise the interrupt: it gets it
    # only because the solve released it.
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        cdsp.reconstruct(V, F, -c.k2, -c.k1, max_outer_iterations=200,
                         min_sigma_gain=0, threads=1)
    timer.join()


def test_pictures(tmp_path, elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    gray = cdsp.render(V, F, width=64, height=48)
    colored = cdsp.render(V, F, field=0.5 * (c.k1 + c.k2), width=64, height=48)
    assert gray.shape == (48, 64, 3) and gray.dtype == np.uint8
    assert not np.array_equal(gray, colored)
    path = str(tmp_path / "p.png")
    cdsp.write_png(path, np.concatenate([gray, colored], axis=1))
    assert open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n"
    with pytest.raises(ValueError, match="uint8"):
        cdsp.write_png(path, gray.astype(float))


def test_targets_at_several_scales(elephant):
    V, F = elephant
    fine = cdsp.principal_curvatures(V, F)
    coarse = cdsp.principal_curvatures(V, F, scale=4)
    # The fine curvature kept, the coarse one flattened (Figure 6's
    # multi-scale edit, everywhere).
    _, report = cdsp.reconstruct(
        V, F, fine.k1, fine.k2, fixed=V[:, 1] < -0.45,
        more_scales=[(0.5 * coarse.k1, 0.5 * coarse.k2, coarse.radius)],
        max_outer_iterations=2, threads=1)
    assert len(report["sigma_per_scale"]) == 2
    assert report["sigma_per_scale"][0] is None  # the targets are the original
    assert 0 < report["sigma_per_scale"][1] <= 1
    with pytest.raises(ValueError, match="triples"):
        cdsp.reconstruct(V, F, more_scales=[(fine.k1, fine.k2)])
    with pytest.raises(ValueError, match="no targets"):
        cdsp.reconstruct(V, F)
    with pytest.raises(ValueError, match="k1 must hold real numbers"):
        cdsp.reconstruct(V, F, "k1", "k2")


def test_a_failed_solve_is_a_runtime_error(elephant):
    V, F = elephant
    huge = np.full(len(V), 1e200)
    with pytest.raises(RuntimeError, match="not finite"):
        cdsp.reconstruct(V, F, huge, huge, max_outer_iterations=1, threads=1)


def numpy_shape_change(V, V2, F):
    """The best similarity V -> V2 (Umeyama's least squares) over the used
    vertices: its scale, and the largest distance left, at V's size, over
    V's bounding-box diagonal."""
    used = np.unique(F)
    a, b = V[used], V2[used]
    ma, mb = a.mean(axis=0), b.mean(axis=0)
    u, s, vt = np.linalg.svd((b - mb).T @ (a - ma) / len(a))
    d = np.diag([1, 1, np.sign(np.linalg.det(u @ vt))])
    turn = u @ d @ vt
    scale = np.trace(np.diag(s) @ d) / ((a - ma) ** 2).sum(axis=1).mean()
    placed = scale * (a - ma) @ turn.T + mb
    diagonal = np.linalg.norm(a.max(axis=0) - a.min(axis=0))
    return scale, np.linalg.norm(placed - b, axis=1).max() / scale / diagonal


def numpy_shape_sanity(V, V2, F):
    """Stretch contrast and displacement roughness (docs/solver.md,
    "Spikes"), written again with numpy from their definitions."""
    edges = np.unique(np.sort(np.concatenate(
        [F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1), axis=0)
    index = {tuple(e): k for k, e in enumerate(edges)}
    length = np.linalg.norm(V[edges[:, 1]] - V[edges[:, 0]], axis=1)
    n = len(V)
    spokes = [[] for _ in range(n)]
    for k, (a, b) in enumerate(edges):
        spokes[a].append(k)
        spokes[b].append(k)
    mean = np.array([length[s].mean() for s in spokes])
    floor = np.maximum(length, 0.25 * (mean[edges[:, 0]] + mean[edges[:, 1]]))
    log_r = np.log(np.linalg.norm(V2[edges[:, 1]] - V2[edges[:, 0]], axis=1)
                   / floor)
    ring_edges = [set(s) for s in spokes]
    for f in F:
        for j in range(3):
            rim = tuple(sorted((f[(j + 1) % 3], f[(j + 2) % 3])))
            ring_edges[f[j]].add(index[rim])
    log_m = np.array([log_r[list(r)].mean() for r in ring_edges])
    contrast = np.exp(log_r - np.minimum(log_m[edges[:, 0]],
                                         log_m[edges[:, 1]]))
    neighbours = [set() for _ in range(n)]
    for a, b in edges:
        neighbours[a].add(b)
        neighbours[b].add(a)
    d = V2 - V
    roughness = np.zeros(n)
    for v in range(n):
        ring, frontier = {v}, {v}
        for _ in range(3):
            frontier = set().union(*(neighbours[u] for u in frontier)) - ring
            ring |= frontier
        ring = sorted(ring - {v})
        X = np.hstack([np.ones((len(ring), 1)), V[ring] - V[v]])
        coefficients = np.linalg.lstsq(X, d[ring], rcond=None)[0]
        roughness[v] = np.linalg.norm(d[v] - coefficients[0]) / mean[v]
    return contrast.max(), roughness.max()


def numpy_new_creases(V, V2, F):
    """New creases (docs/solver.md, "Spikes") from their definition: interior
    edges beside no face with a corner under 5° whose faces' normals turned
    apart by over 40° to over 50°."""
    corners = np.stack([np.degrees(np.arctan2(
        np.linalg.norm(np.cross(V[F[:, (k + 1) % 3]] - V[F[:, k]],
                                V[F[:, (k + 2) % 3]] - V[F[:, k]]), axis=1),
        np.sum((V[F[:, (k + 1) % 3]] - V[F[:, k]]) *
               (V[F[:, (k + 2) % 3]] - V[F[:, k]]), axis=1)))
        for k in range(3)]).min(axis=0)
    faces_of = {}
    for f, face in enumerate(F):
        for j in range(3):
            edge = tuple(sorted((face[j], face[(j + 1) % 3])))
            faces_of.setdefault(edge, []).append(f)
    pairs = np.array([fs for fs in faces_of.values()
                      if len(fs) == 2 and corners[fs].min() >= 5])

    def bends(P):
        n = np.cross(P[F[:, 1]] - P[F[:, 0]], P[F[:, 2]] - P[F[:, 0]])
        a, b = n[pairs[:, 0]], n[pairs[:, 1]]
        return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1),
                                     np.sum(a * b, axis=1)))

    after = bends(V2)
    growth = after - bends(V)
    return int(np.sum((growth > 40) & (after > 50))), growth.max()


def test_shape_sanity_in_the_report_and_again_in_numpy(elephant):
    V, F = elephant
    c = cdsp.principal_curvatures(V, F)
    V2, report = cdsp.reconstruct(V, F, 2 * c.k1, c.k2,
                                  max_outer_iterations=4)
    sanity = cdsp.shape_sanity(V, V2, F)
    assert sanity["max_stretch_contrast"] == report["max_stretch_contrast"]
    assert (sanity["max_displacement_roughness"]
            == report["max_displacement_roughness"])
    assert sanity["flagged_vertices"] == report["flagged_vertices"]
    assert sanity["new_creases"] == report["new_creases"]
    assert sanity["similarity_scale"] == report["similarity_scale"]
    assert (sanity["max_shape_change_relative"]
            == report["max_shape_change_relative"])
    scale, change = numpy_shape_change(V, V2, F)
    assert sanity["similarity_scale"] == pytest.approx(scale, rel=1e-9)
    assert sanity["max_shape_change_relative"] == pytest.approx(change,
                                                                rel=1e-9)
    # Halved and moved: a similarity, no change of shape.
    sanity = cdsp.shape_sanity(V, 0.5 * V2 + [1, 2, 3], F)
    assert sanity["similarity_scale"] == pytest.approx(0.5 * scale, rel=1e-9)
    assert sanity["max_shape_change_relative"] == pytest.approx(change,
                                                                rel=1e-6)
    # A vertex flung out by 12 of its edge lengths is found by both.
    flung = V2.copy()
    v = int(np.argmax(V[:, 1]))
    neighbours = sorted(set(F[(F == v).any(axis=1)].ravel()) - {v})
    h = np.linalg.norm(V[neighbours] - V[v], axis=1).mean()
    flung[v] += 12 * h * np.array([0, 1, 0])
    for shape in (V2, flung):
        sanity = cdsp.shape_sanity(V, shape, F)
        contrast, roughness = numpy_shape_sanity(V, shape, F)
        assert sanity["max_stretch_contrast"] == pytest.approx(contrast,
                                                               rel=1e-9)
        assert sanity["max_displacement_roughness"] == pytest.approx(
            roughness, rel=1e-6)
        creases, growth = numpy_new_creases(V, shape, F)
        assert sanity["new_creases"] == creases
        assert sanity["max_bend_growth_degrees"] == pytest.approx(growth,
                                                                  rel=1e-9)
    assert sanity["max_displacement_roughness"] > 8
    assert sanity["max_stretch_contrast"] > 3
    assert sanity["new_creases"] > 0
    assert v in sanity["flagged_vertices"]
    with pytest.raises(ValueError):
        cdsp.shape_sanity(V, V2[:-1], F)


def test_select_vertices_is_the_programs_selection(elephant):
    V, F = elephant
    below = cdsp.select_vertices(V, F, below="y:-0.45")
    assert below.dtype == np.bool_ and np.array_equal(below, V[:, 1] < -0.45)
    lowest = cdsp.select_vertices(V, F, lowest_percent=5)
    assert np.array_equal(lowest, V[:, 1] <= np.percentile(V[:, 1], 5))
    both = cdsp.select_vertices(V, F, below="y:-0.45", vertices=[7])
    assert both[7] and np.array_equal(np.delete(both, 7),
                                      np.delete(below, 7))
    with pytest.raises(ValueError, match="below must be AXIS:VALUE"):
        cdsp.select_vertices(V, F, below="up:1")

