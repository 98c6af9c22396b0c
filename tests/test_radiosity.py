"""Radiosity (tracer/radiosity, sdl/compiler/radiosity.py).

POV-Ray's radiosity depends on the order pixels are traced in and on its threads, so images are
compared the way the issue says: POV-Ray against itself (+WT1 against +WT2, measured; see OWN_FLIP),
then povc against POV-Ray (+WT1 and +WT2, rendered here), within 1.5x POV-Ray's own spread on mean FLIP. The pieces that are
data or formulas (the sample directions, the per-bounce settings, the pretrace grid, the reuse
weights, POV-Ray's messages for bad values) are checked on their own.
"""
from pathlib import Path

import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.radiosity import RadiositySettings
from tracer.radiosity import directions
from tracer.radiosity.cache import SampleCache
from tracer.radiosity.pretrace import pass_spacings

DATA = Path(__file__).parent / "data"


def test_rad_data_table_is_povrays():
    """rad_data.cpp's 1600 packed directions: size, a few entries as POV-Ray unpacks them."""
    t = directions.table()
    assert t.shape == (1600, 3)
    raw = np.loadtxt(directions.TABLE_FILE, comments="#")
    assert raw[0].tolist() == [250, 71, 127] and raw[1].tolist() == [116, 251, 109]
    assert raw[-1].tolist() == [221, 172, 117]
    v = np.array([250 / 255 * 2 - 1, 71 / 255, 127 / 255 * 2 - 1])
    assert np.allclose(t[0], v / np.linalg.norm(v))
    assert np.allclose(np.linalg.norm(t, axis=1), 1.0) and (t[:, 1] >= 0).all()
    # a pool smaller than the table cycles through its start (count N, M with M < 1600)
    assert np.array_equal(directions.pool(500), t[:500])


def test_default_pool_is_the_halton_sequence():
    """With the default pool of 1600 POV-Ray 3.7 draws from Halton (2, 3): r^2, then the angle."""
    pool = directions.pool(1600)
    assert pool.shape == (1600, 3)
    r, theta = np.sqrt(0.5), 2 * np.pi / 3                     # index 0 is Halton's 1: 1/2, 1/3
    assert np.allclose(pool[0], [r * np.cos(theta), np.sqrt(0.5), r * np.sin(theta)])
    r, theta = np.sqrt(0.25), 2 * np.pi * 2 / 3                # Halton's 2: 1/4, 2/3
    assert np.allclose(pool[1], [r * np.cos(theta), np.sqrt(1 - 0.25), r * np.sin(theta)])
    assert np.allclose(np.linalg.norm(pool, axis=1), 1.0)
    # cosine-weighted: the mean height of a cosine-weighted hemisphere is 2/3
    assert abs(pool[:, 1].mean() - 2 / 3) < 0.01


def test_directions_turn_round_the_normal():
    local = directions.pool(1600)[:50][None]
    for n in ([0, 0, 1.0], [1.0, 0, 0], [0, -1.0, 0], np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1, 2, -0.5])):
        n = np.asarray(n, float)[None]
        d = directions.oriented(local.copy(), n)[0]
        assert np.allclose(np.linalg.norm(d, axis=1), 1.0)
        assert np.allclose(d @ n[0], local[0][:, 1])       # the pool's height is the cosine to the normal


def test_per_bounce_settings_are_povrays():
    s = RadiositySettings()
    b0, b1, b2 = s.bounce(0), s.bounce(1), s.bounce(2)
    assert (b0.rays, b1.rays, b2.rays) == (35, 17, 8)
    assert (b0.reuse_count, b1.reuse_count, b2.reuse_count) == (5, 2, 1)
    assert (b0.trace_level, b1.trace_level, b2.trace_level) == (1, 3, 4)
    assert (b0.weight, b1.weight) == (0.5, 0.25)
    assert b1.error_factor == 2.0 and np.isclose(b1.max_reuse, 0.4) and np.isclose(b1.min_reuse, 0.03)
    assert RadiositySettings(count=6).bounce(1).rays == 5              # at least 5 rays


