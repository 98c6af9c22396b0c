"""normal { PATTERN ... } for every pattern: POV-Ray's general method, the patterns with a normal
function of their own (ripples, waves, quilted, facets, bump_map), slope_map, normal_map, average,
the SDL that makes them and its errors, and whole scenes against POV-Ray."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, parse_text
from tracer import IDENTITY, Transform
from tracer.noise import dnoise
from tracer.normal_patterns import PYRAMID, hermite, slope_values
from tracer.normals import Normal, perturb
from tracer.patterns import PatternPigment, ripples
from tracer.patterns.cellular import CRACKLE_NEIGHBOURS, nuclei
from tracer.patterns.ripples import wave_sources

SCENES = Path(__file__).resolve().parent.parent / "scenes"
DISTRIBUTION = Path("/usr/share/povray-3.7/scenes")

P = np.array([[0.3, 0.7, -1.2], [2.5, -0.4, 0.9], [-0.35, 0.05, 0.6]])
N = np.array([[0.0, 1.0, 0.0], [0.6, 0.0, -0.8], [0.0, 0.0, -1.0]])


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def general_method(values, amount=0.5, accuracy=0.02):
    """The oracle: the pattern's value at the four tetrahedron corners pushes the normal along each."""
    delta = float(np.float32(accuracy))
    push = np.zeros_like(P)
    for corner in PYRAMID:
        push += (values(P + delta * corner) * amount * -5.0 * 0.02 / delta)[:, None] * corner
    return push


def gradient_x(v):
    """POV-Ray's gradient value along a unit direction: the distance, wrapped above 1 (then the ramp in [0, 1))."""
    v = np.where(v > 1.0, np.fmod(v, 1.0), v)
    return np.where(v < 0.0, v - np.floor(v), v)


# -- data -----------------------------------------------------------------------------------

def test_pyramid_is_a_regular_tetrahedron_of_unit_corners():
    """POV-Ray's Pyramid_Vect, transcribed: four unit corners summing to zero, 109.47 degrees apart."""
    assert PYRAMID.shape == (4, 3)
    assert np.allclose(np.linalg.norm(PYRAMID, axis=1), 1.0, atol=1e-8)
    assert np.allclose(PYRAMID.sum(axis=0), 0.0, atol=1e-8)
    dots = PYRAMID @ PYRAMID.T
    assert np.allclose(dots[~np.eye(4, dtype=bool)], -1.0 / 3.0, atol=1e-8)
    assert PYRAMID[3].tolist() == [0.0, 1.0, 0.0] and PYRAMID[0, 2] == 0.0


def _c_int32(v):
    v &= 0xFFFFFFFF
    return v - (1 << 32) if v & 0x80000000 else v


def test_wave_frequencies_follow_povrays_generator():
    """The frequencies: POV-Ray's int LCG from -560851967, (int)(s >> 16) & 0x7FFF scaled (signed C arithmetic)."""
    s, want = -560851967, []
    for _ in range(12):
        s = _c_int32(s * 1812433253 + 12345)
        want.append(((s >> 16) & 0x7FFF) * 0.000030518509476 + 0.01)
    sources, frequencies = wave_sources(12)
    assert np.allclose(frequencies, want, rtol=0, atol=1e-15)
    assert np.allclose(frequencies[:3], [0.91911588, 0.9600412, 0.43316965], atol=1e-8)
    # source i is along DNoise(<i, 0, 0>)
    i = np.arange(12.0)
    assert np.allclose(sources, unit(dnoise(i, 0 * i, 0 * i)))
    assert np.allclose(wave_sources(4)[0], sources[:4])


def test_ripples_and_waves_values_match_povray(povray_pattern_values):
    """The pigment patterns at points, against POV-Ray's own values (the wave sources and formulas)."""
    points = np.array([[0.3, 0.7, -1.2], [2.5, -0.4, 0.9], [-3.1, 1.7, 0.4], [0.05, 0.0, 0.02]])
    for block in ("ripples", "waves", "ripples frequency 3 phase 0.2", "waves frequency 2.5"):
        name, *mods = block.split(" ", 1)
        pigment = PatternPigment(name)
        for key, value in zip(*[iter((mods[0] if mods else "").split())] * 2):
            setattr(pigment, key, float(value))
        want = povray_pattern_values(block, points)
        got = pigment.pattern_values(points)[0]
        assert np.allclose(got, want, atol=2e-9), block


# -- the general method ---------------------------------------------------------------------

