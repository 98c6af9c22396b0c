"""Participating media (tracer/media.py, sdl/compiler/media.py): the integration against sums
worked out by hand, the SDL rules and POV-Ray's messages, and whole renders against POV-Ray."""
from pathlib import Path

import numpy as np
import pytest

from sdl import SceneError, parse_text
from tracer import Camera, Finish, Interior, Scene, Solid, Texture, render
from tracer.media import HENYEY_GREENSTEIN, ISOTROPIC, MIE_HAZY, RAYLEIGH, Media, integrate, phase
from tracer.shapes import Box, Plane

SCENES = Path(__file__).resolve().parent.parent / "scenes"


def along_z(depth):
    n = len(depth)
    return np.zeros((n, 3)), np.tile([0.0, 0.0, 1.0], (n, 1)), np.asarray(depth, float)


def test_constant_absorption_is_beer_lambert():
    """A constant absorbing medium lets exp(-absorption * depth) through and adds nothing."""
    o, d, depth = along_z([0.5, 2.0, 7.0])
    a = np.array([0.1, 0.5, 2.0])
    through, added = integrate([Media(absorption=a)], [], o, d, depth, None)
    np.testing.assert_allclose(through, np.exp(-a[None, :] * depth[:, None]), rtol=1e-12)
    np.testing.assert_allclose(added, 0.0)


def test_shadow_rays_see_extinction_only():
    """Shadow rays through a constant medium: Beer-Lambert of absorption + extinction * scattering."""
    o, d, depth = along_z([1.5])
    m = Media(absorption=np.full(3, 0.2), emission=np.ones(3), scattering=np.full(3, 0.4), extinction=0.5)
    through, added = integrate([m], [], o, d, depth, None, shadow=True)
    np.testing.assert_allclose(through, np.exp(-(0.2 + 0.5 * 0.4) * 1.5), rtol=1e-12)
    np.testing.assert_allclose(added, 0.0)


def test_method_3_emission_is_povray_riemann_sum():
    """Method 3 with samples 10 (6 sub-intervals, points at k/7 of the interval): the emission of
    each sub-interval is dimmed by the optical depth of those before it, as POV-Ray sums it."""
    o, d, depth = along_z([3.0])
    e, a = np.array([0.3, 0.6, 0.9]), 0.4
    through, added = integrate([Media(absorption=np.full(3, a), emission=e)], [], o, d, depth, None)
    subs = 6
    expected = sum(e * 3.0 * np.exp(-j * a * 3.0 / subs) for j in range(subs)) / subs
    np.testing.assert_allclose(added[0], expected, rtol=1e-12)
    np.testing.assert_allclose(through[0], np.exp(-a * 3.0), rtol=1e-12)


def test_density_scales_the_media():
    """A constant density of 0.25 is the medium with a quarter of its coefficients."""
    o, d, depth = along_z([2.0])
    thin = integrate([Media(absorption=np.ones(3), densities=(Solid((0.25, 0.25, 0.25)),))], [], o, d, depth, None)
    np.testing.assert_allclose(thin[0], np.exp(-0.25 * 2.0), rtol=1e-12)


def test_several_media_add_their_coefficients():
    o, d, depth = along_z([1.0])
    two = integrate([Media(absorption=np.full(3, 0.3)), Media(absorption=np.full(3, 0.5))], [], o, d, depth, None)
    np.testing.assert_allclose(two[0], np.exp(-0.8), rtol=1e-12)


def test_phase_functions():
    """POV-Ray's phase functions: isotropic 1, Henyey-Greenstein with g = 0 isotropic, and the
    forward peaks of Rayleigh and hazy Mie."""
    alpha = np.array([-1.0, 0.0, 1.0])
    np.testing.assert_allclose(phase([Media(scattering_type=ISOTROPIC)], alpha), 1.0)
    np.testing.assert_allclose(phase([Media(scattering_type=HENYEY_GREENSTEIN)], alpha), 1.0)
    g = 0.5
    hg = phase([Media(scattering_type=HENYEY_GREENSTEIN, eccentricity=g)], alpha)
    np.testing.assert_allclose(hg, (1 - g * g) / (1 + g * g - 2 * g * alpha) ** 1.5)
    np.testing.assert_allclose(phase([Media(scattering_type=RAYLEIGH)], alpha), 0.799372013 * (1 + alpha ** 2))
    np.testing.assert_allclose(phase([Media(scattering_type=MIE_HAZY)], np.array([1.0])), 0.576655375 * 10.0)