def test_pretrace_passes_halve_the_grid():
    assert pass_spacings(160, 120, 0.08, 0.04) == pytest.approx([12.8, 6.4])
    assert pass_spacings(320, 240, 0.08, 0.04) == pytest.approx([25.6, 12.8])
    assert pass_spacings(320, 240, 0.08, 0.01) == pytest.approx([25.6, 12.8, 6.4, 3.2])
    assert pass_spacings(40, 30, 0.08, 0.004) == pytest.approx([3.2, 1.6, 1.0])    # never below a pixel


def _cache_with(point, normal, harmonic, light):
    c = SampleCache()
    c.add(np.array([point], float), np.array([normal], float), np.array([[0, 1.0, 0]]), np.array([harmonic]),
          np.array([harmonic]), np.array([light], float), np.ones(1))
    return c


def test_reuse_weights_follow_povrays_error():
    c = _cache_with([0, 0, 0], [0, 1, 0], 1.0, [0.5, 0.25, 1.0])
    n = np.array([[0, 1.0, 0]] * 4)
    p = np.array([[0, 0, 0], [0.3, 0, 0], [0.6, 0, 0], [2.0, 0, 0]])
    light, w = c.lookup(p, n, np.full(4, 1.0), smooth=False)
    assert np.allclose(w, [1.0, 0.7, 0.4, 0.0])                  # 1 - (distance / radius) / bound
    assert np.allclose(light[0], [0.5, 0.25, 1.0]) and (light[3] == 0).all()
    light, w = c.lookup(p, n, np.full(4, 1.0), smooth=True)
    assert np.allclose(w, [1.0, 1 - 0.6 ** 2 / 2, (2 * 0.4) ** 2 / 2, 0.0])   # the pseudo-sigmoid
    # a turned normal costs twice the root of one minus the cosine
    tilted = np.array([[0, np.cos(0.3), np.sin(0.3)]])
    _, w = c.lookup(np.zeros((1, 3)), tilted, np.ones(1), smooth=False)
    assert np.allclose(w, 1 - 2 * np.sqrt(1 - np.cos(0.3)))
    # a sample well in front of the point (above its surface) is not reused
    _, w = c.lookup(np.array([[0, -0.3, 0]]), np.array([[0, 1.0, 0]]), np.ones(1), smooth=False)
    assert w[0] == 0


def _scene_text(radiosity, extra=""):
    return f"""#version 3.7;
global_settings {{ radiosity {{ {radiosity} }} }}
camera {{ location <0, 1, -3> look_at 0 }}
sphere {{ 0, 1 pigment {{ rgb 1 }} {extra} }}
"""


def test_block_values_reach_the_settings(tmp_path):
    path = tmp_path / "r.pov"
    path.write_text(_scene_text("count 50, 900 nearest_count 8 error_bound 0.5 recursion_limit 3 brightness 1.2 "
                                "low_error_factor 0.3 gray_threshold 0.1 minimum_reuse 0.01 maximum_reuse 0.1 "
                                "adc_bailout 0.005 always_sample on max_sample 2 normal on media off "
                                "pretrace_start 0.1 pretrace_end 0.01"))
    s = load_scene(str(path)).settings.radiosity
    assert (s.count, s.pool, s.nearest_count, s.recursion_limit) == (50, 900, 8, 3)
    assert (s.error_bound, s.brightness, s.low_error_factor, s.gray_threshold) == (0.5, 1.2, 0.3, 0.1)
    assert (s.minimum_reuse, s.maximum_reuse, s.adc_bailout, s.max_sample) == (0.01, 0.1, 0.005, 2.0)
    assert s.always_sample and s.normal and not s.media
    assert (s.pretrace_start, s.pretrace_end) == (0.1, 0.01)
    path.write_text("#version 3.7; camera { location -3 look_at 0 } sphere { 0, 1 pigment { rgb 1 } }")
    assert load_scene(str(path)).settings.radiosity is None


def test_default_reuse_bounds_are_adjusted_as_povray_does(tmp_path):
    path = tmp_path / "r.pov"
    path.write_text(_scene_text("maximum_reuse 0.02"))
    s = load_scene(str(path)).settings.radiosity
    assert s.minimum_reuse == pytest.approx(0.01)           # lowered to half maximum_reuse
    path.write_text(_scene_text("minimum_reuse 0.15"))
    assert load_scene(str(path)).settings.radiosity.maximum_reuse == pytest.approx(0.3)


