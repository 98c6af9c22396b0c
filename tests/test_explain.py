"""povc explain: the one-pixel page holds the tracer's own answers (intervals, hits, shadow verdicts,
instancing, isosurface search), is self-contained, and opens in a headless browser."""
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from compare.cli import main
from compare.options import parse
from compare.povc import encode_uint8, load, trace
from tracer import shadow_rays
from tracer import lighting as L
from tracer.explain import explain_ray
from tracer.explain_maps import frame_map
from tracer.explain_tree import record_pixel
from tracer.image_projection import image_points
from tracer.prepared_scene import PreparedScene

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "scenes"
SIZE = ("+W160", "+H120")
_PAGES = {}


def page(scene, x, y, tmp_path_factory) -> str:
    """The page for pixel (x, y) of scenes/SCENE at 160x120 (made once per test run)."""
    key = (scene, x, y)
    if key not in _PAGES:
        out = tmp_path_factory.mktemp("explain")
        assert main(["explain", str(SCENES / scene), str(x), str(y), *SIZE, "--out", str(out)]) == 0
        _PAGES[key] = (out / "index.html").read_text(encoding="utf-8")
    return _PAGES[key]


def attrs(html, tag_class):
    """The data- attributes of every element of class ``tag_class`` (the first class word)."""
    out = []
    for m in re.finditer(r"<\w+ class=['\"]" + tag_class + r"[ '\"]([^>]*)>", html):
        out.append(dict(re.findall(r"data-([\w-]+)=['\"]([^'\"]*)['\"]", m.group(0))))
    return out


def model_and_ray(scene, x, y):
    opts = parse(list(SIZE))
    model = load(SCENES / scene, opts)
    o, d, _ = model.camera.primary_rays(opts.width, opts.height, [y], [x])
    return model, opts, o[0], d[0]


def test_csg_bars_are_the_tracer_intervals(tmp_path_factory):
    """The difference's result bars are the interval list ``povc ray`` prints, to the last bit; the
    hollow shell leaves two separate intervals and the hit is the outer sphere's line."""
    html = page("12_csg_noncontiguous.pov", 80, 60, tmp_path_factory)
    model, _, o, d = model_and_ray("12_csg_noncontiguous.pov", 80, 60)
    report = explain_ray(model, o, d)
    row = next(r for r in report.nodes if r.node.name == "difference")
    svg = re.search(r'<svg width="\d+" height="\d+" class="csg" data-node="difference[^"]*">.*?</svg>', html, re.S)
    bars = [(float(a), float(b)) for a, b in re.findall(
        r'class="bar result"[^>]*data-t-in="([^"]+)" data-t-out="([^"]+)"', svg.group(0))]
    assert bars == [(float(a), float(b)) for a, b, _, _ in row.intervals]
    assert len(bars) == 2
    operands = re.findall(r'class="bar operand"[^>]*data-t-in="([^"]+)"', svg.group(0))
    assert len(operands) == sum(len(p) for _, p in row.operands) == 2
    hit = re.search(r'class="hit"[^>]*data-t="([^"]+)"', svg.group(0))
    assert float(hit.group(1)) == pytest.approx(bars[0][0], abs=1e-9)
    rays = attrs(html, "ray")
    assert rays[0]["where"].endswith("12_csg_noncontiguous.pov:9")


@pytest.mark.parametrize("scene,x,y", [("12_csg_noncontiguous.pov", 80, 60), ("06_reflection.pov", 80, 70),
                                       ("28_glass.pov", 40, 60)])
def test_hit_colour_is_the_render_pixel(scene, x, y, tmp_path_factory):
    """The colour the page's tree brought back (reflections and refractions included) is the rendered
    pixel's (within 1/255 once encoded)."""
    html = page(scene, x, y, tmp_path_factory)
    colour = np.array([float(v) for v in re.search(r'data-color="([^"]+)"', html).group(1).split()])
    model, opts, _, _ = model_and_ray(scene, x, y)
    image, _ = trace(model, opts)
    got = encode_uint8(colour[None, None, :])[0, 0].astype(int)
    want = encode_uint8(image[y:y + 1, x:x + 1])[0, 0].astype(int)
    assert np.abs(got - want).max() <= 1


