"""The fractal patterns (mandel, julia, magnet), image_pattern, density_file, the object pattern, slope
and aoi: values against POV-Ray's own (``function { pattern { ... } }``) or renders, the df3 reader,
the SDL's errors."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics

SCENES = Path(__file__).resolve().parent.parent / "scenes"
PLANE_POINTS = [tuple(p) for p in np.random.default_rng(17).uniform(-1.6, 1.6, (50, 2))] + [
    (0.0, 0.0), (-0.75, 0.1), (0.25, 0.5), (-1.25, 0.02), (0.3, 0.6), (-0.1, 0.9), (1.0, 1.0), (0.37, -0.2)]
POINTS = [(x, y, 0.0) for x, y in PLANE_POINTS]


def _scene(body):
    from sdl import parse_text
    return parse_text("#version 3.7;\n" + body, "t.pov")


def _pigment(block):
    return _scene(f"sphere {{ 0, 1 pigment {{ {block} }} }}").objects[0].texture.pigment


def _values(block, points=POINTS):
    """povc's values of ``pigment { block }`` (its pattern's value, before frequency and map)."""
    from tracer.patterns import PATTERNS
    pig = _pigment(block)
    return PATTERNS[pig.pattern].value(np.array(points, dtype=np.float64), pig, 2)


def test_signed_binomials_are_the_expansion_of_a_complex_power():
    """(a + ib)^e = sum coeff[k] a^(e-k) b^k: even k real, odd k imaginary; the table POV-Ray builds."""
    from tracer.patterns.fractal import signed_binomials
    assert signed_binomials(2).tolist() == [1, 2, -1]
    assert signed_binomials(5).tolist() == [1, 5, -10, -10, 5, 1]
    assert signed_binomials(33)[16] == 1166803110           # C(33, 16), the largest POV-Ray keeps in an int
    z = 0.7 - 0.4j
    for e in range(2, 12):
        c = signed_binomials(e)
        real = sum(c[k] * z.real ** (e - k) * z.imag ** k for k in range(0, e + 1, 2))
        imag = sum(c[k] * z.real ** (e - k) * z.imag ** k for k in range(1, e + 1, 2))
        assert complex(real, imag) == pytest.approx(z ** e)


@pytest.mark.parametrize("exponent", [2, 3, 4, 5, 9])
def test_each_power_step_is_z_to_the_exponent_plus_c(exponent):
    from tracer.patterns.fractal import power_step
    rng = np.random.default_rng(exponent)
    a, b, cr, ci = rng.uniform(-1, 1, (4, 40))
    na, nb = power_step(exponent)(a, b, cr, ci)
    np.testing.assert_allclose(na + 1j * nb, (a + 1j * b) ** exponent + (cr + 1j * ci), rtol=1e-12, atol=1e-12)


def test_escape_counts_and_colourings():
    """The origin never escapes (interior 0: its factor); (1, 1) escapes at the first step (exterior 1: 0),
    0.5 at the fourth (0.75, 1.06, 1.63, 3.15)."""
    pts = np.array([(0.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.5, 0.0, 0.0)])
    assert _values("mandel 20", pts).tolist() == [1.0, 0.0, pytest.approx(3 / 20)]
    assert _values("mandel 20 interior 0, 0.3 exterior 0, 0.7", pts).tolist() == [0.3, 0.7, 0.7]
    # exterior 2: the real part of the first z past |z| = 2: (1 + i)^2 + (1 + i) = 1 + 3i
    assert _values("mandel 20 exterior 2, 0.5", pts)[1] == 0.5
    assert _values("mandel 20 exterior 3, 0.5", pts)[1] == 1.5


# (POV-Ray's pattern functions refuse exterior types 7 and 8: scenes/64_patterns_more.pov has them)
@pytest.mark.parametrize("block", [
    "mandel 30", "mandel 25 exponent 3", "mandel 20 exponent 4 interior 1, 1", "mandel 15 exponent 7 exterior 6, 0.3",
    "mandel 40 interior 6, 0.5 exterior 5, 3", "mandel 40 interior 5, 2 exterior 4, 4",
    "julia <0.353, 0.288>, 30 interior 2, 1", "julia <-0.8, 0.156>, 40 exponent 3 exterior 4, 0.1",
    "julia <0.3, 0.5>, 20 exponent 6 interior 3, 1",
    "magnet 1 mandel 30", "magnet 2 mandel 30 exterior 5, 0.01",
    "magnet 1 julia <0.5, 0.3>, 25 interior 1, 1", "magnet 2 julia <0.2, 0.3>, 30 exterior 2, 0.2",
])
def test_fractal_values_match_povray(povray_pattern_values, block):
    """POV-Ray's own pattern values, through its pattern function, at points of the x-y plane."""
    expected = povray_pattern_values(block, POINTS)
    # a pattern function's value is the pattern's after frequency (fmod 1.00001) and wave, as a pigment's
    ours = _pigment(block).pattern_values(np.array(POINTS))[0]
    np.testing.assert_allclose(ours, expected, atol=2e-10)
    assert len(set(np.round(expected, 6))) > 2            # points inside and out, escaping at several steps