@pytest.mark.parametrize("radiosity, extra, message", [
    ("count 0", "", "Radiosity count must be a positive number."),
    ("count 2000", "", "Radiosity count can not be more than direction pool size"),
    ("recursion_limit 21", "", "Radiosity recursion limit must be in the range 1 to 20."),
    ("nearest_count 0", "", "Radiosity nearest count must be a value from 1 to 20."),
    ("error_bound 0", "", "Radiosity error bound must be a positive number."),
    ("gray_threshold 2", "", "Radiosity gray threshold must be from 0.0 to 1.0."),
    ("pretrace_start 0.01 pretrace_end 0.02", "", "Radiosity pretrace end must be smaller than or equal to"),
    ("pretrace_start 1.5", "", "Radiosity pretrace start must be greater than 0 and no higher than 1."),
    ("brightness -1", "", "Radiosity brightness must be a positive number."),
    ("minimum_reuse 0.3 maximum_reuse 0.2", "", "Radiosity maximum_reuse must be larger than minimum_reuse."),
    ("nearest_count 5, 3", "", "adaptive pretrace) is not supported yet"),
])
def test_bad_values_are_povrays_errors(tmp_path, radiosity, extra, message):
    path = tmp_path / "bad.pov"
    path.write_text(_scene_text(radiosity, extra))
    with pytest.raises(SceneError) as e:
        load_scene(str(path))
    assert message in str(e.value)
    assert str(e.value).startswith(f"{path}:")


@pytest.mark.parametrize("radiosity_first", [True, False])
def test_no_radiosity_in_a_union_inside_an_intersection_is_refused_by_name(tmp_path, radiosity_first):
    """(POV-Ray's union passes over the marked member's surface, the intersection's inside tests
    count it: tracer/no_radiosity.py has no tree for that)"""
    settings = "global_settings { radiosity { } }\n"
    body = ("camera { location <0, 1, -3> look_at 0 }\n"
            "intersection { union { sphere { 0, 1 no_radiosity } box { 0, 1 } } sphere { 0.5, 1 }\n"
            "  pigment { rgb 1 } }\n")
    path = tmp_path / "member.pov"
    path.write_text(settings + body if radiosity_first else body + settings)
    with pytest.raises(SceneError) as e:
        load_scene(str(path))
    assert str(e.value).startswith(f"{path}:{3 if radiosity_first else 2}:16:")
    assert "no_radiosity on an object in a union or merge that is itself inside an intersection" in str(e.value)
    path.write_text(body)           # without radiosity the flag changes nothing: no refusal
    load_scene(str(path))


def test_sample_rays_see_csg_members_as_povrays_csg_tests_their_flags():
    """A union and a merge pass over their marked members; an intersection and a difference heed
    no member's flag (POV-Ray's csg.cpp tests flags in unions and merges only)."""
    from sdl import parse_text
    from tracer.no_radiosity import refused_member, sample_view
    scene = parse_text("merge { sphere { 0, 1 no_radiosity } box { 0, 1 } }\n"
                       "difference { box { -1, 1 } sphere { 0, 1 no_radiosity } }\n"
                       "intersection { box { -1, 1 } union { sphere { 0, 1 } box { 0, 1 } no_radiosity } }", "t.pov")
    merge, difference, intersection = scene.objects
    assert [type(m).__name__ for m in sample_view(merge, False, False).items] == ["Box"]
    assert sample_view(difference, False, False) is difference
    assert refused_member(merge.items[0], True) is None and refused_member(difference.items[1], False) is None
    # a marked union in an intersection: its members take the flag and the union passes over them
    assert refused_member(intersection.items[1], False) is intersection.items[1].items[0]


def test_no_radiosity_in_csg_matches_povray(povray):
    """tests/data/radiosity_no_radiosity_csg.pov: a merge's marked glowing member, marked members of
    a difference and an intersection.  Against POV-Ray +WT1 at 160x120: measured 100.0% within
    2/255; POV-Ray's own image without the flags is 19.3% within 2/255 of it."""
    m = _matches_one_thread(DATA / "radiosity_no_radiosity_csg.pov")
    assert m["within2"] >= 99.5, m