def test_general_method_samples_the_tetrahedron_around_the_point():
    got = perturb(Normal("gradient", 0.7, source=PatternPigment("gradient", vector=np.array([1.0, 0.5, 0.0]))),
                  IDENTITY, N, P)
    ramp = lambda q: np.fmod(gradient_x((q[:, 0] + 0.5 * q[:, 1]) / np.sqrt(1.25)), 1.00001)   # a unit direction
    assert np.allclose(got, unit(N + general_method(ramp, 0.7)))


def test_wave_frequency_phase_and_accuracy_shape_the_value():
    source = PatternPigment("onion")
    source.wave, source.frequency, source.phase = "triangle", 3.0, 0.25
    got = perturb(Normal("onion", 1.2, accuracy=0.05, source=source), IDENTITY, N, P)

    def tri_onion(q):
        v = np.fmod(np.fmod(np.linalg.norm(q, axis=1), 1.0) * 3.0 + np.float32(0.25), 1.00001)
        return np.where(v >= 0.5, 2.0 * (1.0 - v), 2.0 * v)
    assert np.allclose(got, unit(N + general_method(tri_onion, 1.2, 0.05)))


def test_turbulence_warps_the_centre_once():
    """POV-Ray warps the hit point by the turbulence, then samples around the warped point."""
    source = PatternPigment("gradient", vector=np.array([0.0, 1.0, 0.0]))
    source.turbulence = np.array([0.4, 0.4, 0.4])
    warped = source.turbulent_points(P)
    assert not np.allclose(warped, P)
    got = perturb(Normal("gradient", source=source), IDENTITY, N, P)
    push = np.zeros_like(P)
    for corner in PYRAMID:
        q = warped + float(np.float32(0.02)) * corner
        push += (np.fmod(gradient_x(q[:, 1]), 1.00001) * 0.5 * -5.0 * 0.02 / float(np.float32(0.02)))[:, None] * corner
    assert np.allclose(got, unit(N + push))


def test_slope_map_is_povrays_hermite_curve():
    a, b = (0.2, 1.5), (0.8, -0.5)
    t = np.linspace(0, 1, 11)
    curve = hermite(t, a, b)
    assert np.isclose(curve[0], 0.2) and np.isclose(curve[-1], 0.8)
    eps = 1e-6
    assert np.isclose((hermite(eps, a, b) - hermite(0.0, a, b)) / eps, 1.5, atol=1e-4)
    assert np.isclose((hermite(1.0, a, b) - hermite(1.0 - eps, a, b)) / eps, -0.5, atol=1e-4)
    slope_map = ((0.0, 0.0, 1.0), (0.5, 1.0, 0.0), (1.0, 0.0, -1.0))
    v = np.array([0.0, 0.25, 0.5, 0.75, 1.0, 1.2])
    got = slope_values(slope_map, v)
    assert np.allclose(got[[0, 2, 4, 5]], [0.0, 1.0, 0.0, 0.0])
    assert np.isclose(got[1], hermite(0.5, (0.0, 1.0), (1.0, 0.0)))


def test_slope_map_changes_the_sampled_values():
    slope_map = ((0.0, 0.0, 1.0), (0.5, 1.0, 0.0), (1.0, 0.0, -1.0))
    source = PatternPigment("gradient", vector=np.array([1.0, 0.0, 0.0]))
    got = perturb(Normal("gradient", 0.9, source=source, slope_map=slope_map), IDENTITY, N, P)
    want = unit(N + general_method(lambda q: slope_values(slope_map, np.fmod(gradient_x(q[:, 0]), 1.00001)), 0.9))
    assert np.allclose(got, want)


def test_no_bump_scale_keeps_the_transformed_normal_unnormalised():
    chain = Transform.scale((4.0, 1.0, 1.0))
    q = chain.inverse_point(P)
    push = _bozo_push(q, 1.0)
    linear, inverse = chain.matrix[:3, :3], chain.inverse[:3, :3]
    scaled = perturb(Normal("bozo", 1.0), chain, N, q)
    kept = perturb(Normal("bozo", 1.0, no_bump_scale=True), chain, N, q)
    assert np.allclose(scaled, unit(unit(unit(N @ linear) + push) @ inverse))
    assert np.allclose(kept, unit((N @ linear + push) @ inverse))
    assert not np.allclose(scaled, kept, atol=1e-3)


def _bozo_push(q, amount):
    delta = float(np.float32(0.02))
    push = np.zeros_like(q)
    for corner in PYRAMID:
        push += (PatternPigment("bozo").shaped_values(q + delta * corner) * amount * -5.0)[:, None] * corner * (
            0.02 / delta)
    return push


# -- patterns with their own normal function ------------------------------------------------