def test_mandel_has_its_default_colours_only_at_exponent_2():
    """POV-Ray gives mandel (exponent 2) its own colour map; mandel 3 .., julia and magnet are grey."""
    from tracer.patterns.fractal import MANDEL_COLOR_MAP
    assert _pigment("mandel 10").color_map is MANDEL_COLOR_MAP
    grey = _pigment("mandel 10 exponent 3").color_map
    assert grey.values.tolist() == [0, 1] and grey.colors[1, :3].tolist() == [1, 1, 1]
    assert _pigment("julia <0, 0>, 10").color_map.values.tolist() == [0, 1]
    mine = _pigment("mandel 10 color_map { [0 rgb 1] [1 rgb 0] } exponent 3").color_map
    assert mine.colors[0, 0] == 1                          # a map of the scene's own stays


@pytest.mark.parametrize("block, message", [
    ("mandel 10 exterior 9, 1", "exterior type 9. Valid types are 0 to 8"),
    ("mandel 10 interior 7, 1", "interior type 7. Valid types are 0 to 6"),
    ("mandel 10 exterior 7, 0.5", "exterior type 7 needs a factor of at least 1"),
    ("magnet 3 mandel 10", "Invalid magnet-mandel pattern type found"),
    ("magnet 0 julia <0, 0>, 10", "Invalid magnet-julia pattern type found"),
    ("magnet 1 mandel 10 exponent 3", "'exponent' is a modifier of mandel and julia only, not of magnet"),
    ("bozo exterior 1, 1", "'exterior' is a modifier of"),
    ("mandel 0", "at least 1 iteration"),
    ("bozo interpolate 1", "'interpolate' is a modifier of density_file only"),
    ('density_file df3 "spiral.df3" interpolate 3', "density_file interpolate 3 is not supported yet"),
    ('image_pattern { png "hf_test.png" filter all 0.5 }', "No matching } in 'image_pattern', filter found instead"),
    ('image_pattern { png "hf_test.png" once gamma 2.2 }', "No matching } in 'image_pattern', gamma found instead"),
    ("object { 3 }", "expected one of 'OBJECT_ID'"),
])
def test_bad_pattern_input_is_reported_where_it_is(block, message):
    from sdl import SceneError, load_scene
    scene = SCENES / f"_bad_pattern_more_{os.getpid()}.pov"   # one per xdist worker
    try:
        scene.write_text(f"#version 3.7;\nsphere {{ 0, 1\n  pigment {{ {block} }} }}\n")
        with pytest.raises(SceneError, match=message) as err:
            load_scene(str(scene))
        assert ":3:" in str(err.value)                       # FILE:LINE:COL of the offending line
    finally:
        scene.unlink()


@pytest.mark.parametrize("block, message", [
    ("pavement number_of_sides 6 number_of_tiles 6", "number_of_tiles of pavement must be between 1 and 5"),
    ("pavement number_of_sides 5", "number_of_sides of pavement must be 3, 4 or 6"),
    ("pavement number_of_sides 4 number_of_tiles 7", "number_of_tiles of pavement must be between 1 and 6"),
    ("pavement number_of_sides 4 number_of_tiles 3 pattern 3", "pattern value for pavement is out of range"),
    ("pavement number_of_sides 3 number_of_tiles 3 pattern 2", r"out of range. max per tile:\(1,1,1,3,4,12\)"),
    ("pavement number_of_sides 6 number_of_tiles 5 pattern 23", r"out of range. max per tile:\(1,1,3,7,22\)"),
    ("pavement number_of_sides 4 exterior 1, 0.5", "pavement's exterior is one number"),
    ("mandel 10 exterior 1", "the fractal patterns' exterior is a type and a factor"),
    ("bozo number_of_tiles 2", "'number_of_tiles' is a modifier of pavement only"),
    ("bozo pattern 2", "'pavement_pattern' is a modifier of pavement only"),
])
def test_bad_pavement_is_reported(block, message):
    from sdl import SceneError
    with pytest.raises(SceneError, match=message):
        _scene(f"sphere {{ 0, 1 pigment {{ {block} }} }}")