def test_no_radiosity_objects_are_unseen_by_sample_rays_as_in_povray(povray):
    """tests/data/radiosity_no_radiosity.pov: a glowing sphere, a box and a union's member that
    radiosity's sample rays pass through.  Against POV-Ray +WT1 (repeatable; povc takes its samples
    in its order) at 160x120: measured 100.0% within 2/255; POV-Ray's own image without the flags
    is 20.7% within 2/255 of it, without the union member's flag alone 74.0%."""
    m = _matches_one_thread(DATA / "radiosity_no_radiosity.pov")
    assert m["within2"] >= 99.5, m


def _matches_one_thread(scene):
    """povc against POV-Ray +WT1 (repeatable; povc takes its samples in its order) at 160x120."""
    from compare.options import RenderOptions
    from compare.povc import render_uint8
    from compare.povray import render_reference
    one_thread = render_reference(scene, RenderOptions(width=160, height=120, extra=("+WT1",))).image
    ours, _ = render_uint8(scene, RenderOptions(width=160, height=120))
    return _metrics(one_thread, ours)


def test_importance_drops_and_weighs_sample_rays_as_in_povray(povray):
    """tests/data/radiosity_importance.pov (walls at importance 0.6, a union at 0.3): measured 100.0%
    within 2/255 of POV-Ray +WT1 at 160x120 (POV-Ray's own image without importance: 49.2%; povc
    with the dropped rays and weights but every sample of quality 1: 77.3%)."""
    m = _matches_one_thread(DATA / "radiosity_importance.pov")
    assert m["within2"] >= 99.5, m


def test_importance_counts_the_first_rays_and_weighs_them_up():
    from tracer.radiosity.importance import counted
    keep, weight = counted(np.array([1.0, 0.5, 0.5, 0.5, 0.5]), 5)
    # ray i of 5 counts where importance >= i / 4; the kept rays of 0.5 stand for 5 / (floor(0.5 * 4) + 1)
    assert keep.tolist() == [True, True, True, False, False]
    assert np.allclose(weight, [1.0, 5 / 3, 5 / 3, 5 / 3, 5 / 3])


def test_importance_is_read_and_checked():
    from sdl import parse_text
    scene = parse_text("camera { location -5*z look_at 0 }\n"
                       "union { sphere { 0, 1 radiosity { importance 0.5 } } box { 0, 1 } radiosity { importance 0.25 } }",
                       "t.pov")
    assert scene.objects[0].radiosity_importance == 0.25
    assert scene.objects[0].items[0].radiosity_importance == 0.5
    with pytest.raises(SceneError, match="t.pov:1:.*Radiosity importance must be greater than 0.0 and at most 1.0."):
        parse_text("sphere { 0, 1 radiosity { importance 1.5 } }", "t.pov")
    with pytest.raises(SceneError, match="t.pov:1:.*Radiosity importance must be greater than 0.0 and at most 1.0."):
        parse_text("#default { radiosity { importance 0 } }", "t.pov")


def test_a_default_importance_is_read_as_povray_hands_it_down():
    """The last default for top-level objects and misses; a CSG's members the default at their
    placement (POV-Ray's Post_Process), or their parent's own value."""
    from sdl import parse_text
    scene = parse_text("global_settings { radiosity { } }\n"
                       "union { sphere { 0, 1 } box { 0, 1 } }\n"
                       "#default { radiosity { importance 0.2 } }\n"
                       "union { sphere { 0, 1 } box { 0, 1 } }\n"
                       "union { sphere { 0, 1 radiosity { importance 0.9 } } box { 0, 1 }\n"
                       "  radiosity { importance 0.5 } }\n"
                       "#default { finish { diffuse 0.5 } radiosity { importance 0.4 } }\n"
                       "sphere { 0, 1 }", "t.pov")
    before, after, own, plain = scene.objects
    assert [before.radiosity_importance] + [m.radiosity_importance for m in before.items] == [0.4, 1.0, 1.0]
    assert [after.radiosity_importance] + [m.radiosity_importance for m in after.items] == [0.4, 0.2, 0.2]
    members = [getattr(m, "radiosity_importance", None) for m in own.items]
    assert [own.radiosity_importance] + members == [0.5, 0.9, None]
    assert plain.radiosity_importance == 0.4 and scene.settings.radiosity.default_importance == 0.4
    assert scene.default_texture.finish.diffuse == 0.5