def glowing_box(hollow, camera_z=-3.0, boxes=((-1, -1, -1), (1, 1, 1)),):
    """The centre pixel of a camera looking along +z through boxes of emitting media (0.25 per
    unit) at a black wall at z = 2."""
    scene = Scene(camera=Camera(location=np.array([0.0, 0.0, camera_z])))
    scene.add(Plane((0, 0, -1), -2, texture=Texture(Solid((0, 0, 0)), Finish(ambient=np.zeros(3), diffuse=0.0))))
    for lo, hi in zip(boxes[::2], boxes[1::2]):
        interior = Interior(media=(Media(emission=np.full(3, 0.25)),), hollow=hollow)
        box = Box(lo, hi, texture=Texture(Solid((1, 1, 1, 0, 1)), Finish(diffuse=0.0, ambient=np.zeros(3)),
                                          interior=interior))
        box.hollow = hollow
        scene.add(box)
    image, _ = render(scene, 1, 1, workers=1)
    return image[0, 0]


def test_a_camera_inside_media_sees_them():
    """From the box's centre to its far side: depth 1."""
    np.testing.assert_allclose(glowing_box(True, camera_z=0.0), 0.25, rtol=1e-9)


def test_overlapping_media_both_act():
    """Box A (z -1..1) and box B (z 0..1.5, wider) overlap: 1 unit in A, 1 in both, 0.5 in B,
    as POV-Ray keeps every interior a ray is in."""
    boxes = ((-1, -1, -1), (1, 1, 1), (-2, -2, 0), (2, 2, 1.5))
    np.testing.assert_allclose(glowing_box(True, boxes=boxes), 0.25 * 1 + 0.5 * 1 + 0.25 * 0.5, rtol=1e-9)


def test_a_ray_through_a_hollow_box_sees_its_emission():
    """Constant emission 0.25 over a depth of 2, nothing absorbed: 0.5 (in linear light)."""
    np.testing.assert_allclose(glowing_box(True), 0.5, rtol=1e-9)


def test_media_in_a_solid_object_are_not_seen():
    """As in POV-Ray, rays inside a non-hollow object compute no media."""
    np.testing.assert_allclose(glowing_box(False), 0.0, atol=1e-12)


MEDIA_BOX = "box {{ -1, 1 pigment {{ rgbt 1 }} hollow interior {{ media {{ {} }} }} }}\n"


def media_of(body):
    scene = parse_text(MEDIA_BOX.format(body), "t.pov")
    return scene.objects[0].texture.interior.media


def test_defaults_are_povray_3_5s():
    (m,) = media_of("emission 1")
    assert (m.method, m.intervals, m.min_samples, m.max_samples, m.aa_level, m.aa_threshold, m.jitter) == \
        (3, 1, 10, 10, 3, 0.1, 0.0)
    assert (m.ratio, m.confidence, m.variance, m.extinction, m.scattering_type) == (0.9, 0.9, 1 / 128, 1.0, 1)


def test_media_items_and_several_media():
    scene = parse_text("box { -1, 1 pigment { rgbt 1 } hollow interior { media { absorption <1,2,3> "
                       "scattering { 5, 0.5 eccentricity 0.3 extinction 0.2 } method 2 intervals 4 samples 2, 6 "
                       "jitter 0.5 aa_level 2 aa_threshold 0.05 ratio 0.7 confidence 0.95 variance 0.01 } "
                       "media { emission 1 density { bozo color_map { [0 rgb 0] [1 rgb 1] } } "
                       "density { spherical } } } }", "t.pov")
    first, second = scene.objects[0].texture.interior.media
    np.testing.assert_allclose(first.absorption, [1, 2, 3])
    assert (first.scattering_type, first.eccentricity, first.extinction) == (5, 0.3, 0.2)
    assert (first.method, first.intervals, first.min_samples, first.max_samples) == (2, 4, 2, 6)
    assert (first.jitter, first.aa_level, first.aa_threshold, first.ratio) == (0.5, 2, 0.05, 0.7)
    assert (first.confidence, first.variance) == (0.95, 0.01)
    assert len(second.densities) == 2


def test_declared_media_and_density():
    scene = parse_text("#declare D = density { spherical }\n#declare M = media { emission 1 density { D } }\n"
                       "sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { M absorption 0.5 } } }",
                       "t.pov")
    (m,) = scene.objects[0].texture.interior.media
    np.testing.assert_allclose(m.emission, 1.0)
    np.testing.assert_allclose(m.absorption, 0.5)
    assert len(m.densities) == 1