def test_pavement_tables_are_povray_s():
    """The outline masks of each pavement, transcribed from POV-Ray: one row per pattern, one entry
    per cell of the period (checked by size and by a few entries)."""
    from tracer.patterns.pavement import DOMINO, HEXOMINOES, PENTOMINOES, SQUARE_PATTERNS, TETROMINOES, TROMINOES
    assert [len(t) for t in (TROMINOES, TETROMINOES, PENTOMINOES, HEXOMINOES)] == list(SQUARE_PATTERNS[2:])
    assert DOMINO == ((0x0E, 0x0B),) and TROMINOES[1] == (0x0E, 0x0D, 0x16, 0x49, 0x07, 0x0B)
    assert {len(r) for r in TETROMINOES} == {16} and {len(r) for r in PENTOMINOES} == {10}
    assert {len(r) for r in HEXOMINOES} == {12}
    assert HEXOMINOES[34] == (0x0A, 0x0D, 0x05, 0x92, 0x68, 0x05, 0x07, 0x0A, 0x0B, 0x0E, 0x0E, 0x0B)
    assert PENTOMINOES[11] == (0x0D, 0x34, 0x07, 0x0D, 0xC1, 0x07, 0x0A, 0x0B, 0x0E, 0x0A)
    assert sum(map(sum, HEXOMINOES)) == 11889 and sum(map(sum, PENTOMINOES)) == 3203      # an edit shows
    from tracer.patterns.pavement import (TRIANGLE_HEXIAMONDS, TRIANGLE_PATTERNS, TRIANGLE_PENTIAMONDS,
                                          TRIANGLE_TETRIAMONDS, TRIANGLE_TRIAMONDS)
    from tracer.patterns.pavement_hexagons import (HEXAGON_DIHEXES, HEXAGON_MONOHEXES, HEXAGON_PATTERNS,
                                                   HEXAGON_PENTAHEXES, HEXAGON_TETRAHEXES, HEXAGON_TRIHEXES)
    assert [len(t) for t in (TRIANGLE_TRIAMONDS, TRIANGLE_TETRIAMONDS, TRIANGLE_PENTIAMONDS,
                             TRIANGLE_HEXIAMONDS)] == list(TRIANGLE_PATTERNS[2:])
    assert [len(t) for t in (HEXAGON_MONOHEXES, HEXAGON_DIHEXES, HEXAGON_TRIHEXES, HEXAGON_TETRAHEXES,
                             HEXAGON_PENTAHEXES)] == [1, 1, 3, 7, 22] == list(HEXAGON_PATTERNS)
    assert [{len(r) for r in t} for t in (HEXAGON_TRIHEXES, HEXAGON_TETRAHEXES, HEXAGON_PENTAHEXES)] == [
        {36}, {48}, {60}]
    assert HEXAGON_DIHEXES[0] == (0x691, 0x3C4, 0x1A2, 0x1A2, 0x3C4, 0x691, 0x5A2, 0x1C4, 0x6080, 0x6080, 0x1C4, 0x5A2)
    assert TRIANGLE_HEXIAMONDS[11] == (0x691, 0x3C4, 0x5A2, 0x5A2, 0x3C4, 0x691, 0x5A2, 0x3C4, 0x691, 0x691, 0x3C4, 0x5A2)