def test_a_default_importance_matches_povray(povray):
    """tests/data/radiosity_default_importance.pov against POV-Ray +WT1 at 160x120: measured 100.0%
    within 2/255; POV-Ray's own image without the defaults is 19.8% within 2/255 of it, with both
    defaults set after the red union (its members then of importance 1) 19.1%."""
    m = _matches_one_thread(DATA / "radiosity_default_importance.pov")
    assert m["within2"] >= 99.5, m


def test_cli_reports_a_bad_block_as_file_line_col(tmp_path):
    import subprocess
    import sys
    path = tmp_path / "bad.pov"
    path.write_text(_scene_text("count 0"))
    out = tmp_path / "bad.png"
    proc = subprocess.run([sys.executable, "-m", "compare.cli", "render", str(path), "+W8", "+H6", "-o", str(out)],
                          capture_output=True, text=True, cwd=Path(__file__).parent.parent)
    assert proc.returncode == 1 and not out.exists()
    assert f"{path}:2:" in proc.stderr and "Radiosity count must be a positive number." in proc.stderr
    assert "Traceback" not in proc.stderr


def test_ambient_is_emission_only_under_radiosity(tmp_path):
    """With radiosity on (3.7), a finish's ambient no longer lights it; emission does."""
    from tracer import render
    path = tmp_path / "r.pov"
    base = """#version 3.7;
global_settings {{ radiosity {{ recursion_limit 1 }} }}
camera {{ location <0, 0, -3> look_at 0 }}
sphere {{ 0, 1 pigment {{ rgb 1 }} finish {{ {} diffuse 0 }} }}
"""
    path.write_text(base.format("ambient 0.5"))
    image, _ = render(load_scene(str(path), width=16, height=12), 16, 12)
    assert image.max() == 0.0
    path.write_text(base.format("emission 0.5"))
    image, _ = render(load_scene(str(path), width=16, height=12), 16, 12)
    assert np.isclose(image[6, 8], 0.5).all()


def _metrics(a, b):
    from compare.metrics import flip_error
    d = np.abs(a.astype(int) - b.astype(int)).max(axis=2)
    return {"flip": flip_error(a, b), "within2": 100 * (d <= 2).mean(), "within5": 100 * (d <= 5).mean(),
            "beyond8": 100 * (d > 8).mean(), "mean": np.abs(a.astype(int) - b.astype(int)).mean()}


def _against_povray(scene, width, height, tmp_path):
    """povc against POV-Ray with one thread and with two (both rendered now)."""
    from compare.options import RenderOptions
    from compare.povc import render_uint8
    from compare.povray import render_reference
    pov = [render_reference(scene, RenderOptions(width=width, height=height, extra=(f"+WT{k}",)),
                            cache_dir=tmp_path / f"wt{k}").image for k in (1, 2)]
    ours, _ = render_uint8(scene, RenderOptions(width=width, height=height))
    return [_metrics(ref, ours) for ref in pov]


# POV-Ray's own spread is itself unsteady (its +WT2 renders depend on how the threads share the work on a
# busy machine), so the bar uses its mean over this session's measurements: mean FLIP of +WT1 against +WT2
# (and +WT2 against +WT2), room at 320x240: 0.039 0.041 0.042 0.043 0.027 (mean 0.038); the preset room
# (count 100 error_bound 0.5): 0.032 0.030 (mean 0.031); the glowing room at 160x120: 0.094 0.085 0.076
# 0.086 (mean 0.085). The bar is the issue's: within 1.5x POV-Ray's own mean FLIP.
OWN_FLIP = {"radiosity_room.pov": 0.038, "radiosity_room_preset.pov": 0.031, "radiosity_glow.pov": 0.085}
# POV-Ray's +WT1 image is the same in every run, and povc takes its samples in +WT1's order (one pixel
# after another, 32-pixel blocks, the same sample directions and octree), so against +WT1 the bar is
# per pixel. Measured (share of pixels within 2/255 of +WT1; POV-Ray's own +WT1 against +WT2 in brackets):
# room 100.0% (89.8%), preset 98.0% (94.8%), glow 100.0% (42.2%), rad_def_test_37 at 160x120 100.0% (95.6%).
# The preset room falls short of 100% because at 320x240 povc traces the image in two processes, each
# adding the final image's new samples to its own copy of the cache (POV-Ray +WT1: one cache, in order).
WITHIN_2_OF_ONE_THREAD = {"radiosity_room.pov": 99.5, "radiosity_room_preset.pov": 97.0, "radiosity_glow.pov": 99.5}