def test_object_transforms_after_the_interior_move_the_density():
    scene = parse_text("sphere { 0, 1 pigment { rgbt 1 } hollow interior { media { emission 1 "
                       "density { spherical } } } scale 2 translate x }", "t.pov")
    (m,) = scene.objects[0].texture.interior.media
    # the centre of the density moved with the sphere: full density there, none 2 units out
    np.testing.assert_allclose(m.density(np.array([[1.0, 0, 0], [3.0, 0, 0]]))[:, 0], [1.0, 0.0], atol=1e-12)


@pytest.mark.parametrize("body, expected", [
    ("samples 0", "t.pov:1:66: At least one sample per interval is needed in media."),
    ("samples 3, 2", "t.pov:1:69: Maximum number of samples per interval smaller than minimum number."),
    ("method 4", "t.pov:1:65: Sample method choices are 1, 2, or 3."),
    ("intervals 0", "t.pov:1:68: At least one interval is needed in media."),
    ("aa_level 0", "t.pov:1:67: aa_level in media must be at least one."),
    ("aa_threshold 0", "t.pov:1:71: aa_threshold in media must be greater than zero."),
    ("confidence 1", "t.pov:1:69: Illegal confidence value in media."),
    ("scattering { 1, 0.5 eccentricity 0.5 }", "t.pov:1:71: Eccentricity cannot be used with this scattering type."),
])
def test_bad_media_say_what_povray_says(body, expected):
    with pytest.raises(SceneError) as e:
        media_of(body)
    assert str(e.value) == expected


def test_refused_by_name():
    with pytest.raises(SceneError, match=r"t.pov:1:\d+: .*the 'slope' pattern in a normal"):
        parse_text("sphere { 0, 1 normal { slope y } }", "t.pov")


def test_atmosphere_absorbs_and_dims_lights_that_ask():
    """media { } as a statement: the camera ray to a glowing wall 2 units away through
    absorption 0.5 keeps exp(-1); a light with media_attenuation is dimmed on its way too."""
    wall = "plane { z, 0 pigment { rgb 1 } finish { ambient 1 diffuse 0 } hollow }\n"
    cam = "global_settings { assumed_gamma 1 }\ncamera { location <0, 0, -2> look_at 0 }\n"
    scene = parse_text(cam + wall + "media { absorption 0.5 }", "t.pov")
    assert len(scene.atmosphere) == 1
    image, _ = render(scene, 1, 1, workers=1)
    np.testing.assert_allclose(image[0, 0], np.exp(-1.0), rtol=1e-9)
    lit = cam + ("plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } hollow }\n"
                 "light_source { <0, 0, -4>, 1 media_attenuation on }\nmedia { absorption 0.5 }")
    image, _ = render(parse_text(lit, "t.pov"), 1, 1, workers=1)
    # the light crosses 4 units, the view 2
    np.testing.assert_allclose(image[0, 0], np.exp(-2.0) * np.exp(-1.0), rtol=1e-9)


def test_fog_dims_lights_with_media_attenuation():
    """With media_attenuation the fog attenuates the light on its way (adding no fog colour to it, as
    POV-Ray's shadow rays do), then the view: exp(-4/8) of the light, exp(-2/8) of the wall plus fog."""
    base = ("global_settings { assumed_gamma 1 }\ncamera { location <0, 0, -2> look_at 0 }\n"
            "plane { z, 0 pigment { rgb 1 } finish { ambient 0 diffuse 1 } hollow }\n"
            "fog { distance 8 color rgb 0.5 }\nlight_source { <0, 0, -4>, 1 %s }")
    view = np.exp(-2 / 8)
    plain, _ = render(parse_text(base % "", "t.pov"), 1, 1, workers=1)
    dimmed, _ = render(parse_text(base % "media_attenuation on", "t.pov"), 1, 1, workers=1)
    np.testing.assert_allclose(plain[0, 0], view * 1.0 + (1 - view) * 0.5, rtol=1e-9)
    np.testing.assert_allclose(dimmed[0, 0], view * np.exp(-4 / 8) + (1 - view) * 0.5, rtol=1e-9)


def test_non_hollow_media_warn(capsys):
    parse_text("box { -1, 1 pigment { rgbt 1 } interior { media { emission 1 } } }", "t.pov")
    assert "t.pov:1:" in capsys.readouterr().err


def test_media_interaction_off():
    scene = parse_text("light_source { 0, 1 media_interaction off media_attenuation off }", "t.pov")
    assert scene.lights[0].media_interaction is False


