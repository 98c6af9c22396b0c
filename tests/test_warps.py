"""Warps (warp { ... }): each type at hand-computed points, the order POV-Ray keeps them in with
transforms and turbulence, their values against POV-Ray's, and the errors of bad warps."""
from __future__ import annotations

import numpy as np
import pytest

from sdl.errors import SceneError
from sdl.loader import parse_declarations, parse_text
from tracer.patterns.warps import (BlackHoleWarp, CubicWarp, CylindricalWarp, PlanarWarp, RepeatWarp, SphericalWarp,
                                   ToroidalWarp, TurbulenceWarp, warp_points, warp_randoms)
from tracer.transform import IDENTITY, Transform

RNG_POINTS = np.random.default_rng(11).uniform(-2.5, 2.5, (40, 3))


def _pigment(block):
    """The pigment ``pigment { BLOCK }`` compiles to."""
    return parse_declarations(f"#version 3.7;\n#declare P = pigment {{ {block} }}\n")["P"]


def _one(warp, point):
    return warp.warp_points(np.array([point], dtype=np.float64))[0]


# ------------------------------------------------------------------ each warp at a point

def test_repeat_copies_the_first_block_flipping_odd_ones_and_moving_each_by_its_offset():
    """Block 1 of width 1 along x, flipped in x: x 1.25 -> 0.75; y moved by one offset."""
    warp = RepeatWarp(0, 1.0, offset=(0, 1, 0), flip=(-1, 1, 1))
    np.testing.assert_allclose(_one(warp, (1.25, 0.3, 0.0)), (0.75, 1.3, 0.0))
    # block -1 is odd too; block 2 is even, not flipped, moved by two offsets
    np.testing.assert_allclose(_one(warp, (-0.25, 0.0, 0.0)), (0.25, -1.0, 0.0))     # 0.75, mirrored
    np.testing.assert_allclose(_one(warp, (2.5, 0.0, 0.0)), (0.5, 2.0, 0.0))


def test_black_hole_samples_farther_out_by_its_falloff_and_strength():
    """At half the radius the strength is 0.5^2: the point moves out by a quarter of its distance."""
    hole = BlackHoleWarp((0, 0, 0), 1.0)
    np.testing.assert_allclose(_one(hole, (0.5, 0, 0)), (0.625, 0, 0))
    np.testing.assert_allclose(_one(hole, (1.5, 0, 0)), (1.5, 0, 0))      # outside: untouched
    hole.inverted = True
    np.testing.assert_allclose(_one(hole, (0.5, 0, 0)), (0.375, 0, 0))
    hole.inverted, hole.strength = False, 100.0                          # clipped to 1: twice as far
    np.testing.assert_allclose(_one(hole, (0.5, 0, 0)), (1.0, 0, 0))


def test_black_hole_repeat_puts_a_hole_in_every_block():
    hole = BlackHoleWarp((0.5, 0.5, 0.5), 0.5)
    hole.repeat, hole.repeats = np.array([2.0, 0.0, 0.0]), True
    assert hole.check_repeat() == []
    np.testing.assert_allclose(_one(hole, (4.75, 0.5, 0.5)), (4.75 + 0.25 * 0.5 ** 2, 0.5, 0.5))


def test_black_hole_repeat_too_small_is_enlarged_with_povray_warning():
    hole = BlackHoleWarp((0.1, 0, 0), 0.5)
    hole.repeat, hole.repeats = np.array([0.6, 0.0, 0.0]), True
    warnings = hole.check_repeat()
    assert hole.center[0] == 0.5 and hole.repeat[0] == 1.0
    assert warnings == ["Black Hole repeat vector X too small ; increased to 1"]


def test_warp_randoms_are_mt19937_default_seed_over_two_to_the_32():
    """std::mt19937's first output with its default seed is 3499211612 (the C++ standard's check value
    is the 10000th: 4123659995)."""
    r = warp_randoms()
    assert len(r) == 32768 and r[0] == 3499211612 / 2 ** 32
    raw = np.random.RandomState(5489).randint(0, 2 ** 32, size=10000, dtype=np.uint32)
    assert raw[-1] == 4123659995