@pytest.mark.parametrize("name", ["radiosity_room.pov", "radiosity_room_preset.pov"])
def test_room_matches_povray_within_its_own_spread(povray, name, tmp_path):
    one_thread, two_threads = _against_povray(DATA / name, 320, 240, tmp_path)
    for m in (one_thread, two_threads):
        assert m["flip"] <= 1.5 * OWN_FLIP[name], m
    assert one_thread["within2"] >= WITHIN_2_OF_ONE_THREAD[name], one_thread


def test_emission_lights_a_room_as_in_povray(povray, tmp_path):
    """A room lit only by a glowing sphere (finish emission): POV-Ray's own images differ much here
    (42-50% of pixels within 2/255 of each other at 160x120); povc's match its +WT1 image."""
    one_thread, two_threads = _against_povray(DATA / "radiosity_glow.pov", 160, 120, tmp_path)
    for m in (one_thread, two_threads):
        assert m["flip"] <= 1.5 * OWN_FLIP["radiosity_glow.pov"], m
    assert one_thread["within2"] >= WITHIN_2_OF_ONE_THREAD["radiosity_glow.pov"], one_thread


def test_distribution_rad_def_test_matches_povray_one_thread(povray, tmp_path):
    """rad_def_test_37.pov (rad_def.inc's Radiosity_Default, an emissive sky, recursion_limit 2) at
    160x120: povc measured 100.0% of pixels within 2/255 of POV-Ray +WT1, mean FLIP 0.000 (POV-Ray's own
    +WT1 against +WT2: 95.6%, 0.023, 0.33% beyond 8/255; povc before it took samples in POV-Ray's order
    and stepped the pretrace grid as POV-Ray does: 92.4%, 0.029, 1.61%)."""
    scene = Path("/usr/share/povray-3.7/scenes/radiosity/rad_def_test_37.pov")
    if not scene.is_file():
        pytest.skip("POV-Ray's distribution scenes are not installed")
    one_thread, _ = _against_povray(scene, 160, 120, tmp_path)
    assert one_thread["within2"] >= 99.5 and one_thread["beyond8"] <= 0.1, one_thread


VOLUME_SCENE = """#version 3.7;
global_settings {{ radiosity {{ recursion_limit 1 {media} }} }}
camera {{ location <0, 1, -4> look_at 0 }}
light_source {{ <2, 4, -3> rgb 1 }}
plane {{ y, -1 pigment {{ rgb 0.8 }} }}
sphere {{ 0, 1 pigment {{ rgb <0.9, 0.5, 0.3> }} }}
{volume}
"""
VOLUME = ("fog { distance 3 rgb <0.2, 0.4, 0.9> }\n"
          "sphere { <1.5, 0, 0>, 0.8 pigment { rgbt 1 } hollow interior { media { absorption 1.5 } } }")


@pytest.mark.parametrize("media", ["", "media off", "media on"])
def test_sample_rays_see_media_and_fog_only_with_media_on(tmp_path, media):
    """POV-Ray traces radiosity's sample rays without media, the atmosphere and fog unless the
    radiosity block says ``media on`` (its Q_VOLUME flag): a sample ray under ``media off`` (the
    default) sees what it would in the scene without them; camera rays see them always."""
    from tracer import integrator
    from tracer.prepared_scene import PreparedScene

    def seen(volume, depth):
        path = tmp_path / "v.pov"
        path.write_text(VOLUME_SCENE.format(media=media, volume=volume))
        ps = PreparedScene(load_scene(str(path), width=16, height=12))
        ps.radiosity.depth = depth                 # 1: radiosity's sample rays (0: the camera's)
        x, y = np.meshgrid(np.linspace(-1, 1, 12), np.linspace(-0.6, 0.6, 9))
        d = np.stack([x.ravel(), y.ravel() - 0.25, np.full(x.size, 1.0)], axis=1)
        d /= np.linalg.norm(d, axis=1)[:, None]
        o = np.tile([0.0, 1.0, -4.0], (len(d), 1))
        return integrator.trace(ps, o, d, 1, np.ones(len(d)))

    clear, with_volume = seen("", 1), seen(VOLUME, 1)
    if media == "media on":
        assert np.abs(with_volume - clear).max() > 0.05
    else:
        assert np.allclose(with_volume, clear)
    assert np.abs(seen(VOLUME, 0) - seen("", 0)).max() > 0.05     # the camera's rays see them