def test_square_pavements_render_as_povray(render_both, tmp_path):
    """Every square pavement (1 to 6 tiles, every pattern), the forms, exteriors and interiors in turn."""
    combos = [(t, n) for t, most in zip(range(1, 7), (1, 1, 2, 5, 12, 35)) for n in range(1, most + 1)]
    boxes = []
    for i, (t, n) in enumerate(combos):
        x0, z0 = -8 + (i % 8) * 2, -7 + (i // 8) * 2
        boxes.append(f"box {{ <{x0 + 0.05}, -1, {z0 + 0.05}>, <{x0 + 1.95}, 0, {z0 + 1.95}> pigment {{ pavement "
                     f"number_of_sides 4 number_of_tiles {t} pattern {n} form {i % 4} exterior {(i // 4) % 3} "
                     f"interior {(i // 2) % 3} color_map {{ Bands }} scale 0.2 translate <{x0 + 0.013}, 0, {z0 + 0.007}> }} "
                     "finish { ambient 1 diffuse 0 } }")
    scene = tmp_path / "pavement.pov"
    scene.write_text("""#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at 0 right x * 16 up z * 14 }
#declare Bands = color_map { [0 rgb <0,0,0.3>] [0.3 rgb <0.2,0.6,1>] [0.6 rgb <1,0.9,0.3>] [1 rgb <0.6,0,0.1>] }
""" + "\n".join(boxes) + "\n")
    reference, ours = render_both(scene, 640, 560)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.9, m
    assert reference.std() > 20


def test_tiling_numbers_are_read_as_povray_reads_them():
    """The integer part as a byte; 0 and above 27 are squares."""
    from tracer.patterns.tiling import tiling_number
    assert [tiling_number(v) for v in (1, 2.9, 0, 28, 255, 258, -254)] == [1, 2, 1, 1, 1, 2, 2]


def test_tilings_render_as_povray(render_both, tmp_path):
    """POV-Ray's pattern functions take no tiling: its values are compared through a render, each
    tiling seen from above through a colour map of many bands (a value off by 1/50 shows); moved
    off the pixel grid, so that no row of pixels runs exactly along a tile's diagonal edge."""
    bands = " ".join(f"[{k / 50} rgb <{k % 2}, {(k // 2) % 2}, {k / 50}>]" for k in range(51))
    corner = lambda n: (2 * ((n - 1) % 6) - 5.9, 2 * ((n - 1) // 6) - 3.9)      # rows of six
    tiles = "\n".join(f"box {{ <{corner(n)[0]}, -1, {corner(n)[1]}>, <{corner(n)[0] + 1.8}, 0, {corner(n)[1] + 1.8}> "
                      f"pigment {{ tiling {n} scale 0.4 translate <0.0131, 0, 0.0077> color_map {{ {bands} }} }} "
                      f"finish {{ ambient 1 diffuse 0 }} }}"
                      for n in range(1, 25))
    scene = tmp_path / "tilings.pov"
    scene.write_text(f"""#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ orthographic location <0.1, 10, 0.1> look_at <0.1, 0, 0.1> right x * 12.4 up z * 9.3 }}
{tiles}
""")
    reference, ours = render_both(scene, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 20


def _write_df3(path, values, dtype):
    sz, sy, sx = values.shape
    path.write_bytes(np.array([sx, sy, sz], ">u2").tobytes() + values.astype(dtype).tobytes())


@pytest.mark.parametrize("dtype, top", [("u1", 255), (">u2", 65535), (">u4", 4294967295)])
def test_df3_cells_and_trilinear_blend(tmp_path, dtype, top):
    """The file's width per value is told by its length; 0 takes the cell, 1 blends (wrapping at the end)."""
    from tracer.patterns import PatternPigment
    from tracer.patterns.density_file import read_df3
    raw = np.arange(24).reshape(2, 3, 4) * (top // 23)
    _write_df3(tmp_path / "g.df3", raw, dtype)
    grid = read_df3(tmp_path / "g.df3")
    assert grid.shape == (2, 3, 4) and grid[1, 2, 3] == raw[1, 2, 3] / top
    pig = PatternPigment("density_file")
    pig.density = grid
    value = lambda pts: pig_value(pig, pts)
    # the cell (x 1, y 2, z 0) and outside the unit cube
    assert value([(0.3, 0.7, 0.2), (1.0, 0.5, 0.5), (-0.01, 0.5, 0.5)]).tolist() == [grid[0, 2, 1], 0.0, 0.0]
    pig.interpolate = 1
    # halfway between cells 1 and 2 along x (cell coordinates 1.5, y 0, z 0)
    assert value([(1.5 / 4, 0.0, 0.0)])[0] == pytest.approx((grid[0, 0, 1] + grid[0, 0, 2]) / 2)
    # past the last cell along x the blend wraps to the first
    assert value([(3.5 / 4, 0.0, 0.0)])[0] == pytest.approx((grid[0, 0, 3] + grid[0, 0, 0]) / 2)


def pig_value(pig, points):
    from tracer.patterns import PATTERNS
    return PATTERNS[pig.pattern].value(np.array(points, dtype=np.float64), pig, 2)


def test_df3_of_a_wrong_size_is_refused(tmp_path):
    from tracer.patterns.density_file import read_df3
    (tmp_path / "bad.df3").write_bytes(np.array([2, 2, 2], ">u2").tobytes() + b"\0" * 5)
    with pytest.raises(ValueError, match="invalid density file size"):
        read_df3(tmp_path / "bad.df3")


def test_density_file_matches_povray(povray_pattern_values):
    pts = [tuple(p) for p in np.random.default_rng(5).uniform(-0.1, 1.1, (40, 3))]
    for block in ('density_file df3 "spiral.df3"', 'density_file df3 "spiral.df3" interpolate 1',
                  'density_file df3 "spiral.df3" interpolate 2'):
        np.testing.assert_allclose(_values(block, pts), povray_pattern_values(block, pts), atol=1e-9)


def test_object_pattern_is_one_inside_the_object():
    """Inside the object 1 (its second colour), outside 0; CSG and transforms as the object has them."""
    pig = _pigment("object { difference { sphere { 0, 1 } sphere { <0.5, 0, 0>, 0.4 } translate x } }")
    pts = [(1.0, 0.0, 0.0), (1.5, 0.0, 0.0), (2.5, 0.0, 0.0), (0.2, 0.0, 0.0), (1.0, 0.9, 0.0), (1.0, 0.0, -0.99)]
    assert pig_value(pig, pts).tolist() == [1, 0, 0, 1, 1, 1]
    assert pig.frequency == 0.0 and pig.color_map.colors[:, :3].tolist() == [[0, 0, 1], [0, 1, 0]]
    coloured = _pigment("object { sphere { 0, 1 } rgb <1, 0, 0>, rgb <0, 0, 1> }")
    assert coloured.color_map.colors[:, :3].tolist() == [[1, 0, 0], [0, 0, 1]]


def test_object_pattern_matches_povray(povray_pattern_values):
    block = "object { union { box { -0.5, 0.5 rotate <20, 30, 0> } sphere { <0.6, 0, 0>, 0.4 } } }"
    pts = [tuple(p) for p in np.random.default_rng(9).uniform(-1, 1.1, (60, 3))]
    expected = povray_pattern_values(block, pts)
    np.testing.assert_array_equal(_values(block, pts), expected)
    assert 0 < expected.sum() < len(pts)


def test_image_pattern_is_the_grey_of_the_picture(tmp_path):
    """Grey by POV-Ray's weights, values as stored (no gamma), 0 outside a once image; use_alpha: 1 - alpha."""
    from PIL import Image
    rgba = np.zeros((1, 2, 4), np.uint8)
    rgba[0, 0] = (255, 0, 0, 255)
    rgba[0, 1] = (0, 0, 255, 51)
    Image.fromarray(rgba, "RGBA").save(tmp_path / "two.png")
    scene = tmp_path / "s.pov"
    for block, expected in (("", [0.297, 0.114, 0.0]), ("use_alpha", [0.0, 0.8, 0.0])):
        scene.write_text(f'#version 3.7;\nsphere {{ 0, 1 pigment {{ image_pattern {{ png "two.png" once {block} }} }} }}')
        from sdl import load_scene
        pig = load_scene(str(scene)).objects[0].texture.pigment
        got = pig_value(pig, [(0.25, 0.5, 0), (0.75, 0.5, 0), (1.5, 0.5, 0)])
        np.testing.assert_allclose(got, expected, atol=1e-12)
        assert pig.frequency == 0.0


def test_fractal_in_a_texture_map_and_the_scene_at_320x240(render_both):
    """The grid of new patterns (a texture_map of julia among them) at the size other scenes are checked at."""
    reference, ours = render_both(SCENES / "64_patterns_more.pov", 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 20


def _surface(normals, directions=None, points=None):
    from tracer.patterns.surface import Surface
    n = np.array(normals, dtype=np.float64)
    n /= np.linalg.norm(n, axis=1)[:, None]
    d = np.tile([0.0, 0.0, 1.0], (len(n), 1)) if directions is None else np.array(directions, np.float64)
    p = np.zeros((len(n), 3)) if points is None else np.array(points, np.float64)
    return Surface(p, n, d)


def _surface_values(block, surface, points=None):
    from tracer.patterns import PATTERNS
    pig = _pigment(block)
    p = np.zeros((len(surface.normal), 3)) if points is None else np.array(points, np.float64)
    return PATTERNS[pig.pattern].value(p, pig, 2, surface)


def test_slope_is_the_normal_s_elevation_towards_the_vector():
    """0 facing away from the vector, 0.5 across it, 1 facing it (just below 1: POV-Ray keeps 1 off)."""
    normals = [(0, -1, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0)]
    got = _surface_values("slope y", _surface(normals))
    np.testing.assert_allclose(got, [0.0, 0.5, 1.0 - 1e-10, 0.75], atol=1e-12)
    # the vector is normalised; a range [lo, hi] stretches to [0, 1] (and the fraction is kept)
    np.testing.assert_allclose(_surface_values("slope { <0, 3, 0>, 0.5, 1 }", _surface(normals[1:3])),
                               [0.0, 1.0 - 1e-10], atol=1e-12)


def test_slope_with_altitude_mixes_the_height_by_the_vectors_lengths():
    pig = _pigment("slope { <0, 3, 0> altitude <0, 1, 0>, 0, 10 }")
    assert pig.slope_len == pytest.approx(0.75) and pig.altitude_len == pytest.approx(0.25)
    assert pig.altitude_mod == (0.0, 10.0)
    got = _surface_values("slope { <0, 3, 0> altitude <0, 1, 0>, 0, 10 }", _surface([(1, 0, 0)]), [(0, 4, 0)])
    assert got[0] == pytest.approx(0.75 * 0.5 + 0.25 * 0.4)


def test_slope_point_at_measures_towards_the_point():
    s = _surface([(0, 1, 0), (0, 1, 0)], points=[(0, 0, 0), (5, 0, 0)])
    got = _surface_values("slope { point_at <0, 5, 0> }", s)
    assert got[0] == pytest.approx(1.0 - 1e-10) and got[1] == pytest.approx(0.75)


def test_aoi_is_the_angle_between_the_normal_and_the_ray():
    """1 head on (the normal faces the ray), 0.5 grazing, 0.75 at 45 degrees."""
    s = _surface([(0, 0, -1), (1, 0, 0), (0, 1, -1)])
    np.testing.assert_allclose(_surface_values("aoi", s), [1.0, 0.5, 0.75], atol=1e-12)


def test_surface_patterns_without_a_surface_are_zero():
    """Where there is no hit (a sky sphere, a pigment function) slope and aoi give 0, as in POV-Ray."""
    pts = [(0.3, 0.2, 0.1), (1.0, -2.0, 3.0)]
    for block in ("slope y", "aoi", "slope { x altitude y }"):
        assert _pigment(block).pattern_values(np.array(pts))[0].tolist() == [0.0, 0.0]


@pytest.mark.parametrize("block, message", [
    ("slope y", "'slope' cannot be a pattern function's pattern"),
    ("aoi", "'aoi' cannot be a pattern function's pattern"),
    ("tiling 2", "'tiling' cannot be a pattern function's pattern"),
    ("mandel 10 exterior 7, 2", "Valid types are 0 to 6"),
])
def test_pattern_functions_refuse_what_povray_s_refuse(block, message):
    """POV-Ray's pattern functions do not parse slope or aoi, nor exterior types 7 and 8."""
    from sdl import SceneError
    with pytest.raises(SceneError, match=message):
        _scene(f"#declare F = function {{ pattern {{ {block} }} }}\nsphere {{ 0, 1 }}")


@pytest.mark.parametrize("block, message", [
    ("slope { 0 }", "Zero length for both slope and gradient"),
    ("slope { point_at <0, 1, 0> altitude y }", "expected"),
])
def test_bad_slope_is_reported(block, message):
    from sdl import SceneError
    with pytest.raises(SceneError, match=message):
        _pigment(block)


def test_surface_patterns_send_the_scene_to_numpy():
    """The whole-tree kernel records the point only: scenes with slope or aoi are traced by numpy."""
    from tracer.patterns import Solid
    assert _pigment("slope y").needs_surface and _pigment("aoi").needs_surface
    assert not _pigment("bozo").needs_surface and not Solid((1, 1, 1)).needs_surface
    assert _pigment("bozo pigment_map { [0 rgb 1] [1 aoi] }").needs_surface
    assert _pigment("pigment_pattern { slope x }").needs_surface


def test_slope_and_aoi_render_as_povray(render_both, tmp_path):
    """On curved surfaces, under a normal pattern, reflected, in maps, and in the shadow of a clear sphere."""
    scene = tmp_path / "slope.pov"
    scene.write_text("""#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0, 0> }
light_source { <4, 8, -6> color rgb 1 }
#declare M = color_map { [0 rgb <0,0,0.5>] [0.5 rgb <0,1,0>] [0.8 rgb <1,1,0>] [1 rgb <1,0,0>] }
sphere { <-2, 0, 0>, 0.9 pigment { slope y color_map { M } } normal { bumps 0.6 scale 0.2 } }
sphere { <0, 0, 0>, 0.9 pigment { aoi color_map { M } } finish { reflection 0.5 } }
sphere { <2, 0.3, 0>, 0.9 pigment { slope x color_map { [0 rgbf <1,0,0,0.9>] [1 rgbt <0,0,1,0.5>] } } }
torus { 1.2, 0.3 rotate x*90 translate <0, 0.5, 3> pigment { slope { point_at <0, 3, -3> } color_map { M } } }
plane { y, -1 texture { aoi texture_map { [0.6 pigment { rgb 1 } finish { reflection 0.3 }]
                                          [1 pigment { slope { y, 0, 2 } color_map { M } }] } } }
""")
    reference, ours = render_both(scene, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 20


def test_image_pattern_of_a_palette_image_is_its_colours_grey(tmp_path, povray_pattern_values):
    """POV-Ray 3.7 takes the grey of a palette PNG's or GIF's colours, never the index (its
    use_index too gives the grey in an image_pattern), and a gamma after the file decodes them."""
    block = 'image_pattern { png "mtmandj.png" }'
    pts = [(0.001, 0.999, 0.0), (0.3, 0.6, 0.0), (0.71, 0.42, 0.0)]
    np.testing.assert_allclose(_values(block, pts), povray_pattern_values(block, pts), atol=1e-6)
    from PIL import Image
    index = (np.arange(64).reshape(8, 8) % 7).astype(np.uint8)
    palette = [v for k in range(256) for v in ((k * 97) % 256, (k * 53) % 256, (255 - k * 31) % 256)]
    picture = Image.fromarray(index, "P")
    picture.putpalette(palette)
    picture.save(tmp_path / "p.gif")
    pts = [(0.07, 0.93, 0.0), (0.4, 0.55, 0.0), (0.81, 0.12, 0.0)]
    from sdl import parse_text
    from tracer.patterns import PATTERNS
    for block in ('image_pattern { gif "p.gif" use_index }', 'image_pattern { gif "p.gif" gamma 2.2 once }'):
        scene = parse_text(f"#version 3.7;\nsphere {{ 0, 1 pigment {{ {block} }} }}", str(tmp_path / "t.pov"))
        pig = scene.objects[0].texture.pigment
        ours = PATTERNS[pig.pattern].value(np.array(pts), pig, 2)
        np.testing.assert_allclose(ours, povray_pattern_values(block, pts), atol=1e-6)


def test_tricubic_density_wraps_as_povray_s_unsigned_cells(tmp_path, povray_pattern_values):
    """Sizes not powers of two: one cell before the first is (2^64 - 1) mod size, as POV-Ray's size_t
    arithmetic makes it; near that edge the blend matches POV-Ray's only so."""
    raw = np.random.default_rng(2).integers(0, 256, (6, 3, 5))
    _write_df3(tmp_path / "odd.df3", raw, "u1")
    pts = [tuple(p) for p in np.random.default_rng(4).uniform(0.0, 1.0, (40, 3))] + [(0.01, 0.02, 0.03)]
    from tracer.patterns import PatternPigment
    from tracer.patterns.density_file import read_df3
    pig = PatternPigment("density_file")
    pig.density, pig.interpolate = read_df3(tmp_path / "odd.df3"), 2
    expected = povray_pattern_values('density_file df3 "odd.df3" interpolate 2', pts)
    np.testing.assert_allclose(pig.pattern_values(np.array(pts))[0], expected, atol=1e-6)


def test_object_pattern_with_pigments_renders_as_povray(render_both, tmp_path):
    """object { OBJ pigment { .. } pigment { .. } }, and with one pigment (the other the default's)."""
    scene = tmp_path / "object.pov"
    scene.write_text("""#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at 0 }
light_source { <4, 8, -6> color rgb 1 }
#declare S = union { sphere { <0.5, 0, 0>, 0.7 } box { <-1, -0.3, -0.3>, <0, 0.3, 0.3> } rotate y*30 }
box { <-2, -0.1, -2>, <2, 0.1, 2> pigment { object { S color rgb <1, 0.8, 0.2> color rgb <0.2, 0.3, 1> } } }
sphere { <0, 1.2, 0>, 0.8 pigment { object { S pigment { bozo scale 0.2 } pigment { checker rgb 1, rgb <1,0,0> scale 0.2 } }
                                    scale 1.4 translate y } }
sphere { <-1.5, 1.2, 0>, 0.5 pigment { object { S pigment { rgb <0.5,0,0.5> } } translate <-1.5, 1, 0> } }
""")
    reference, ours = render_both(scene, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_penrose_tilings_render_as_povray(render_both, tmp_path):
    """tiling 25 (pentagons), 26 (kites and darts) and 27 (rhombs), around their centres, through many bands."""
    bands = " ".join(f"[{k / 50} rgb <{k % 2}, {(k // 2) % 2}, {k / 50}>]" for k in range(51))
    tiles = "\n".join(f"box {{ <{3.4 * k - 5}, -1, -3.7>, <{3.4 * k - 1.7}, 0, 3.7> pigment {{ tiling {n} scale 0.4 "
                      f"translate <{3.4 * k - 3.35}, 0, 0> color_map {{ {bands} }} }} finish {{ ambient 1 diffuse 0 }} }}"
                      for k, n in enumerate((25, 26, 27)))
    scene = tmp_path / "penrose.pov"
    scene.write_text(f"""#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ orthographic location <0, 10, 0> look_at 0 right x * 10 up z * 7.5 }}
{tiles}
""")
    reference, ours = render_both(scene, 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 20


def test_triangle_pavements_render_as_povray(render_both, tmp_path):
    """Every triangle pavement (1 to 6 triangles, every pattern), the forms, exteriors and interiors in turn
    (boxes' edges between pixel centres: a ray along an edge may fall either way)."""
    combos = [(t, n) for t, most in zip(range(1, 7), (1, 1, 1, 3, 4, 12)) for n in range(1, most + 1)]
    boxes = []
    for i, (t, n) in enumerate(combos):
        x0, z0 = -6 + (i % 6) * 2, -4 + (i // 6) * 2
        boxes.append(f"box {{ <{x0 + 0.05}, -1, {z0 + 0.05}>, <{x0 + 1.95}, 0, {z0 + 1.95}> pigment {{ pavement "
                     f"number_of_sides 3 number_of_tiles {t} pattern {n} form {i % 3} exterior {(i // 3) % 3} "
                     f"interior {(i // 2) % 3} color_map {{ Bands }} scale 0.25 translate <{x0 + 0.013}, 0, {z0 + 0.007}> }} "
                     "finish { ambient 1 diffuse 0 } }")
    scene = tmp_path / "triangles.pov"
    scene.write_text("""#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at 0 right x * 12 up z * 8 }
#declare Bands = color_map { [0 rgb <0,0,0.3>] [0.3 rgb <0.2,0.6,1>] [0.6 rgb <1,0.9,0.3>] [1 rgb <0.6,0,0.1>] }
""" + "\n".join(boxes) + "\n")
    reference, ours = render_both(scene, 480, 320)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.9, m
    assert reference.std() > 20


def test_hexagon_pavements_render_as_povray(render_both, tmp_path):
    """Every hexagon pavement (1 to 5 hexagons, every pattern), the forms and interiors in turn."""
    combos = [(t, n) for t, most in zip(range(1, 6), (1, 1, 3, 7, 22)) for n in range(1, most + 1)]
    boxes = []
    for i, (t, n) in enumerate(combos):
        x0, z0 = -9 + (i % 9) * 2, -4 + (i // 9) * 2
        boxes.append(f"box {{ <{x0 + 0.05}, -1, {z0 + 0.05}>, <{x0 + 1.95}, 0, {z0 + 1.95}> pigment {{ pavement "
                     f"number_of_sides 6 number_of_tiles {t} pattern {n} form {i % 3} exterior {(i // 3) % 3} "
                     f"interior {(i // 2) % 3} color_map {{ Bands }} scale 0.15 translate <{x0 + 0.013}, 0, {z0 + 0.007}> }} "
                     "finish { ambient 1 diffuse 0 } }")
    scene = tmp_path / "hexagons.pov"
    scene.write_text("""#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 10, 0> look_at 0 right x * 18 up z * 8 }
#declare Bands = color_map { [0 rgb <0,0,0.3>] [0.3 rgb <0.2,0.6,1>] [0.6 rgb <1,0.9,0.3>] [1 rgb <0.6,0,0.1>] }
""" + "\n".join(boxes) + "\n")
    reference, ours = render_both(scene, 720, 320)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.9, m
    assert reference.std() > 20
