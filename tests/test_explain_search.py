"""povc explain for every camera and the isosurface search's pieces: the pieces the page draws are the
ones the search popped (its halvings ask the function at their midpoints, the bound decides the rest,
the root piece ends at the hit), the maps give each evaluation to its own pixel whatever the camera,
and the ray tree is drawn through any camera by its own rays."""
import re
from pathlib import Path

import numpy as np
import pytest

from compare.cli import main
from compare.options import parse
from compare.povc import load
from tracer.camera import KINDS, Camera
from tracer.explain import explain_ray
from tracer.explain_maps import frame_map, placements
from tracer.explain_search import BOUND, RANGE, ROOT, SHORT, SPLIT, UNSEARCHED
from tracer.explain_shapes import isosurface_view
from tracer.explain_tree import record_pixel
from tracer.image_projection import camera_rays, image_points
from tracer.shapes.isosurface import Isosurface
from tracer.shapes.julia import JuliaFractal

ROOT_DIR = Path(__file__).resolve().parent.parent
SCENES = ROOT_DIR / "scenes"
W, H = 160, 120


def view_at(scene_path, x, y, size=(W, H)):
    opts = parse([f"+W{size[0]}", f"+H{size[1]}"])
    model = load(scene_path, opts)
    o, d, _ = camera_rays(model.camera, size[0], size[1], [float(x)], [float(y)])
    row = next(r for r in explain_ray(model, o[0], d[0]).nodes if isinstance(r.node, Isosurface))
    return model, row, isosurface_view(row.node, row.local_origin, row.local_direction)


def test_pieces_are_the_search_halving_its_span():
    """Every piece halved was asked at its midpoint and both halves follow it; each piece dropped failed
    the max_gradient test and each halved one passed it; the root piece ends at the root, shorter than
    the accuracy and below zero; and the search found the render's hit."""
    model, row, view = view_at(SCENES / "26_iso_max_gradient.pov", 80, 60)
    iso = row.node
    bound = view.max_gradient * view.direction_length
    sums = view.pieces[:, 1] + view.pieces[:, 3]
    split, dropped = view.fates == SPLIT, view.fates == BOUND
    assert split.sum() >= 5 and dropped.any() and (view.fates == UNSEARCHED).any()
    assert np.all(sums[split] - bound * view.pieces[split, 4] < 0)
    assert np.all(sums[dropped] - bound * view.pieces[dropped, 4] >= 0)
    spans = {(a, b) for a, _, b, _, _ in view.pieces}
    for a, _, b, _, length in view.pieces[split]:
        middle = a + length / 2
        assert np.min(np.abs(view.steps_t - middle)) < 1e-12 * max(1.0, abs(middle))
        assert (a, middle) in spans and (middle, b) in spans
    (root,) = view.pieces[view.fates == ROOT]
    assert root[4] < iso.accuracy and root[3] < 0 and root[2] == view.roots[0]
    # the numpy integrator's search recorded here finds what the compiled kernels' search finds
    assert root[2] == pytest.approx(frame_map(model, W, H, "depth").values[60, 80], rel=1e-12)
    # the two records of one search agree: evaluations = the container's two + each search's two + a midpoint per halving
    assert len(view.steps_t) == 2 + 2 * (view.searches.max() + 1) + split.sum()


def test_listening_changes_nothing():
    """The search heard is the search unheard: the same crossings, and the shape's slope record untouched."""
    model, row, view = view_at(SCENES / "26_iso_max_gradient.pov", 80, 60)
    iso = row.node
    before = iso.gradient_found
    o, d = row.local_origin[None, :], row.local_direction[None, :]
    alone = iso.crossings(o, d)[0]
    isosurface_view(iso, row.local_origin, row.local_direction)
    assert np.array_equal(iso.crossings(o, d)[0], alone) and iso.gradient_found >= before
    assert float(alone[0][np.isfinite(alone[0])][0]) == view.roots[0]


def test_robust_search_pieces_are_its_range_tests():
    """A robust isosurface's pieces are its interval-arithmetic verdicts, and its root piece ends at the root."""
    _, row, view = view_at(SCENES / "27_iso_robust.pov", 80, 60)
    assert view.robust and set(np.unique(view.fates)) <= {SPLIT, RANGE, SHORT, ROOT, UNSEARCHED}
    assert (view.fates == RANGE).any() and (view.fates == UNSEARCHED).any()
    (root,) = view.pieces[view.fates == ROOT]
    assert root[2] == view.roots[0] and root[4] < row.node.accuracy