def test_quality_8_drops_radiosity(tmp_path):
    from compare.quality import at_quality
    path = tmp_path / "r.pov"
    path.write_text(_scene_text("count 20"))
    assert at_quality(load_scene(str(path)), 9).settings.radiosity is not None
    assert at_quality(load_scene(str(path)), 8).settings.radiosity is None


def test_pretrace_jitter_is_povrays_table_and_blocks():
    from tracer.radiosity.pretrace import grid_points, jitter_table
    table = jitter_table()
    assert table.shape == (2047,) and table.min() >= -1 and table.max() < 1
    assert table[0] == pytest.approx(3499211612 / 2 ** 32 * 2 - 1)        # mt19937's first draw (seed 5489)
    x, y = grid_points(64, 32, 16.0, 0)
    assert len(x) == 8                                  # two 32x32 blocks of 2x2 points
    # block 0, pass 0: the table read on from index 17, two draws a point, the first for y
    offset, jitter = 7.5, 1.0
    assert y[0] == pytest.approx(0 + offset + jitter * table[18]) and x[0] == pytest.approx(0 + offset + jitter * table[19])
    assert x[1] == pytest.approx(16 + offset + table[21])
    # block 1 starts at index 17 + 13
    assert x[4] == pytest.approx(32 + offset + table[32]) and y[4] == pytest.approx(offset + table[31])


def test_the_picture_does_not_depend_on_which_process_is_quicker(monkeypatch):
    """Each forked process adds samples to its own copy of the cache as it traces: with radiosity
    the tiles are dealt in turn (tracer.scheduler.TileShare), never claimed by whichever process is
    free first (the queue is not even made), so two renders are the same image."""
    from sdl.loader import load_scene
    from tracer import scheduler
    from tracer.scheduler import render_image

    def no_queue(*args):
        raise AssertionError("a radiosity render shared its tiles first come, first served")
    monkeypatch.setattr(scheduler, "TileQueue", no_queue)
    assert [list(scheduler.TileShare(7, k, 3).claimed()) for k in range(3)] == [[0, 3, 6], [1, 4], [2, 5]]
    images = [render_image(load_scene(str(DATA / "radiosity_room.pov"), width=48, height=96), 48, 96,
                           workers=2, tile_size=16)[0] for _ in range(2)]
    assert np.array_equal(images[0], images[1])


def test_octree_nodes_are_povrays():
    """A sample's node: the power-of-two cell (widened by half a cell each side) holding its
    sphere; cells at least 2^-6 wide (POV-Ray's bias of 1e7 and cell numbers below 1e9)."""
    from tracer.radiosity import octree
    size, x, y, z = octree.node_of([0.375, 0.125, -0.125], 0.2)       # at the centre of a cell
    side = 2.0 ** (size - octree.EXPONENT_ZERO)
    assert side == 0.25                                    # floor to a power of two of 0.4, no parent needed
    assert (x, y, z) == tuple(int(np.floor((c + octree.BIAS) / side)) for c in (0.375, 0.125, -0.125))
    assert 2.0 ** (octree.node_of([0.3, 0.2, -0.1], 0.2)[0] - octree.EXPONENT_ZERO) == 0.5     # off centre: the parent
    assert 2.0 ** (octree.node_of([5.0, 1.0, 2.0], 1e-5)[0] - octree.EXPONENT_ZERO) == 2.0 ** -6
    # a sphere across a cell border climbs to the parent that holds it
    small = octree.node_of([0.25, 0.0, 0.0], 0.2)
    assert small[0] >= size
    root = octree.Root()
    for node in (octree.node_of([0, 0, 0], 0.1), octree.node_of([3, 0, 0], 0.1), octree.node_of([0, 0, 0], 2.0)):
        root.grow(node)
    centre, side = octree.cells(np.array([root.node]))
    for p in ([0, 0, 0], [3, 0, 0]):
        assert np.all(np.abs(np.array(p) + octree.BIAS - centre[0]) < side[0])