def test_media_scene_matches_povray_at_320x240(render_both):
    """scenes/70_media.pov (absorbing, emitting, scattering under a spotlight, density patterns)."""
    reference, ours = render_both(SCENES / "70_media.pov", 320, 240)
    close = np.abs(reference.astype(int) - ours.astype(int)).max(axis=2) <= 2
    assert close.mean() >= 0.995


def test_jittered_media_stay_within_povrays_own_spread(povray, tmp_path):
    """With jitter POV-Ray is not deterministic (its threads draw the random numbers): povc differs
    from it by no more than 1.5 times what it differs from itself between +WT1 and +WT2."""
    from compare.options import RenderOptions
    from compare.povc import render_uint8
    from compare.povray import render_reference

    text = (SCENES / "70_media.pov").read_text()
    text = text.replace("scattering { 1, 0.35 } intervals 2", "scattering { 1, 0.35 } intervals 2 jitter 0.6")
    text = text.replace("emission <1.2, 0.6, 0.2>", "emission <1.2, 0.6, 0.2> jitter 0.8")
    scene = tmp_path / "jittered_media.pov"
    scene.write_text(text)
    one, two = (render_reference(scene, RenderOptions(width=160, height=120, extra=(f"+WT{n}",))).image.astype(int)
                for n in (1, 2))
    ours = render_uint8(scene, RenderOptions(width=160, height=120))[0].astype(int)
    off = lambda a, b: (np.abs(a - b).max(axis=2) > 2).mean()
    spread = max(off(one, two), 1.0 / one[..., 0].size)
    assert off(ours, one) <= 1.5 * spread and off(ours, two) <= 1.5 * spread


@pytest.mark.parametrize("edits", [
    # method 2 (stratified samples, no jitter: deterministic), more intervals
    {"scattering { 1, 0.35 } intervals 2": "scattering { 1, 0.35 } intervals 3 method 2 samples 4",
     "emission <1.2, 0.6, 0.2>": "emission <1.2, 0.6, 0.2> method 2 samples 3 intervals 4"},
    # hazy Mie and Rayleigh phases, deeper adaptive refinement, two media in one interior
    {"scattering { 1, 0.35 } intervals 2": "scattering { 2, 0.35 } intervals 3 aa_level 5 aa_threshold 0.02 samples 3",
     "absorption <0.15, 0.6, 0.9>": "absorption <0.15, 0.6, 0.9> scattering { 4, 0.3 }"},
], ids=["method2", "phases"])
def test_media_settings_match_povray(render_both, tmp_path, edits):
    text = (SCENES / "70_media.pov").read_text()
    for old, new in edits.items():
        assert old in text
        text = text.replace(old, new)
    scene = tmp_path / "media_settings.pov"
    scene.write_text(text)
    reference, ours = render_both(scene, 160, 120)
    assert (np.abs(reference.astype(int) - ours.astype(int)).max(axis=2) <= 2).mean() >= 0.995


def test_moved_copies_of_a_declared_object_carry_their_densities(render_both, tmp_path):
    """object { Declared translate ... } twice: each copy's density pattern moves with it."""
    scene = tmp_path / "copies.pov"
    scene.write_text("#version 3.7;\nglobal_settings { assumed_gamma 1 }\ncamera { location <0,0,-6> look_at 0 }\n"
                     "light_source { <5,5,-5> color 1 }\n#declare S = sphere { 0, 1 pigment { rgbt 1 } hollow "
                     "interior { media { emission 1 density { spherical } } } }\n"
                     "object { S translate x*1.2 }\nobject { S scale 0.8 translate -x*1.2 }\n")
    reference, ours = render_both(scene, 80, 60)
    assert (np.abs(reference.astype(int) - ours.astype(int)).max(axis=2) <= 2).mean() >= 0.995


def test_moved_declared_csg_with_density_media(render_both, tmp_path):
    """The same for a declared union whose interior is given to the whole."""
    scene = tmp_path / "csg_copies.pov"
    scene.write_text("#version 3.7;\nglobal_settings { assumed_gamma 1 }\ncamera { location <0,0,-6> look_at 0 }\n"
                     "#declare U = union { sphere { 0, 0.8 } sphere { x * 0.9, 0.6 } pigment { rgbt 1 } hollow "
                     "interior { media { emission 1 density { spherical scale 0.8 } } } }\n"
                     "object { U translate <0.6, 0.9, 0> }\nobject { U rotate z * 40 translate <-1.5, -0.6, 0> }\n")
    reference, ours = render_both(scene, 80, 60)
    assert (np.abs(reference.astype(int) - ours.astype(int)).max(axis=2) <= 2).mean() >= 0.995