def test_ripples_and_waves_normals_push_away_from_each_source(monkeypatch):
    monkeypatch.setattr(ripples.settings, "count", 3)
    sources, freqs = wave_sources(3)
    for kind in ("ripples", "waves"):
        source = PatternPigment(kind)
        source.frequency, source.phase = 2.0, 0.1
        got = perturb(Normal(kind, 0.8, source=source), IDENTITY, N, P)
        push = np.zeros_like(P)
        for s, f in zip(sources, freqs):
            d = P - s
            length = np.linalg.norm(d, axis=1)
            k = f if kind == "waves" else 1.0
            value = np.sin(2 * np.pi * ((length * 2.0 * k + np.float32(0.1)) % 1.0)) * 0.8 / k
            push += (value / (length * 3))[:, None] * d
        assert np.allclose(got, unit(N + push), atol=2e-4), kind


def test_quilted_normal_pushes_along_the_offset_from_the_cube_centre():
    source = PatternPigment("quilted")
    source.control0, source.control1 = 0.3, 0.9
    got = perturb(Normal("quilted", 0.6, source=source), IDENTITY, N, P)
    o = P - np.floor(P) - 0.5
    t = np.linalg.norm(o, axis=1)
    c0, c1 = np.float32(0.3), np.float32(0.9)
    cubic = (t ** 3 + 3 * t * (1 - t) ** 2 * c0 + 3 * t * t * (1 - t) * c1) / np.sqrt(0.75)
    assert np.allclose(got, unit(N + 0.6 * o * cubic[:, None]), atol=1e-8)


def _nearest_nucleus(v):
    cube = np.floor(v - 1e-10).astype(np.int64)
    points = nuclei(cube + CRACKLE_NEIGHBOURS)
    return points[np.argmin(((points - v) ** 2).sum(axis=1))]


def test_facets_turn_the_normal_to_the_nearest_random_point():
    got = perturb(Normal("facets", size=0.25), IDENTITY, N, P)
    want = np.array([unit(_nearest_nucleus(n / 0.25)) for n in unit(N)])
    assert np.allclose(got, want)
    # with coords: the noise at the point's nearest nucleus, less its part along the normal
    got = perturb(Normal("facets", size=0.5, coords=0.7), IDENTITY, N, P)
    for row, (n, p) in enumerate(zip(unit(N), P)):
        c = _nearest_nucleus(p / 0.5)
        pert = dnoise(*c[:, None])[0]
        pert = pert - n * (pert @ n)
        assert np.allclose(got[row], unit(n + 0.7 * pert))


# -- normal_map and average -----------------------------------------------------------------

def test_normal_map_blends_the_entries_around_the_value():
    entries = ((0.2, Normal("bumps", 0.3)), (0.8, Normal("bumps", 1.5)))
    source = PatternPigment("gradient", vector=np.array([1.0, 0.0, 0.0]))
    got = perturb(Normal("gradient", source=source, normal_map=entries), IDENTITY, N, P)
    value = np.fmod(gradient_x(P[:, 0]), 1.00001)
    share = np.clip((value - np.float32(0.2)) / (np.float32(0.8) - np.float32(0.2)), 0, 1)
    d = dnoise(*P.T)
    low, high = unit(unit(N) + 0.3 * d), unit(unit(N) + 1.5 * d)
    want = unit((1 - share)[:, None] * low + share[:, None] * high)
    assert np.allclose(got, want)


def test_average_weights_the_entries_normals():
    entries = ((1.0, Normal("bumps", 0.3)), (3.0, Normal("wrinkles", 0.8, transform=Transform.scale(0.5))))
    got = perturb(Normal("average", normal_map=entries), IDENTITY, N, P)
    a = perturb(Normal("bumps", 0.3), IDENTITY, N, P)
    b = perturb(Normal("wrinkles", 0.8), Transform.scale(0.5), N, P / 0.5)
    assert np.allclose(got, unit((1.0 * a + 3.0 * b) / 4.0))


def test_block_pattern_list_picks_a_normal_per_block():
    s = parse_text("#version 3.7;\nsphere { 0, 1 normal { checker normal { bumps 0.2 } normal { dents 3 } scale 0.5 } }")
    nrm = s.objects[0].texture.normal
    assert nrm.kind == "checker" and [(v, e.kind, e.amount) for v, e in nrm.normal_map] == [
        (0.0, "bumps", 0.2), (1.0, "dents", 3.0)]
    got = perturb(nrm.transformed(IDENTITY), IDENTITY, N, P)
    cells = np.floor(P + 1e-10).astype(int).sum(axis=1) & 1
    for row, cell in enumerate(cells):
        entry = nrm.normal_map[cell][1]
        assert np.allclose(got[row], perturb(entry, IDENTITY, N[row:row + 1], P[row:row + 1])[0])


