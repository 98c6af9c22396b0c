"""text { ttf ... }: fonts read as POV-Ray reads them (tracer/fonts.py) and the glyph primitive
(tracer/shapes/text.py).

The glyph's kernel functions are called as plain Python here (they are numba's input), so
these tests need no compiled kernels; the whole shape is compared with POV-Ray by
scenes/55_text.pov in tests/test_scenes.py.  The inside test is checked against
matplotlib's point-in-polygon on the outline flattened finely, away from its edges.
"""
import math

import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.csg import Union
from tracer.fonts import ARC, INTERNAL_FONTS, Font
from tracer.shapes import text
from tracer.shapes.text import Glyph
from sdl.paths import POVRAY_INCLUDE_DIRS

FONTS = POVRAY_INCLUDE_DIRS[0] if POVRAY_INCLUDE_DIRS else None
pytestmark = pytest.mark.skipif(FONTS is None, reason="POV-Ray's fonts are not installed")


def font(name="timrom.ttf", charset="ascii"):
    return Font(f"{FONTS}/{name}", charset)


def polygon(segments, steps=64):
    """The outline as closed polylines (arcs sampled finely), one per contour."""
    points = []
    for kind, x0, y0, x1, y1, x2, y2 in segments:
        if kind == ARC:
            s = np.linspace(0, 1, steps, endpoint=False)
            points += list(zip((1 - s) ** 2 * x0 + 2 * s * (1 - s) * x1 + s * s * x2,
                               (1 - s) ** 2 * y0 + 2 * s * (1 - s) * y1 + s * s * y2))
        else:
            points.append((x0, y0))
    return np.array(points)


def test_font_tables_as_povray_reads_them():
    f = font()
    assert f.units_per_em == 1000
    a, v = f.glyph(ord("A")), f.glyph(ord("V"))
    kx, ky = f.kern(a.index, v.metrics)
    assert kx < 0 and ky == 0                       # timrom kerns the pair AV
    assert f.kern(v.index, v.metrics) == (0, 0)
    space = f.glyph(ord(" "))
    assert len(space.segments) == 0 and space.box == (0, 0, 0, 0)


def test_layout_spacing_kerning_and_offset():
    f = font()
    unit = 1.0 / f.units_per_em
    a, v = f.glyph(ord("A")), f.glyph(ord("V"))
    (g0, p0), (g1, p1) = f.layout([ord("A"), ord("V")], (0.0, 0.0, 0.0))
    assert p0 == (-a.box[0] * unit, 0.0)            # the first glyph's left edge at x = 0
    kx, _ = f.kern(a.index, v.metrics)
    first_width = (f.advance[a.metrics] - f.left_bearing[a.metrics]) * unit
    assert p1[0] == pytest.approx(first_width + (f.left_bearing[v.metrics] - v.box[0] + kx) * unit)
    # the offset is added after every glyph; its z is never used
    (_, q0), (_, q1) = f.layout([ord("A"), ord("V")], (0.5, 0.25, 3.0))
    assert q0 == p0 and q1 == pytest.approx((p1[0] + 0.5, 0.25))


def test_glyphs_are_cached_per_font_by_character_and_index():
    f = font()
    assert f.glyph(ord("A")) is f.glyph(ord("A"))
    assert len(f.glyph(ord("B")).segments) > 0


@pytest.mark.parametrize("name,char", [("timrom.ttf", "B"), ("timrom.ttf", "g"), ("cyrvetic.ttf", "&"),
                                       ("crystal.ttf", "Q")])
def test_inside_matches_point_in_polygon(name, char):
    from matplotlib.path import Path
    outline = font(name).glyph(ord(char))
    par = Glyph(outline, 1.0).parameter_row()
    (x0, y0, x1, y1) = (v / font(name).units_per_em for v in outline.box)
    rng = np.random.default_rng(3)
    points = rng.uniform((x0, y0), (x1, y1), (400, 2))
    # the even-odd rule over every contour, as POV-Ray counts crossings
    paths = []
    start = 0
    segments = outline.segments
    # contours: a segment ends where the next one does not start
    for k in range(len(segments)):
        last = k == len(segments) - 1 or not np.allclose(segments[k + 1, 1:3], segments[k, 5:7])
        if last:
            paths.append(Path(polygon(segments[start:k + 1], 256)))
            start = k + 1
    checked = 0
    for x, y in points:
        near = min(np.min(np.hypot(*(p.vertices - (x, y)).T)) for p in paths)
        if near < 3e-3:
            continue
        expected = sum(p.contains_point((x, y)) for p in paths) % 2 == 1
        assert text.inside_outline(par, 0, x, y) == expected, (x, y)
        checked += 1
    assert checked > 200