def test_page_draws_the_recorded_pieces(tmp_path):
    """The page's piece bars are the recorded pieces, in order, with their fates; the text says where it stopped."""
    assert main(["explain", str(SCENES / "26_iso_max_gradient.pov"), "80", "60", f"+W{W}", f"+H{H}",
                 "--out", str(tmp_path)]) == 0
    html = (tmp_path / "index.html").read_text()
    bars = re.findall(r'class="piece"[^>]*data-t-a="([^"]+)" data-t-b="([^"]+)" data-fate="(\d)"', html)
    _, _, view = view_at(SCENES / "26_iso_max_gradient.pov", 80, 60)
    assert [(float(a), float(b), int(f)) for a, b, f in bars] == \
        [(a, b, int(f)) for (a, _, b, _, _), f in zip(view.pieces, view.fates)]
    assert "It stopped at the root t = " in html and "never looked at" in html


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_projection_finds_each_ray_of_every_camera(kind):
    """A point on a camera's ray through an image point is seen at an image point whose ray is that
    ray (a spherical camera's seam has two), found from the camera's own rays."""
    base = Camera.look_at(location=(0, 1, -5), look_at=(0, 0, 0), angle=60)
    wide = kind in ("fisheye", "ultra_wide_angle", "omnimax", "panoramic")
    camera = Camera(base.location, base.direction, base.up, base.right, orthographic=kind == "orthographic",
                    kind=kind, angle=150 if wide else 60)
    rng = np.random.default_rng(7)
    px, py = rng.uniform(1, W - 1, 60), rng.uniform(1, H - 1, 60)
    o, d, made = camera.rays_through(W, H, px, py)
    points = (o + rng.uniform(0.5, 20, (60, 1)) * d)[made]
    seen = image_points(camera, W, H, points)
    assert np.all(np.isfinite(seen))
    o2, d2, made2 = camera.rays_through(W, H, seen[:, 0] - 0.5, seen[:, 1] - 0.5)
    assert made2.all() and np.allclose(d2, d[made], atol=1e-9)
    if kind != "spherical":
        assert np.allclose(seen - 0.5, np.stack([px, py], 1)[made], atol=1e-6)


def _scene_with_camera(tmp_path, camera: str) -> Path:
    text = (SCENES / "26_iso_max_gradient.pov").read_text()
    text = re.sub(r"camera \{[^}]*\}", camera, text, count=1)
    path = tmp_path / "iso_camera.pov"
    path.write_text(text)
    return path


def test_maps_and_ray_tree_under_a_fisheye_camera(tmp_path):
    """Under a fisheye camera: each pixel's steps on the map are its own search's evaluations, the
    primary hit is drawn on its pixel, rays as polylines; a pixel outside the circle has no ray."""
    scene = _scene_with_camera(tmp_path, "camera { fisheye location <0, 2, -4.5> look_at <0, 0, 0> angle 120 }")
    opts = parse([f"+W{W}", f"+H{H}"])
    model = load(scene, opts)
    steps = frame_map(model, W, H, "steps").values
    for x, y in ((80, 60), (70, 55), (95, 66)):
        _, _, view = view_at(scene, x, y)
        assert steps[y, x] == len(view.steps_t) > 0
    assert np.isnan(steps[2, 2])               # outside the fisheye's circle: no ray
    tree = record_pixel(model, W, H, 80, 60)
    assert np.isfinite(tree.rays[0].t)
    assert np.allclose(image_points(model.camera, W, H, tree.rays[0].point), [[80.5, 60.5]], atol=1e-6)
    assert main(["explain", str(scene), "80", "60", f"+W{W}", f"+H{H}", "--out", str(tmp_path / "page")]) == 0
    html = (tmp_path / "page" / "index.html").read_text()
    assert "<polyline" in html and "<circle" in html
    assert main(["explain", str(scene), "2", "2", f"+W{W}", f"+H{H}", "--out", str(tmp_path / "corner")]) == 0
    assert "POV-Ray makes no ray through this pixel" in (tmp_path / "corner" / "index.html").read_text()