# -- SDL ------------------------------------------------------------------------------------

def scene_of(text):
    return parse_text("#version 3.7;\n" + text, "t.pov")


def test_sdl_builds_every_kind():
    s = scene_of("""
        global_settings { number_of_waves 4 }
        sphere { 0, 1 normal { leopard 0.8 sine_wave frequency 2 phase 0.1 turbulence 0.2 octaves 3
                               accuracy 0.01 no_bump_scale scale 0.3 } }
        sphere { 0, 1 normal { gradient y, 0.4 slope_map { [0 <0, 1>] [1, <1, 0>] } } }
        sphere { 0, 1 normal { average normal_map { [gradient x, -5 scallop_wave] [3 gradient y 5 triangle_wave] } } }
        sphere { 0, 1 normal { facets size 0.2 coords 0.5 metric 3 } }
        sphere { 0, 1 normal { quilted 0.6 control0 0.2 control1 0.8 } }
        sphere { 0, 1 normal { crackle metric 1 form <1, 0, 0> poly_wave 2 } }
        sphere { 0, 1 normal { spiral1 3 bump_size 2 } }
    """)
    assert s.settings.number_of_waves == 4
    leopard, sloped, average, facets, quilted, crackle, spiral = (o.texture.normal for o in s.objects)
    assert (leopard.kind, leopard.amount, leopard.accuracy, leopard.no_bump_scale) == ("leopard", 0.8, 0.01, True)
    src = leopard.source
    assert (src.wave, src.frequency, src.phase, src.octaves) == ("sine", 2.0, 0.1, 3)
    assert np.allclose(src.turbulence, 0.2) and np.isclose(leopard.transform.matrix[0, 0], 0.3)
    assert sloped.amount == 0.4 and sloped.slope_map == ((0.0, 0.0, 1.0), (1.0, 1.0, 0.0))
    assert [(v, e.kind, e.amount, e.source.wave) for v, e in average.normal_map] == [
        (1.0, "gradient", -5.0, "scallop"), (3.0, "gradient", 5.0, "triangle")]
    assert (facets.size, facets.coords, facets.metric) == (0.2, 0.5, 3.0)
    assert (quilted.source.control0, quilted.source.control1) == (0.2, 0.8)
    assert crackle.source.metric == 1.0 and crackle.source.wave == ("poly") and crackle.source.wave_exponent == 2.0
    assert spiral.source.arms == 3 and spiral.amount == 2.0


def test_new_patterns_keep_the_default_normals_amount():
    """POV-Ray copies the default texture's normal before it reads a pattern: its bump_size stays."""
    s = scene_of("""
        #default { normal { bump_size 1.5 } }
        box { 0, 1 normal { gradient x normal_map { [0.3 marble] [0.7 bumps 0.2] } } }
        box { 0, 1 normal { bozo 0.4 } }
    """)
    mapped, own = (o.texture.normal for o in s.objects)
    assert mapped.amount == 1.5 and [e.amount for _, e in mapped.normal_map] == [1.5, 0.2]
    assert own.amount == 0.4
    with pytest.raises(SceneError, match="t.pov:3:1: No normal type given"):
        scene_of("#default { normal { bump_size 1.5 } }\nsphere { 0, 1 }")


@pytest.mark.parametrize("text, message", [
    ("sphere { 0, 1 normal { bumps frobnicate 2 } }", "t.pov:2:30: unknown identifier 'frobnicate'"),
    ("sphere { 0, 1 normal { average } }", "t.pov:2:24: an average normal needs a normal_map"),
    ("sphere { 0, 1 normal { bozo agate_turb 1 } }", "t.pov:2:40: 'agate_turb' is a modifier of agate only"),
    ("sphere { 0, 1 normal { facets turbulence 1 } }", "t.pov:2:42: 'turbulence' is not a modifier of the facets"),
    ("sphere { 0, 1 normal { bumps size 1 } }", "t.pov:2:35: 'size' is a modifier of facets only"),
    ("sphere { 0, 1 normal { hexagon slope_map { [0 <0,1>] } } }", "a hexagon normal takes no slope_map"),
    ("sphere { 0, 1 normal { facets normal_map { [0 bumps] } } }", "a facets normal takes no normal_map"),
    ("sphere { 0, 1 normal { bozo normal_map { [bumps] } } }", "t.pov:2:43: a normal_map entry needs a value"),
    ("sphere { 0, 1 normal { bumps warp { repeat <1, 1, 0> } } }", "t.pov:2:45: Can only repeat along 1 axis"),
    ("sphere { 0, 1 normal { bumps color_map { [0 rgb 1] } } }", "t.pov:2:30: expected"),
])
def test_bad_normals_are_errors_at_their_place(text, message):
    with pytest.raises(SceneError) as e:
        scene_of(text)
    assert message in str(e.value)


