"""Photons in a scene with media (tracer/photons/through_media.py): photons crossing hollow
media are dimmed by them on the way, as POV-Ray's photon rays are, and media's light samples
heed photon targets unless the media say collect off.  The images against POV-Ray are
scenes/107_photons_media.pov (test_scenes, 160x120: 99.93% of pixels within 2/255; the same
scene without the media's emission 99.99%, without the box's media 99.98%, the rest being the
caustic's edge as in the photon scenes without media)."""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer.media import Media, collect_photons
from tracer.photons.shooting import shoot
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
    return shoot(ps, ps.settings.photons, targets, flags, 5, 0.01, ps.settings.photons.spacing)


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


def test_photons_in_media_stay_refused(tmp_path):
    path = tmp_path / "m.pov"
    path.write_text("global_settings { photons { spacing 0.1 media 100 } }\ncamera { location -5 look_at 0 }")
    with pytest.raises(SceneError) as e:
        load_scene(path)
    assert "photons in media (photons { media }) are not supported yet" in str(e.value)