def test_octree_hides_deeper_samples_beyond_their_cells():
    """At the first bounce every point within a sample's reuse radius sees it; deeper, where the
    node is an eighth of the radius, points far enough out do not."""
    from tracer.radiosity import octree
    rng = np.random.default_rng(1)
    point, radius = np.array([0.37, -1.2, 2.05]), 0.6
    offsets = rng.normal(size=(400, 3))
    offsets *= (rng.uniform(0, 1, 400) ** (1 / 3) * radius / np.linalg.norm(offsets, axis=1))[:, None]
    queries = point + offsets
    for depth, everywhere in ((0, True), (1, False)):
        node = np.array([octree.node_of(point, radius / octree.overfill(depth))])
        centre, side = octree.cells(node)
        shown = octree.seen(queries, np.repeat(centre, 400, 0), np.repeat(side, 400), np.zeros(400, bool))
        assert shown.all() == everywhere
        assert shown[np.linalg.norm(offsets, axis=1) < radius / 16].all()


class _Counting:
    """A stand-in for integrator.trace: every sample ray sees grey 0.5 at distance 2."""

    def __init__(self):
        self.calls = []

    def __call__(self, ps, o, d, level, weight, distance=None):
        self.calls.append(o[0].copy())
        distance[:] = 2.0
        return np.full((len(o), 3), 0.5)


def _radiosity(**settings):
    from tracer.radiosity.gather import Radiosity

    class Settings:
        adc_bailout = 0.01
    ps = type("PS", (), {"settings": Settings()})()
    rad = Radiosity(RadiositySettings(**settings), [0.0, 1.0, -10.0], trace=_Counting())
    return rad, ps


def test_samples_are_taken_hit_after_hit_as_povray_takes_them():
    """A row of hits on a floor: the first takes a sample, the next ones reuse it while they are
    within its reach (in the final image one sample is enough), the first beyond takes the next."""
    rad, ps = _radiosity(count=20)
    x = np.linspace(0, 8, 81)
    p = np.stack([x, np.zeros_like(x), np.zeros_like(x)], axis=1)
    n = np.tile([0.0, 1.0, 0.0], (len(p), 1))
    light = rad.ambient(ps, p, n, n, np.ones(len(p)))
    assert np.allclose(light, 0.5)
    taken = np.array(rad.trace.calls)[:, 0]
    assert taken[0] == 0.0 and len(taken) > 1
    assert np.all(np.diff(taken) > 0)                      # in the hits' order
    # each sample is taken where the one before stops reaching: its radius is its harmonic distance
    # (2, within minimum and maximum reuse of the distance to the eye) times the error bound
    reach = np.diff(taken)
    assert np.all(reach <= 2.0 * 1.8 + 1e-9) and np.all(reach >= 0.1 * 2.0 * 1.8)


def test_sample_directions_are_drawn_as_povray_draws_them():
    """Round the raw normal every pool direction counts (count of them used); round a perturbed
    normal those below the surface are skipped and more are drawn."""
    rad, ps = _radiosity(count=30)
    up = np.array([0.0, 1.0, 0.0])
    d, on_raw = rad._directions(up, up, 30)
    assert len(d) == 30 and on_raw and rad.cursor[0] == 30
    assert np.allclose(d, directions.pool(1600)[:30])
    tilted = np.array([np.sin(1.2), np.cos(1.2), 0.0])
    d, on_raw = rad._directions(up, tilted, 30)
    assert len(d) == 30 and not on_raw and rad.cursor[0] > 60
    assert np.all(d @ up > 0)


def test_pretrace_grid_is_stepped_by_repeated_addition():
    """POV-Ray steps the pretrace grid by adding the spacing: at 80x60 with pretrace_end 0.02 rounding
    lets a column in at some blocks' edges, 2598 points in all, as POV-Ray's statistics count them."""
    from tracer.radiosity.pretrace import grid_points
    spacings = pass_spacings(80, 60, 0.08, 0.02)
    assert spacings == pytest.approx([6.4, 3.2, 1.6])
    assert sum(len(grid_points(80, 60, s, k)[0]) for k, s in enumerate(spacings)) == 2598
    x, _ = grid_points(80, 60, 6.4, 0)
    assert len(x) == 140                   # 130 were the grid stepped by multiplication