def test_cylindrical_spherical_toroidal_map_angles_to_turns():
    np.testing.assert_allclose(_one(CylindricalWarp(), (0, 0.3, 1)), (0.25, 0.3, 1))
    np.testing.assert_allclose(_one(CylindricalWarp(dist_exp=1), (0, 0.3, 2)), (0.5, 0.3, 2))
    np.testing.assert_allclose(_one(SphericalWarp(), (0, 0, 2)), (0.25, 0.5, 2))
    np.testing.assert_allclose(_one(SphericalWarp(), (-1, 0, 0)), (0.5, 0.5, 1))
    np.testing.assert_allclose(_one(ToroidalWarp(), (2, 0, 0)), (0, 0.5, 1))
    np.testing.assert_allclose(_one(ToroidalWarp(major_radius=2), (0, -0.5, 2)), (0.25, 0.25, 0.5))
    # the axis (cylindrical, toroidal) and the origin (spherical) stay where they are
    np.testing.assert_allclose(_one(CylindricalWarp(), (0, 0.7, 0)), (0, 0.7, 0))
    np.testing.assert_allclose(_one(SphericalWarp(), (0, 0, 0)), (0, 0, 0))


def test_orientation_turns_the_mapped_point_as_povray_does():
    """Orientation <0, 1, 0>: (u, v, w) -> (u, -w, v)."""
    np.testing.assert_allclose(_one(CylindricalWarp(orientation=(0, 1, 0)), (0, 0.3, 1)), (0.25, -1, 0.3))
    np.testing.assert_allclose(_one(PlanarWarp(), (1, 2, 3)), (1, 2, 0))
    np.testing.assert_allclose(_one(PlanarWarp((0, 1, 0), 0.5), (1, 2, 3)), (1, -0.5, 2))


def test_cubic_unfolds_each_face():
    np.testing.assert_allclose(_one(CubicWarp(), (1, 0.5, 0)), (0.625, 1 / 3 + 0.25, 1))
    np.testing.assert_allclose(_one(CubicWarp(), (0, 0, -2)), (0.875, 0.5, 2))
    np.testing.assert_allclose(_one(CubicWarp(), (0, -3, 0)), (0.375, 1 / 6, 3))


def test_turbulence_warp_clamps_octaves_and_moves_points():
    warp = TurbulenceWarp(0.5, octaves=20)
    assert warp.octaves == 10
    moved = warp.warp_points(RNG_POINTS)
    assert np.abs(moved - RNG_POINTS).max() > 0.05
    np.testing.assert_array_equal(TurbulenceWarp(0.0).warp_points(RNG_POINTS), RNG_POINTS)


def test_warped_points_are_clamped_to_povray_coordinate_limit():
    out = warp_points([Transform.scale(1e-20)], np.array([[1.0, -1.0, 0.0]]))
    np.testing.assert_array_equal(out, [[1e17, -1e17, 0.0]])


# ------------------------------------------------------------------ the order of a pattern's list

def test_later_warps_and_transforms_act_first_consecutive_transforms_as_one():
    pig = _pigment("bozo warp { repeat x } scale 2 translate y warp { cubic } rotate 10 * z")
    kinds = [type(s).__name__ for s in pig.warps]
    assert kinds == ["CubicWarp", "Transform", "RepeatWarp"]
    assert pig.transform is not IDENTITY                       # the rotate, written last: undone first
    p = RNG_POINTS
    expected = RepeatWarp(0, 1.0).warp_points(
        (Transform.scale(2).then(Transform.translate((0, 1, 0)))).inverse_point(
            CubicWarp().warp_points(Transform.rotate((0, 0, 10)).inverse_point(p))))
    np.testing.assert_allclose(pig.pattern_point(p), expected)


def test_a_textures_transform_acts_before_its_pigments_warps():
    scene = parse_text("#version 3.7;\ncamera { location -5 look_at 0 }\n"
                       "sphere { 0, 1 texture { pigment { bozo warp { repeat x } } scale 3 } }\n")
    texture = scene.objects[0].texture
    pig = texture.pigment
    q = texture.transform.inverse_point(RNG_POINTS) if texture.transform is not IDENTITY else RNG_POINTS
    np.testing.assert_allclose(pig.pattern_point(q), RepeatWarp(0, 1.0).warp_points(RNG_POINTS / 3))


BLOCKS = [
    "warp { repeat x * 0.7 flip <1, 0, 1> offset <0.1, 0.2, 0.3> }",
    "warp { black_hole <0.5, 0.2, 0>, 1.5 falloff 1.3 strength 0.8 }",
    "warp { black_hole <0.2, 0.3, 0.4>, 0.3 repeat <0.8, 0.9, 1> turbulence <0.2, 0.1, 0.3> inverse }",
    "warp { turbulence <0.5, 0.3, 0.2> octaves 3 omega 0.6 lambda 2.5 }",
    "warp { cylindrical orientation <0, 1, 1> dist_exp 0.5 }",
    "warp { spherical dist_exp 1 }",
    "warp { toroidal major_radius 0.8 orientation <1, 0.5, 0> }",
    "warp { planar <1, 1, 0>, 0.3 }",
    "warp { cubic }",
    "warp { repeat y } rotate 30 * x warp { spherical } scale 0.5",
]