def test_mesh_camera_points_land_on_their_pixel(tmp_path):
    """A mesh camera (a face a pixel): a point on a pixel's ray is seen at the centre of a pixel with that
    ray, and the depth map is the distance along each pixel's face's ray."""
    cols, rows = 16, 12
    xs, ys = np.meshgrid(np.linspace(-2, 2, cols + 1), np.linspace(1.5, -1.5, rows + 1))
    v = np.stack([xs, ys, np.zeros_like(xs)], -1).reshape(-1, 3)
    j, i = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    k = (j * (cols + 1) + i).ravel()
    faces = np.stack([k, k + cols + 1, k + 1], -1)
    mesh = ("mesh2 { vertex_vectors { %d, %s } face_indices { %d, %s } }"
            % (len(v), ",".join(f"<{a:.6f},{b:.6f},{c:.6f}>" for a, b, c in v),
               len(faces), ",".join(f"<{a},{b},{c}>" for a, b, c in faces)))
    scene = tmp_path / "mesh_camera.pov"
    scene.write_text("#version 3.7;\ncamera { mesh_camera { 1 0 " + mesh + " } location <0, 0, -5> }\n"
                     "light_source { <0, 5, -5> rgb 1 }\nplane { z, 3 pigment { rgb 1 } }\n")
    opts = parse([f"+W{cols}", f"+H{rows}"])
    model = load(scene, opts)
    px, py = np.meshgrid(np.arange(cols, dtype=float), np.arange(rows, dtype=float))
    o, d, made = camera_rays(model.camera, cols, rows, px.ravel(), py.ravel())
    assert made.all()
    seen = image_points(model.camera, cols, rows, o + 2.5 * d)
    assert np.all(seen == np.floor(seen) + 0.5)      # a pixel's centre
    o2, d2, _ = camera_rays(model.camera, cols, rows, seen[:, 0] - 0.5, seen[:, 1] - 0.5)
    assert np.array_equal(o2, o) and np.array_equal(d2, d)   # a pixel with this very ray (two pixels may share one)
    depth = frame_map(model, cols, rows, "depth").values
    assert np.allclose(depth.ravel(), (3.0 - o[:, 2]) / d[:, 2])


def test_iterations_map_under_a_panoramic_camera(tmp_path):
    """The julia map under a panoramic camera: the pixels whose ray hits the fractal ran more iterations
    than the others (each iteration counted at its own pixel through the tagged rays)."""
    text = (SCENES / "30_julia.pov").read_text()
    scene = tmp_path / "julia_panoramic.pov"
    scene.write_text(re.sub(r"camera \{[^}]*\}", "camera { panoramic location <0, 1.5, -3.2> look_at <0, 0, 0> "
                                                 "angle 100 }", text, count=1))
    w, h = 80, 60
    model = load(scene, parse([f"+W{w}", f"+H{h}"]))
    (julia, world), = placements(model.objects, JuliaFractal)
    px, py = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    o, d, _ = camera_rays(model.camera, w, h, px.ravel(), py.ravel())
    hits = np.isfinite(julia.crossings(world.inverse_point(o), world.inverse_vector(d))[0][:, 0]).reshape(h, w)
    values = frame_map(model, w, h, "iterations").values
    assert hits.sum() > 20 and np.all(values[hits] > 0)
    assert np.nanmedian(values[hits]) > np.nanmedian(np.where(hits, np.nan, values))


def test_iterations_map_forked_equals_inline(monkeypatch):
    """The julia map's forked workers count what one process counts, pixel for pixel."""
    import tracer.explain_maps as explain_maps

    model = load(SCENES / "30_julia.pov", parse(["+W80", "+H60"]))
    monkeypatch.setattr(explain_maps, "BATCH", 1000)
    inline = frame_map(model, 80, 60, "iterations").values
    monkeypatch.setattr(explain_maps, "default_workers", lambda pixels: 2)
    forked = frame_map(model, 80, 60, "iterations").values
    assert np.isfinite(inline).sum() > 100 and np.array_equal(inline, forked, equal_nan=True)


@pytest.mark.parametrize("scene", ["20_iso_sphere_torus.pov", "21_iso_displaced.pov", "23_iso_open.pov",
                                   "24_iso_parameters.pov", "25_iso_csg.pov", "27_iso_robust.pov"])
def test_every_halving_is_recorded_whole(scene):
    """On every isosurface scene (open, in CSG with max_trace, robust): each halved piece's midpoint
    was evaluated and both its halves were recorded (popped or left unsearched), and each root
    piece ends at a root the search reported."""
    model = load(SCENES / scene, parse(["+W80", "+H60"]))
    checked = 0
    for x, y in ((40, 30), (30, 25), (50, 35), (20, 40)):
        o, d, _ = camera_rays(model.camera, 80, 60, [float(x)], [float(y)])
        for row in explain_ray(model, o[0], d[0]).nodes:
            if not isinstance(row.node, Isosurface):
                continue
            view = isosurface_view(row.node, row.local_origin, row.local_direction)
            spans = {(s, a, b) for s, (a, _, b, _, _) in zip(view.searches.tolist(), view.pieces)}
            for s, (a, _, b, _, length) in zip(view.searches[view.fates == SPLIT], view.pieces[view.fates == SPLIT]):
                middle = a + length / 2
                assert (s, a, middle) in spans and (s, middle, b) in spans
                assert np.min(np.abs(view.steps_t - middle)) <= 1e-12 * max(1.0, abs(middle))
                checked += 1
            assert set(view.pieces[view.fates == ROOT][:, 2].tolist()) <= set(view.roots)
    assert checked > 10
