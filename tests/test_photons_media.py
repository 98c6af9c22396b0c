"""Photons and media (tracer/photons/through_media.py, media_deposit.py, media_gathering.py):
photons crossing hollow media are dimmed by them on the way, as POV-Ray's photon rays are, or
deposited in them (photons { media }); media's light samples heed photon targets unless the
media say collect off.  scenes/108_media_photons.pov (test_scenes) is photons in media against
POV-Ray (99.82% at 160x120; without the media photons' gather 61%).  The images against POV-Ray are
scenes/107_photons_media.pov (test_scenes, 160x120: 99.93% of pixels within 2/255; the same
scene without the media's emission 99.99%, without the box's media 99.98%, the rest being the
caustic's edge as in the photon scenes without media)."""
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from sdl.errors import SceneError
from tracer.media import Media, collect_photons
from tracer.photons.leg_paths import child_path, path_order, reflected_branch, refracted_branch
from tracer.photons.shooting import Stored, shoot
from tracer.photons.targets import find_targets
from tracer.prepared_scene import PreparedScene

ABSORPTION = np.array([0.3, 0.8, 1.5])
HEIGHT = 0.4            # the media box's top: photons on the floor crossed this much of it upright
SCENE = """#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.04 } }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 40 }
light_source { <4, 8, -3> color rgb 1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } }
sphere { <0, 1, 0>, 0.5 pigment { color rgbf <1, 1, 1, 0.95> } interior { ior 1.5 }
  photons { target refraction on reflection off } }
box { <-3, -0.5, -3>, <3, 0.4, 3> pigment { rgbt 1 } hollow MEDIA photons { refraction on collect off } }
"""


def _stored(tmp_path, media):
    path = tmp_path / "scene.pov"
    path.write_text(SCENE.replace("MEDIA", media))
    ps = PreparedScene(load_scene(path))
    targets, flags = find_targets(ps)
    return shoot(ps, ps.settings.photons, targets, flags, 5, 0.01, ps.settings.photons.spacing)[0]


def test_photons_through_constant_absorption_are_dimmed_by_beer_lambert(tmp_path):
    a = ", ".join(str(x) for x in ABSORPTION)
    clear = _stored(tmp_path, "")
    dimmed = _stored(tmp_path, f"interior {{ media {{ absorption <{a}> }} }}")
    assert np.array_equal(clear.point, dimmed.point)
    floor = np.abs(clear.point[:, 1]) < 1e-6
    # the floor photons whose last leg came down through the box's top: they crossed
    # HEIGHT / (their upward cosine) of it; the others (thrown far by the glass) crossed none
    length = HEIGHT / clear.toward[:, 1]
    entry = clear.point + clear.toward * length[:, None]
    below = floor & np.all(np.abs(entry[:, [0, 2]]) < 3, axis=1) & np.all(np.abs(clear.point[:, [0, 2]]) < 3, axis=1)
    outside = ~floor
    assert below.sum() > 100 and outside.any()
    np.testing.assert_allclose(dimmed.color[below],
                               clear.color[below] * np.exp(-length[below, None] * ABSORPTION), rtol=1e-9)
    # photons stored on the glass, above the box, met no media
    np.testing.assert_allclose(dimmed.color[outside], clear.color[outside], rtol=1e-12)


def test_emitting_media_brighten_the_photons(tmp_path):
    clear = _stored(tmp_path, "")
    glowing = _stored(tmp_path, "interior { media { emission 0.5 } }")
    under = (np.abs(clear.point[:, 1]) < 1e-6) & np.all(np.abs(clear.point[:, [0, 2]]) < 1, axis=1)
    assert under.sum() > 100 and np.all(glowing.color[under] > clear.color[under])


def test_media_collect_is_read_and_decides_whether_light_samples_heed_photons(tmp_path):
    path = tmp_path / "m.pov"
    path.write_text("camera { location -5 look_at 0 }\n"
                    "box { -1, 1 hollow pigment { rgbt 1 } interior { media { scattering { 1, 0.2 } collect off } "
                    "media { absorption 0.1 collect } } }")
    scene = load_scene(path)
    first, second = scene.objects[0].texture.interior.media
    assert (first.collect, second.collect) == (False, True)
    assert Media().collect
    assert collect_photons([first, second]) and not collect_photons([first])


DEPOSIT = """#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 jitter 0 media 20 } }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 40 }
light_source { <0, 10, 0> color rgb 1 photons { refraction on } }
plane { y, -0.5 pigment { color rgb 0.8 } }
box { <-1, 0, -1>, <1, 2, 1> hollow pigment { rgbf 1 } interior { media { scattering { 1, 0.3 } } }
  photons { target } }
"""