def test_a_ray_along_z_enters_the_front_face_and_leaves_the_back():
    outline = font().glyph(ord("I"))
    par = Glyph(outline, 0.5).parameter_row()
    x = 0.5 * (outline.box[0] + outline.box[2]) / 1000
    ts, parts = np.empty(32), np.empty(32, np.int64)
    n, inside = text.crossings(par, 0, x, 0.3, -2.0, 0.0, 0.0, 1.0, ts, parts)
    assert (n, inside) == (2, False)
    assert list(ts[:2]) == pytest.approx([2.0, 2.5]) and list(parts[:2]) == [0, 1]
    assert text.normal(par, 0, x, 0.3, 0.0, 0) == (0.0, 0.0, -1.0)
    assert text.first(par, 0, x, 0.3, -2.0, 0.0, 0.0, 1.0, 0.0, math.inf, np.empty(4)) == (2.0, 0)
    # from inside the glyph, only the way out
    n, inside = text.crossings(par, 0, x, 0.3, 0.2, 0.0, 0.0, 1.0, ts, parts)
    assert (n, inside) == (1, True)


def test_walls_crossed_sideways_with_normals_across_the_ray():
    outline = font().glyph(ord("O"))
    par = Glyph(outline, 0.5).parameter_row()
    ts, parts = np.empty(32), np.empty(32, np.int64)
    d = np.array([1.0, 0.001, 0.0])
    n, inside = text.crossings(par, 0, -1.0, 0.35, 0.25, *d, ts, parts)
    assert n == 4 and not inside                    # the outer wall, the hole, the outer wall
    for t, part in zip(ts[:n], parts[:n]):
        normal = np.array(text.normal(par, 0, *(np.array([-1.0, 0.35, 0.25]) + t * d), part))
        assert part >= text.FACES and normal[2] == 0.0
        assert abs(normal @ d) / np.linalg.norm(normal) > 0.9     # the walls face along the ray
    t, part = text.first(par, 0, -1.0, 0.35, 0.25, *d, ts[0] + 1e-9, math.inf, np.empty(4))
    assert (t, part) == (ts[1], parts[1])


def test_sdl_text_is_a_union_of_placed_glyphs(tmp_path):
    scene = tmp_path / "t.pov"
    scene.write_text('text { ttf "timrom.ttf" "A V" 0.25, <0.1, 0, 0> translate x }\n'
                     'text { internal 2 "Z" 1, 0 }\n')
    first, second = load_scene(str(scene)).objects
    assert isinstance(first, Union) and len(first.items) == 2        # the space has no glyph
    assert all(isinstance(g, Glyph) and g.thickness == 0.25 for g in first.items)
    x0 = first.items[0].transform.point(np.zeros((1, 3)))[0, 0]
    x1 = first.items[1].transform.point(np.zeros((1, 3)))[0, 0]
    assert x1 - x0 > 0.5                             # A, a space and the offset twice apart
    assert second.items[0].outline.index == font(INTERNAL_FONTS[2]).glyph(ord("Z")).index


def test_font_name_without_extension_and_unicode_escape(tmp_path):
    scene = tmp_path / "t.pov"
    scene.write_text('text { ttf "crystal" "\\u0041" 1, 0 }\n')
    (node,) = load_scene(str(scene)).objects
    assert node.items[0].outline.index == font("crystal.ttf").glyph(ord("A")).index


def test_charset_utf8_keeps_code_points(tmp_path):
    scene = tmp_path / "t.pov"
    scene.write_text('global_settings { charset utf8 }\ntext { ttf "timrom.ttf" "é" 1, 0 }\n', encoding="utf-8")
    (node,) = load_scene(str(scene)).objects
    assert len(node.items) == 1


@pytest.mark.parametrize("body,message", [
    ('text { ttf "no_such_font.ttf" "a" 1, 0 }', "cannot find font file 'no_such_font.ttf'"),
    ('text { ttf "timrom.ttf" 3 1, 0 }', "but found '3'"),
])
def test_sdl_errors_name_the_place(tmp_path, body, message):
    scene = tmp_path / "bad.pov"
    scene.write_text("\n" + body)
    with pytest.raises(SceneError) as e:
        load_scene(str(scene))
    assert message in str(e.value) and "bad.pov:2:" in str(e.value)