def test_shadow_verdicts_are_the_lighting_stage(tmp_path_factory):
    """One shadow ray per light the hit faces, each verdict the integrator's own shadow test's,
    and the blocker named by its SDL line."""
    html = page("06_reflection.pov", 80, 70, tmp_path_factory)
    model, opts, _, _ = model_and_ray("06_reflection.pov", 80, 70)
    ps = PreparedScene(model)
    tree = record_pixel(model, opts.width, opts.height, 80, 70, ps)
    shadows = attrs(html, "shadow")
    for ray in tree.rays:
        if not np.isfinite(ray.t):
            continue
        p = ray.point[None, :]
        n = L.face_forward(L.normalize(ray.normal[None, :]), ray.direction[None, :])
        towards, dist, _ = L.lights_toward(ps.light_positions, ps.light_spec, p)
        facing = [k for k in range(len(ps.lights)) if L.dot(n, towards[k])[0] >= L.HORIZON]
        mine = [s for s in shadows if int(s["ray"]) == ray.index and s["at-hit"] == "1"]
        assert sorted(int(s["light"]) for s in mine) == facing
        tol = ps.shadow_tolerance
        for s in mine:
            k = int(s["light"])
            blocked = shadow_rays.shadow_blocked(ps, p, towards[k], tol, dist[k] - tol)[0]
            assert bool(int(s["blocked"])) == bool(blocked)
    assert any(s["blocked"] == "1" for s in shadows)
    assert "blocked at t=" in html and "06_reflection.pov:9)" in html


def test_reflections_level_by_level(tmp_path_factory):
    """The mirror balls' ray tree: primary, then reflected rays one level deeper each, weights falling."""
    rays = attrs(page("06_reflection.pov", 80, 70, tmp_path_factory), "ray")
    assert [r["kind"] for r in rays] == ["primary", "reflected", "reflected"]
    assert [int(r["level"]) for r in rays] == [1, 2, 3]
    assert [int(r["parent"]) for r in rays] == [-1, 0, 1]
    weights = [float(r["weight"]) for r in rays]
    assert weights[0] == 1.0 and weights[1] < 1.0 and weights[2] < weights[1]


def test_refraction_through_glass(tmp_path_factory):
    """Through the glass sphere: refracted rays, the first starting at the primary hit."""
    model, opts, _, _ = model_and_ray("28_glass.pov", 40, 60)
    tree = record_pixel(model, opts.width, opts.height, 40, 60)
    kinds = [r.kind for r in tree.rays]
    assert kinds[0] == "primary" and "refracted" in kinds
    first = next(r for r in tree.rays if r.kind == "refracted")
    assert first.parent == 0
    assert np.allclose(first.origin, tree.rays[0].point)
    rays = attrs(page("28_glass.pov", 40, 60, tmp_path_factory), "ray")
    assert [r["kind"] for r in rays] == kinds


def test_instancing_same_t_in_both_spaces(tmp_path_factory):
    """Each instance on the ray: the object-space point at the hit's t, carried back, is the world point."""
    html = page("16_instances.pov", 80, 40, tmp_path_factory)
    primary_t = float(attrs(html, "ray")[0]["t"])
    instances = attrs(html, "instance")
    assert len(instances) >= 2
    assert all(float(i["t"]) == primary_t for i in instances)
    gaps = [float(g) for g in re.findall(r"class='check' data-gap='([^']+)'", html)]
    assert len(gaps) == len(instances) and max(gaps) < 1e-9


def test_isosurface_search_and_normals(tmp_path_factory):
    """A max_gradient set too low shows: the search's slope exceeds it; its root is the hit; three normals."""
    html = page("26_iso_max_gradient.pov", 80, 60, tmp_path_factory)
    iso = attrs(html, "isosurface")[0]
    assert int(iso["steps"]) > 5
    assert float(iso["gradient-found"]) > float(iso["max-gradient"]) == 1.6
    primary_t = float(attrs(html, "ray")[0]["t"])
    assert float(iso["roots"].split()[0]) == pytest.approx(primary_t, rel=1e-9)
    assert len(re.findall(r"data-angle='([^']+)'", html)) == 3
    assert "may have missed roots" in html


def test_julia_and_height_field_views(tmp_path_factory):
    """The julia view's crossing and the height field walk's are the primary hit."""
    html = page("30_julia.pov", 80, 60, tmp_path_factory)
    assert float(attrs(html, "julia")[0]["hit"]) == pytest.approx(float(attrs(html, "ray")[0]["t"]), rel=1e-9)
    html = page("33_height_field_function.pov", 80, 70, tmp_path_factory)
    field = attrs(html, "height_field")[0]
    assert int(field["cells"]) >= 1
    assert float(field["hit"]) == pytest.approx(float(attrs(html, "ray")[0]["t"]), rel=1e-9)
    assert "the same as the compiled walk" in html