def test_photons_are_deposited_along_their_way_through_media(tmp_path):
    """Each photon crossing the box (2 high, 8 below the light) would get ds / (spread * depth) =
    0.25 / spread photons, more than 20 (``media 20``): it gets 20, at (j + 0.5) / 20 of its way
    (jitter 0), each with its colour times the widened spacing, spread and distance, and as every
    stored photon times spread^2 and the distance squared."""
    path = tmp_path / "d.pov"
    path.write_text(DEPOSIT)
    ps = PreparedScene(load_scene(path))
    targets, flags = find_targets(ps)
    settings = ps.settings.photons
    surface, media = shoot(ps, settings, targets, flags, 5, 0.01, settings.spacing)
    light = np.array([0.0, 10.0, 0.0])

    def through_the_bottom(points):
        """Whether the straight path from the light to ``points`` leaves the box by its bottom."""
        at = light + (points - light) * (10.0 / (10.0 - points[:, 1]))[:, None]
        return np.all(np.abs(at[:, [0, 2]]) < 1.0 - 1e-6, axis=1)
    on_floor = (np.abs(surface.point[:, 1] + 0.5) < 1e-9) & through_the_bottom(surface.point)
    crossing = through_the_bottom(media.point)
    assert on_floor.sum() > 100 and crossing.sum() == 20 * on_floor.sum()
    media = Stored(media.point[crossing], media.color[crossing], media.toward[crossing])
    heights = np.unique(np.round(media.point[:, 1], 9))
    np.testing.assert_allclose(heights, 2.0 - (np.arange(20)[::-1] + 0.5) / 20 * 2.0, atol=1e-9)
    spread = settings.spacing / 9.0             # the light is 9 from the box's centre
    travelled = np.linalg.norm(media.point - [0, 10, 0], axis=1)
    np.testing.assert_allclose(media.color, (0.25 * spread ** 2 * travelled ** 3 / 20)[:, None] * np.ones(3),
                               rtol=1e-9)
    # each photon's direction back is up its path, toward the light
    np.testing.assert_allclose(np.einsum("ij,ij->i", media.toward, L_unit(media.point)), 1.0, atol=1e-9)


def L_unit(points):
    v = np.array([0.0, 10.0, 0.0]) - points
    return v / np.linalg.norm(v, axis=1)[:, None]


def test_media_photon_settings_are_read(tmp_path):
    path = tmp_path / "s.pov"
    path.write_text("global_settings { photons { spacing 0.1 media 50, 2 radius 0.1, 1, 0.3, 1.5 } }\n"
                    "camera { location -5 look_at 0 }")
    s = load_scene(path).settings.photons
    assert (s.media_steps, s.media_spacing, s.media_radius, s.media_radius_multiplier) == (50, 2.0, 0.3, 1.5)


@pytest.mark.parametrize("block, body, message", [
    ("media 10, 0", "", "media spacing factor must be greater than zero."),
])
def test_media_photons_errors(tmp_path, block, body, message):
    path = tmp_path / "m.pov"
    path.write_text(f"global_settings {{ photons {{ spacing 0.1 {block} }} }}\ncamera {{ location -5 look_at 0 }}\n"
                    f"{body}")
    with pytest.raises(SceneError) as e:
        load_scene(path)
    assert message in str(e.value) and str(e.value).startswith(str(path))


def test_leg_paths_sort_a_photons_legs_depth_first():
    """POV-Ray traces a photon's refracted leg, and all that follows it, before its reflected one."""
    root = np.zeros(1, np.int64)
    refracted, reflected = child_path(root, 0), child_path(root, reflected_branch(0))
    after_refracted = child_path(refracted, reflected_branch(0))
    keys = [path_order(p, np.array([level])) for p, level in
            ((reflected, 2), (after_refracted, 3), (refracted, 2))]
    assert np.argsort(np.concatenate(keys)).tolist() == [2, 1, 0]


MEDIA_SCENE = Path(__file__).resolve().parent.parent / "scenes" / "108_media_photons.pov"


def test_media_photons_are_saved_and_loaded_as_povray_saves_them(povray, render_both, tmp_path):
    """photons { save_file } with photons in media: POV-Ray's file holds both maps, each in its
    kd-tree's order; povc writes as many photons of each (the same photons to float rounding: 99%
    of the surface ones within 2e-5 of one of POV-Ray's, the media ones all within 1.2e-6), and
    draws from POV-Ray's file what POV-Ray draws (80x60: 99.90% of pixels within 2/255; POV-Ray
    loading povc's file against povc's own image 99.98%)."""
    import subprocess

    from tracer import photons
    from tracer.kd_tree import kd_tree
    from tracer.photons.photon_file import read_photons

    text = MEDIA_SCENE.read_text().replace("radius 0.1, 1, 0.1, 1 }", 'radius 0.1, 1, 0.1, 1 save_file "FILE" }')
    (tmp_path / "pov.pov").write_text(text.replace("FILE", "pov.ph"))
    subprocess.run([povray.exe, "-D", "+W8", "+H6", "-GA", f"+O{tmp_path / 'pov.png'}", str(tmp_path / "pov.pov")],
                   cwd=tmp_path, capture_output=True, timeout=120, check=True)
    (tmp_path / "povc.pov").write_text(text.replace("FILE", "povc.ph"))
    photons.prepare(PreparedScene(load_scene(tmp_path / "povc.pov")))
    theirs, ours = read_photons(tmp_path / "pov.ph"), read_photons(tmp_path / "povc.ph")
    for a, b in zip(theirs, ours):
        assert len(a[0]) == len(b[0]) > 1000
        nearest, _ = kd_tree(a[0]).query(b[0])
        assert np.percentile(nearest, 99) < 1e-3, np.percentile(nearest, [50, 99, 100])
    loading = tmp_path / "load.pov"
    loading.write_text(text.replace('save_file "FILE"', 'load_file "pov.ph"'))
    reference, image = render_both(loading, 80, 60)
    assert difference_metrics(reference, image)["pct_within_2_255"] >= 99.5