@pytest.mark.parametrize("warp", BLOCKS)
def test_warped_points_match_povray(povray_pattern_values, warp):
    """POV-Ray's gradient x, y and z after the warp, moved by 500 and scaled by 1000 (undone in that order),
    give the warped point's coordinates (w / 1000 + 0.5): ours must be the same."""
    points = [tuple(p) for p in RNG_POINTS]
    ours = _pigment(f"gradient x {warp}").pattern_point(RNG_POINTS)
    for axis, name in enumerate("xyz"):
        values = povray_pattern_values(f"gradient {name} scale 1000 translate 500 * {name} {warp}", points)
        np.testing.assert_allclose((values - 0.5) * 1000, ours[:, axis], atol=2e-6)


def test_pattern_turbulence_comes_after_every_warp_as_in_povray(povray_pattern_values):
    """A pattern's own turbulence is applied last, wherever it is written among the warps."""
    block = "bozo turbulence 0.5 warp { repeat x * 0.7 } scale 2 warp { black_hole 0, 2 } rotate 30 * z octaves 3"
    points = [tuple(p) for p in RNG_POINTS]
    expected = povray_pattern_values(block, points)
    ours = _pigment(block + " color_map { [0 rgb 0] [1 rgb 1] }").colors(RNG_POINTS)[:, 0]
    np.testing.assert_allclose(ours, expected, atol=2e-6)


def test_checker_takes_its_own_turbulence_after_its_warps():
    pig = _pigment("checker rgb 0 rgb 1 turbulence 0.4 octaves 2 warp { repeat x }")
    assert pig.warps and pig.classic_turbulence.octaves == 2 and pig.is_warped
    expected = TurbulenceWarp(0.4, octaves=2).warp_points(RepeatWarp(0, 1.0).warp_points(RNG_POINTS))
    np.testing.assert_allclose(pig.pattern_point(RNG_POINTS), expected)


def test_checker_turbulence_and_warps_match_povray(povray_pattern_values):
    """A checker's own turbulence (POV-Ray warps it like any pattern's: last) with warps and transforms."""
    block = "checker turbulence 0.3 octaves 4 warp { repeat x * 1.3 flip y } scale 0.4 warp { spherical }"
    points = [tuple(p) for p in RNG_POINTS]
    expected = povray_pattern_values(block, points)
    ours = _pigment(block).values_and_point(RNG_POINTS)[0]
    np.testing.assert_array_equal(ours, expected)
    assert 0 < expected.sum() < len(expected)


def test_an_average_texture_hands_its_entries_the_warped_point():
    scene = parse_text("#version 3.7;\ncamera { location -5 look_at 0 }\n"
                       "sphere { 0, 1 texture { average texture_map { [1 pigment { rgb 1 }] [1 pigment { rgb 0 }] }"
                       " warp { repeat x } scale 2 } }\n")
    average = scene.objects[0].texture
    value, q = average.point_for_entries(RNG_POINTS)
    np.testing.assert_allclose(q, RepeatWarp(0, 1.0).warp_points(RNG_POINTS / 2))
    assert average.linear_transform().matrix[0, 0] == 2


def test_a_plain_colour_ignores_its_warps():
    pig = _pigment("rgb <1, 0, 0> warp { repeat x }")
    assert pig.is_constant and not pig.warps


# ------------------------------------------------------------------ errors

@pytest.mark.parametrize("body, column, message", [
    ("pigment { bozo warp { bozo } }", 37, "expected one of 'black_hole', 'cubic'"),
    ("pigment { bozo warp { } }", 37, "but found '}'"),
    ("pigment { bozo warp { repeat <1, 1, 0> } }", 45, "Can only repeat along 1 axis"),
    ("pigment { bozo warp { repeat 0 } }", 44, "No axis specified in repeat"),
    ("pigment { bozo warp { cylindrical major_radius 2 } }", 49, "'major_radius' is not an option of a cylindrical"),
    ("pigment { bozo warp { spherical orientation 0 } }", 47, "orientation cannot be the zero vector"),
    ("normal { bumps warp { repeat 0 } }", 44, "No axis specified in repeat"),
    ("texture { pigment { bozo } warp { repeat x } }", 42, "found 'warp'"),
])
def test_bad_warps_are_reported_at_their_place(body, column, message):
    with pytest.raises(SceneError) as e:
        parse_text(f"#version 3.7;\ncamera {{ location <0, 0, -4> look_at 0 }}\nsphere {{ 0, 1 {body} }}\n",
                   "bad.pov")
    assert str(e.value).startswith(f"bad.pov:3:{column}: ") and message in str(e.value), str(e.value)