def test_only_plain_bumps_dents_wrinkles_stay_in_the_kernel():
    assert Normal("bumps", 0.4).compiled and Normal("dents").compiled
    assert not Normal("bumps", no_bump_scale=True).compiled
    assert not Normal("bozo").compiled and not Normal("ripples").compiled
    turbulent = PatternPigment("bumps")
    turbulent.turbulence = np.array([0.3, 0.3, 0.3])
    assert not Normal("bumps", source=turbulent).compiled


# -- against POV-Ray --------------------------------------------------------------------------

def test_normals_scene_matches_povray_at_320x240(render_both):
    reference, ours = render_both(SCENES / "63_normals.pov", 320, 240)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


@pytest.mark.parametrize("name", ["normmap.pov", "normavg.pov", "slopemap.pov", "bumpmap.pov", "normal.pov"])
def test_distribution_normal_scenes_match_povray(render_both, name):
    scene = DISTRIBUTION / "textures" / "normals" / name
    if not scene.exists():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    reference, ours = render_both(scene, 120, 90)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


def test_more_normal_patterns_match_povray(render_both):
    """tests/data/normal_patterns_more.pov: the patterns 63_normals.pov leaves out."""
    reference, ours = render_both(Path(__file__).parent / "data" / "normal_patterns_more.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


def test_texture_no_bump_scale_reaches_its_normal_wherever_it_stands():
    s = scene_of("sphere { 0, 1 texture { no_bump_scale normal { bozo } } }\n"
                 "sphere { 0, 1 texture { normal { bozo } } }\nsphere { 0, 1 texture { no_bump_scale } }")
    flagged, plain, bare = (o.texture for o in s.objects)
    assert flagged.normal.no_bump_scale and not plain.normal.no_bump_scale and bare.normal is None


def test_bump_map_tilts_by_the_triangle_of_three_pixel_heights():
    """POV-Ray's bump_map: heights amount * grey at the point's pixel, one left and one right of the
    pixel above it (image rows run down); the triangle's normal in the frame of the surface normal."""
    from tracer.patterns.image_map import ImageMap
    rng = np.random.default_rng(3)
    pixels = np.zeros((4, 4, 5))
    pixels[..., :3] = rng.uniform(0, 1, (4, 4, 3))
    nrm = Normal("bump_map", 2.0, image=ImageMap(pixels))
    got = perturb(nrm, IDENTITY, np.array([[0.0, 1.0, 0.0]]), np.array([[0.3, 0.6, 0.0]]))
    grey = lambda row, col: pixels[row, col, :3] @ [0.297, 0.589, 0.114]
    # u = 0.3 * 4 -> column 1; v = wrap(-0.6 * 4) = 1.6 -> row 1; the others one row further
    h1, h2, h3 = grey(1, 1), grey(2, 0), grey(2, 2)
    bump = unit(np.cross([2.0, 2.0 * (h3 - h2), 0.0], [1.0, 2.0 * (h1 - h2), -1.0]))
    assert np.allclose(got[0], unit(bump * [1.0, 1.0, -1.0]))
    # off a once-image the normal stays as it was
    once = Normal("bump_map", 2.0, image=ImageMap(pixels, once=True))
    assert np.allclose(perturb(once, IDENTITY, N[:1], np.array([[1.5, 0.5, 0.0]])), N[:1])


FRACTAL_NORMALS = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 0, -3> look_at 0 angle 40 }
light_source { <-3, 4, -5> rgb 1 }
plane { z, 0 pigment { rgb 0.8 }
  normal { mandel 40 exterior 1, 3 interior 1, 1 bump_size 0.6 scale 0.6 translate 0.3*x } }
"""


def test_fractal_normal_with_interior_and_exterior_types_matches_povray(render_both, tmp_path):
    """A fractal normal takes the fractal's ``exterior``/``interior`` types as its pigment does
    (textures/patterns/fractals1.pov and fractals2.pov use them)."""
    scene = tmp_path / "fractal_normal.pov"
    scene.write_text(FRACTAL_NORMALS)
    reference, ours = render_both(scene, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.5
    assert reference.std() > 5