def test_page_is_self_contained(tmp_path_factory):
    """No script, no stylesheet link, no reference outside the page: every src and href is a data URI."""
    for key in (("12_csg_noncontiguous.pov", 80, 60), ("26_iso_max_gradient.pov", 80, 60)):
        html = page(*key, tmp_path_factory)
        assert "http" not in html and "<script" not in html and "<link" not in html
        refs = re.findall(r"(?:src|href)=['\"]([^'\"]*)['\"]", html)
        assert refs and all(r.startswith("data:image/png;base64,") for r in refs)


@pytest.mark.parametrize("scene,camera", [("12_csg_noncontiguous.pov", "perspective"),
                                          ("19_orthographic.pov", "orthographic")])
def test_hit_points_project_back_to_their_pixel(scene, camera):
    """The ray tree is drawn where the camera sees it: the primary hit lands on its pixel's centre."""
    model, opts, o, d = model_and_ray(scene, 50, 40)
    assert ("orthographic" if model.camera.orthographic else model.camera.kind) == camera
    tree = record_pixel(model, opts.width, opts.height, 50, 40)
    assert np.isfinite(tree.rays[0].t)
    assert np.allclose(image_points(model.camera, opts.width, opts.height, tree.rays[0].point), [[50.5, 40.5]])


def test_bad_pixel_bad_scene_and_maps_are_one_line_errors(tmp_path, capsys):
    assert main(["explain", str(SCENES / "01_sphere.pov"), "500", "5", *SIZE, "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip()
    assert "outside the 160x120 image" in err and len(err.splitlines()) == 1
    bad = tmp_path / "bad.pov"
    bad.write_text("#version 3.7;\ncamera { location <0, 0, -4> look_at 0 }\nsphere { 0, 1 pigment { rgb 1 } } }\n")
    assert main(["explain", str(bad), "5", "5", *SIZE, "--out", str(tmp_path)]) == 1
    err = capsys.readouterr().err.strip()
    assert re.match(r"\S*bad\.pov:3:\d+: ", err) and len(err.splitlines()) == 1
    assert main(["explain", str(SCENES / "01_sphere.pov"), "5", *SIZE]) == 1
    assert "usage: povc explain" in capsys.readouterr().err


@pytest.mark.skipif(shutil.which("chromium") is None, reason="Debian's chromium is not installed")
@pytest.mark.parametrize("scene,x,y", [("12_csg_noncontiguous.pov", 80, 60), ("26_iso_max_gradient.pov", 80, 60)])
def test_page_opens_in_headless_chromium(scene, x, y, tmp_path_factory):
    """Chromium renders the page (CSG bars; the isosurface search's pieces) without a console error;
    the screenshot is kept in out/test-artifacts/."""
    html = page(scene, x, y, tmp_path_factory)
    folder = tmp_path_factory.mktemp("chromium")
    (folder / "index.html").write_text(html, encoding="utf-8")
    keep = ROOT / "out" / "test-artifacts"
    keep.mkdir(parents=True, exist_ok=True)
    shot = keep / f"explain_{Path(scene).stem}.png"
    shot.unlink(missing_ok=True)
    proc = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr",
                           f"--user-data-dir={folder / 'profile'}", f"--screenshot={shot}",
                           "--window-size=1100,1800", (folder / "index.html").as_uri()],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "CONSOLE" not in proc.stderr and "Uncaught" not in proc.stderr
    assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and shot.stat().st_size > 20000


def test_maps_agree_with_the_page_and_the_render(tmp_path_factory):
    """Each map's value at a pixel is that pixel's page's: depth the hit's t, normals the forward /
    exact angle, steps the search's evaluations; the gradient map's largest slope is the one the
    render reports against max_gradient."""
    html = page("26_iso_max_gradient.pov", 80, 60, tmp_path_factory)
    iso = attrs(html, "isosurface")[0]
    model, opts, _, _ = model_and_ray("26_iso_max_gradient.pov", 80, 60)
    w, h = opts.width, opts.height
    assert frame_map(model, w, h, "depth").values[60, 80] == float(attrs(html, "ray")[0]["t"])
    angles = dict(re.findall(r"<tr><td>(\w+ / \w+)</td><td data-angle='([^']+)'", html))
    assert frame_map(model, w, h, "normals").values[60, 80] == pytest.approx(float(angles["forward / exact"]),
                                                                             abs=1e-9)
    assert frame_map(model, w, h, "steps").values[60, 80] == int(iso["steps"])
    gradient = frame_map(model, w, h, "gradient").values
    _, stats = trace(model, opts)
    assert np.nanmax(gradient) == pytest.approx(stats["isosurfaces"][0]["gradient_found"], rel=1e-9)
    assert np.nanmax(gradient) > stats["isosurfaces"][0]["max_gradient"]


def test_map_is_written_with_its_range(tmp_path, capsys):
    assert main(["explain", str(SCENES / "20_iso_sphere_torus.pov"), "--map", "steps", "+W80", "+H60",
                 "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert re.search(r"steps: \d+ \.\. \d+ \(the largest at pixel", out)
    assert (tmp_path / "map-steps.png").read_bytes()[:4] == b"\x89PNG"
    assert main(["explain", str(SCENES / "20_iso_sphere_torus.pov"), "--map", "curvature", "+W80", "+H60"]) == 1
    assert "invalid choice: 'curvature'" in capsys.readouterr().err


def test_teaching_builds_its_pages(tmp_path, monkeypatch):
    """make teaching's index links each topic's pixel page and map, all written (one small topic here)."""
    from compare import teaching

    topic = teaching.Topic("csg", "CSG", "text", [("12_csg_noncontiguous.pov", 40, 30, "a shell")],
                           [("20_iso_sphere_torus.pov", "steps")])
    monkeypatch.setattr(teaching, "TOPICS", [topic])
    monkeypatch.setattr(teaching, "SIZE", ("+W80", "+H60"))
    written = teaching.build(tmp_path)
    index = (tmp_path / "index.html").read_text()
    links = re.findall(r"(?:href|src)='([^'#]+)'", index)
    assert links == ["12_csg_noncontiguous-40-30.html", "maps-20_iso_sphere_torus/map-steps.png"]
    assert all((tmp_path / link).is_file() for link in links) and len(written) == 3


def test_iterations_map_counts_the_julia_search_that_renders(monkeypatch):
    """The iterations map counts the fractal's own search (tests/test_julia_kernels.py checks the count
    against the numpy oracle's): pixels whose ray hits the fractal ran more iterations than the ones
    beside it."""
    from tracer.explain_maps import placements
    from tracer.shapes.julia import JuliaFractal

    opts = parse(["+W80", "+H60"])
    model = load(SCENES / "30_julia.pov", opts)
    o, d, _ = model.camera.primary_rays(80, 60)
    (julia, world), = placements(model.objects, JuliaFractal)
    lo, ld = world.inverse_point(o), world.inverse_vector(d)
    compiled_t = julia.crossings(lo, ld)[0]
    values = frame_map(model, 80, 60, "iterations").values
    hits = np.isfinite(compiled_t[:, 0]).reshape(60, 80)
    assert np.all(values[hits] > 0) and np.nanmedian(values[hits]) > np.nanmedian(values[~hits])


def test_removed_sliver_is_marked():
    """Two boxes overlapping by 1e-12: their intersection's one sliver interval is removed by the
    tolerance, and the bars mark it at the tracer's own t."""
    from compare.explain_page import csg_bars_svg
    from tracer import Camera, Scene
    from tracer.csg import Intersection
    from tracer.shapes import Box

    scene = Scene(camera=Camera.look_at(location=(0, 0, -5), look_at=(0, 0, 0)))
    scene.add(Intersection([Box((-1, -1, -1), (1, 1, 1)), Box((-2, -2, -3), (2, 2, -1 + 1e-12))]))
    report = explain_ray(scene, (0, 0, -5), (0, 0, 1))
    row = report.nodes[0]
    assert row.intervals == [] and len(row.untrimmed) == 1
    svg = csg_bars_svg(row, None)
    sliver = re.search(r'class="sliver"[^>]*data-t-in="([^"]+)" data-t-out="([^"]+)"', svg)
    assert (float(sliver.group(1)), float(sliver.group(2))) == row.untrimmed[0]
    assert float(sliver.group(2)) - float(sliver.group(1)) < 1e-9
