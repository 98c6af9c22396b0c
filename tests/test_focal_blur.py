"""Focal blur and the camera normal: POV-Ray's aperture grids (data), the rays' geometry, the
rounds and the confidence test, and the SDL's rules.  The images against POV-Ray are the
focal_blur_* and normal* scenes of tests/data/cameras (tests/test_cameras.py)."""
from __future__ import annotations

import math
import subprocess
from pathlib import Path

import numpy as np
import pytest

from sdl import SceneError, load_scene, parse_text
from tracer import render
from tracer import focal_blur as fb
from tracer.camera import Camera
from tracer.camera_samples import image_coordinates, image_plane_rays, pinhole_rays, pixel_colors, sample_rays
from tracer.confidence import chdtri, sample_thresholds
from tracer.image import read_image
from tracer.normals import Normal, perturb

SCENES = Path(__file__).parent / "data" / "cameras"


# ------------------------------------------------------------------ the grids (POV-Ray's data)
@pytest.mark.parametrize("size", [7, 19, 37])
def test_hexagonal_grids_are_rings_of_a_hexagonal_lattice(size):
    """Each table has its size, its rings add up to it, its points are distinct, inside the
    aperture, and sit on a hexagonal lattice twice the jitter apart."""
    grid = np.array(fb.HEX_GRIDS[size])
    assert grid.shape == (size, 2) and sum(fb.RINGS[size]) == size
    assert len({tuple(p) for p in grid}) == size
    assert (np.hypot(grid[:, 0], grid[:, 1]) < 0.5).all()
    # nearest neighbours: all at the same spacing, twice the jitter (to the tables' 6 digits)
    d = np.hypot(*(grid[:, None, :] - grid[None, :, :]).transpose(2, 0, 1))
    nearest = np.where(d > 0, d, np.inf).min(axis=1)
    assert np.allclose(nearest, nearest[0], atol=2e-6)
    assert math.isclose(nearest[0], 2 * fb.HEX_JITTER[size], rel_tol=1e-5)


def test_grid_transcription_checksums():
    """The tables, summed as transcribed (checked point by point against tracepixel.cpp when
    they were written): a changed digit changes these."""
    assert np.abs(np.array(fb.HEX_7)).sum() == pytest.approx(2.154702, abs=1e-9)
    assert np.abs(np.array(fb.HEX_19)).sum() == pytest.approx(6.797434, abs=1e-9)
    assert np.abs(np.array(fb.HEX_37)).sum() == pytest.approx(14.21688, abs=1e-9)
    assert np.abs(np.array(fb.GRID_4)).sum() == 2.0


def test_halton_points_on_the_disc():
    assert [fb._halton(2, i) for i in range(3)] == [0.5, 0.25, 0.75]
    assert fb._halton(3, 0) == pytest.approx(1 / 3) and fb._halton(3, 2) == pytest.approx(1 / 9)
    x, y = fb._on_disc(0)
    assert math.hypot(x, y) == pytest.approx(math.sqrt(0.125)) and math.atan2(y, x) == pytest.approx(2 * math.pi / 3)


@pytest.mark.parametrize("samples, first", [(3, fb.GRID_4[:3]), (5, fb.GRID_4), (7, fb.HEX_7), (30, fb.HEX_19),
                                            (80, fb.HEX_37)])
def test_sample_grid_starts_with_the_standard_grid(samples, first):
    """The best standard grid comes first; the other points are on the disc, none twice."""
    points, reach, rings = fb.sample_grid(samples)
    assert points.shape == (samples, 2)
    np.testing.assert_array_equal(points[:len(first)], first)
    assert (np.hypot(points[:, 0], points[:, 1]) <= 0.5 + 1e-12).all()
    assert len({tuple(p) for p in points}) == samples
    assert reach == fb.HEX_JITTER.get(samples, 0.5 / math.sqrt(samples))


def test_thresholds_are_the_chi_square_test():
    t = sample_thresholds(10, 0.9, 0.01)
    assert t[8] == pytest.approx(0.01)          # the test at max_samples - 1 is the variance itself
    assert (np.diff(t) > 0).all()
    assert sample_thresholds(1, 0.9, 0.01).tolist() == [0.0]


# ------------------------------------------------------------------ the rays
def _camera(**kw):
    c = Camera.look_at(location=(1, 2, -5), look_at=(0, 0, 0), angle=50)
    c.focal_blur = fb.FocalBlur(aperture=0.8, samples=19, focal_distance=4.0, **kw)
    return c


def test_blurred_rays_meet_the_pinhole_ray_at_the_focal_distance():
    """Every sample's ray passes through the point the pinhole ray reaches at the focal distance
    (measured along the direction), and starts on the aperture, perpendicular to the view."""
    cam = _camera()
    sx, sy = np.array([3.2, 40.7, 100.1]), np.array([9.9, 50.0, 70.3])
    o0, d0, _ = cam.rays_through(160, 120, sx, sy)
    focus = cam.location + image_plane_rays(cam, d0) * (4.0 / np.linalg.norm(cam.direction))
    for number in (0, 5, 18):
        o, d = fb.deflected(cam.focal_blur, cam, sx, sy, number, image_plane_rays(cam, d0))
        np.testing.assert_allclose(np.linalg.norm(d, axis=1), 1.0)
        shift = o - cam.location
        assert np.abs(shift @ cam.direction).max() < 1e-12 and (np.linalg.norm(shift, axis=1) <= 0.4 * 1.5).all()
        along = np.einsum("ij,ij->i", focus - o, d)
        np.testing.assert_allclose(o + along[:, None] * d, focus, atol=1e-9)


def test_image_plane_rays_are_direction_plus_u_right_plus_v_up():
    cam = _camera()
    px, py = np.array([0.0, 17.5, 159.0]), np.array([0.0, 80.0, 119.0])
    _, d, _ = cam.rays_through(160, 120, px, py)
    u, v = image_coordinates(160, 120, px, py)
    expected = cam.direction + u[:, None] * cam.right + v[:, None] * cam.up
    np.testing.assert_allclose(image_plane_rays(cam, d), expected, atol=1e-12)


def test_rounds_stop_when_the_samples_agree():
    """A flat colour stops after the first round (7 on a 19 grid) unless min_samples asks for more;
    a noisy one takes them all."""
    calls = []

    def flat(sx, sy, number, rows):
        calls.append(number)
        return np.full((len(sx), 4), 0.25), np.ones(len(sx), bool)

    out = fb.pixel_colors(fb.FocalBlur(1.0, 19, 1.0), [0.0, 5.0], [0.0, 3.0], flat)
    assert calls == list(range(7)) and np.allclose(out, 0.25)
    calls.clear()
    fb.pixel_colors(fb.FocalBlur(1.0, 19, 1.0, min_samples=10), [0.0], [0.0], flat)
    assert calls == list(range(13))                       # the rounds of 7 and 6
    rng = np.random.default_rng(1)

    def noisy(sx, sy, number, rows):
        calls.append(number)
        return rng.random((len(sx), 4)), np.ones(len(sx), bool)

    calls.clear()
    fb.pixel_colors(fb.FocalBlur(1.0, 30, 1.0), [0.0], [0.0], noisy)
    assert calls == list(range(30))


def test_sub_pixel_offsets_stay_in_the_pixel_and_repeat():
    dx, dy = fb.sub_pixel_offsets(np.arange(50.0), np.full(50, 7.0), 3)
    assert (np.abs(dx) <= 0.5 + 1 / 16).all() and (np.abs(dy) <= 0.5 + 1 / 16).all()
    assert len(set(dx.round(9))) > 10
    np.testing.assert_array_equal(fb.sub_pixel_offsets(np.arange(50.0), np.full(50, 7.0), 3)[0], dx)


def test_camera_normal_tilts_rays_by_the_pattern_at_the_image_point():
    cam = Camera.look_at(location=(0, 1, -5), look_at=(0, 0, 0), angle=60)
    plain = sample_rays(cam, 80, 60, np.array([10.0, 40.0]), np.array([5.0, 30.0]), 0, 2)[1]
    cam.normal = Normal("bumps", 0.6)
    tilted = sample_rays(cam, 80, 60, np.array([10.0, 40.0]), np.array([5.0, 30.0]), 0, 2)[1]
    u, v = image_coordinates(80, 60, np.array([10.0, 40.0]), np.array([5.0, 30.0]))
    expected = perturb(cam.normal, cam.normal.transform, plain, np.stack([u, v, 0 * u], axis=1), 2)
    np.testing.assert_allclose(tilted, expected)
    assert np.abs(tilted - plain).max() > 1e-3


def test_pixel_colors_of_a_camera_normal_trace_its_rays():
    cam = Camera.look_at(location=(0, 1, -5), look_at=(0, 0, 0), angle=60)
    cam.normal = Normal("bumps", 0.6)
    out = pixel_colors(cam, 8, 6, np.arange(8.0), np.zeros(8), lambda o, d: np.c_[d, np.zeros(len(d))])
    np.testing.assert_allclose(out[:, :3], sample_rays(cam, 8, 6, np.arange(8.0), np.zeros(8), 0, 2)[1])


# ------------------------------------------------------------------ the SDL
def test_focal_blur_from_sdl():
    cam = parse_text("camera { location <0, 0, -5> look_at 0 angle 40 aperture 0.5 blur_samples 4, 20 "
                     "focal_point <0, 3, -1> confidence 0.8 variance 0.01 }").camera
    assert cam.focal_blur == fb.FocalBlur(0.5, 20, 5.0, min_samples=4, confidence=0.8, variance=0.01)
    # no focal point: the direction's length as angle left it
    cam = parse_text("camera { angle 90 right x aperture 1 blur_samples 7 }").camera
    assert cam.focal_blur.focal_distance == pytest.approx(0.5) and cam.focal_blur.min_samples == 0
    # neither angle nor look_at: 1, whatever the direction
    assert parse_text("camera { direction 3*z aperture 1 blur_samples 7 }").camera.focal_blur.focal_distance == 1.0
    assert parse_text("camera { aperture 1 }").camera.focal_blur is None
    assert parse_text("camera { blur_samples 10 }").camera.focal_blur is None


def test_illegal_confidence_and_variance_keep_the_defaults(capsys):
    cam = parse_text("camera { aperture 1 blur_samples 7 confidence 2 variance -1 }", "t.pov").camera
    assert (cam.focal_blur.confidence, cam.focal_blur.variance) == (0.9, 1e-4)
    assert "Illegal confidence value. Default is used." in capsys.readouterr().err


@pytest.mark.parametrize("text, message", [
    ("camera { aperture 1 blur_samples 0 }", "t.pov:1:34: Illegal number of focal blur samples."),
    ("camera { aperture 1 blur_samples 9, 5 }", "t.pov:1:34: Focal blur samples minimum must not be larger"),
    ("camera { panoramic direction <0, 0.3, 1> aperture 1 blur_samples 5 }", "focal blur on a panoramic camera whose vectors"),
])
def test_focal_blur_refusals(text, message):
    with pytest.raises(SceneError, match=message):
        parse_text(text, "t.pov")


# ------------------------------------------------------------------ POV-Ray against itself
def test_povray_focal_blur_does_not_depend_on_its_threads(povray, tmp_path):
    """Why povc's focal blur is compared pixel by pixel (tests/test_cameras.py) and not by its
    spread: POV-Ray's samples are a function of the pixel, so one thread and four give the same
    image (measured: identical, also at 160x120, for focal_blur_37 which stops adaptively)."""
    scene = SCENES / "focal_blur_37.pov"
    images = []
    for threads in (1, 4):
        out = tmp_path / f"wt{threads}.png"
        subprocess.run([povray.exe, f"+I{scene}", f"+L{SCENES}", "+W80", "+H60", "-D",
                        f"+WT{threads}", f"+O{out}", "-GA"], check=True, capture_output=True, timeout=300)
        images.append(read_image(out))
    assert np.array_equal(images[0], images[1])
    assert images[0].std() > 0.05


@pytest.mark.parametrize("name", ["focal_blur_7", "normal"])
def test_both_tracing_paths_see_the_same_samples(monkeypatch, name):
    """The whole-path kernel and the numpy stages trace the rays made here alike."""
    images = []
    for kernels in ("", "hits"):
        monkeypatch.setenv("POVC_KERNELS", kernels)
        scene = load_scene(SCENES / f"{name}.pov", width=32, height=24)
        images.append(render(scene, 32, 24, workers=1)[0])
    assert np.abs(images[0] - images[1]).max() < 1e-6
    assert images[0].std() > 0.05


def test_orthographic_focal_blur_starts_near_the_location_as_povrays_does():
    """POV-Ray's focal blur puts every orthographic ray's start on the aperture around the location
    (not on the image plane), aimed at the point the focal distance along the direction."""
    cam = parse_text("camera { orthographic location <0, 1, -6> look_at <0, 1, 0> aperture 0.4 blur_samples 7 "
                     "focal_point <0, 1, -2> }").camera
    o, d, made = sample_rays(cam, 40, 30, np.array([0.0, 39.0]), np.array([0.0, 29.0]), 3, 2)
    assert made.all() and (np.linalg.norm(o - cam.location, axis=1) < 0.4).all()
    focus = cam.location + 4.0 * cam.direction / np.linalg.norm(cam.direction)
    along = np.einsum("ij,ij->i", focus - o, d)
    np.testing.assert_allclose(o + along[:, None] * d, np.tile(focus, (2, 1)), atol=1e-9)


# POV-Ray 3.7's chdtri(df, y), from its source/backend/math/chi2.cpp compiled and run (g++ -O1):
# off the exact quantiles below 26 degrees of freedom (its log gamma on [2, 3)), and 0 at (1, 0.99)
POVRAY_CHDTRI = [
    (1, 0.5, 0.499275697571388), (2, 0.5, 1.38629436111989), (3, 0.5, 2.47504142693717),
    (12, 0.5, 11.3403223774241), (26, 0.5, 25.3364581174773), (36, 0.5, 35.335572835577),
    (1, 0.9, 0.0170986593055154), (6, 0.9, 2.20413065649864), (25, 0.9, 16.5947584274065),
    (36, 0.9, 25.6432998798511), (1, 0.95, 0.00425643112170479), (7, 0.95, 2.19944381236465),
    (13, 0.95, 5.94921089485203), (19, 0.95, 10.19456318777), (36, 0.95, 23.2686090188938),
    (119, 0.95, 94.8112369393083), (1, 0.99, 0.0), (2, 0.99, 0.0201006717070029),
    (12, 0.99, 3.57056897060439), (26, 0.99, 12.1981469235056),
]


@pytest.mark.parametrize("df, y, expected", POVRAY_CHDTRI)
def test_chdtri_is_povrays(df, y, expected):
    assert chdtri(df, y) == pytest.approx(expected, rel=1e-12, abs=1e-15)


def test_povrays_chdtri_is_not_the_exact_quantile_below_26_degrees():
    """Why it is POV-Ray's own: at 13 degrees of freedom it is 1% off, enough to stop a pixel's
    samples a round earlier (scene 86 and focal_blur_37 differed at 0.3% of pixels with the exact one)."""
    from scipy.special import chdtri as exact
    assert chdtri(13, 0.95) / exact(13, 0.95) == pytest.approx(1.0097, abs=1e-4)
    assert chdtri(36, 0.95) == pytest.approx(exact(36, 0.95), rel=1e-12)


def test_bokeh_points_fall_where_its_pigment_is_light():
    """A ring pigment: the first points, drawn while the tries are few, all lie on the ring; the
    grid keeps the Halton sequence's first points it accepts, and no rounds (4 samples at a time)."""
    cam = parse_text("camera { aperture 1 blur_samples 20 bokeh { pigment { onion color_map { [0 rgb 0] "
                     "[0.3 rgb 0] [0.35 rgb 1] [0.5 rgb 1] [0.55 rgb 0] } translate <0.5, 0.5, 0> } } }").camera
    points, reach, rings = cam.focal_blur.grid
    r = np.hypot(points[:, 0], points[:, 1])
    assert points.shape == (20, 2) and rings == () and reach == pytest.approx(0.5 / math.sqrt(20))
    assert ((r > 0.28) & (r < 0.56)).all()
    assert tuple(points[0]) == pytest.approx((0.75 - 0.5, 1 / 9 - 0.5))      # Halton point 3: (3/4, 1/9)


def test_bokeh_without_a_pigment_is_none():
    assert parse_text("camera { aperture 1 blur_samples 7 bokeh { } }").camera.focal_blur.bokeh is None


def _raw_ray(kind, cam, u, v):
    """Test oracle: POV-Ray's ray of each bending camera type before it is made unit (CreateCameraRay)."""
    unit = lambda w: w / np.linalg.norm(w)
    r, up, d = unit(cam.right), unit(cam.up), unit(cam.direction)
    a = math.radians(cam.angle)
    if kind == "ultra_wide_angle":
        x, y = u * a, v * a * np.linalg.norm(cam.up) / np.linalg.norm(cam.right)
        return math.sin(x) * r + math.sin(y) * up + math.cos(x) * math.cos(y) * d
    if kind == "cylinder 1":
        return math.sin(u * a) * r + v * np.linalg.norm(cam.up) * up + math.cos(u * a) * d
    if kind == "cylinder 2":
        return u * np.linalg.norm(cam.right) * r + math.sin(v * a) * up + math.cos(v * a) * d
    across, height = (0.5 - u) * math.pi, v * math.pi
    return math.cos(across) * cam.right + math.tan(height) * cam.up + math.sin(across) * cam.direction


@pytest.mark.parametrize("kind", ["ultra_wide_angle", "cylinder 1", "cylinder 2", "panoramic"])
def test_pinhole_rays_recover_povrays_lengths(kind):
    """The bending types' rays before POV-Ray makes them unit, found from the unit rays alone."""
    cam = Camera.look_at(location=(1, 2, -5), look_at=(0, 0, 0), angle=50)
    cam.kind, cam.angle = kind, 150.0
    px, py = np.array([3.0, 40.0, 71.0]), np.array([50.0, 5.0, 33.0])
    _, d, _ = cam.rays_through(80, 60, px, py)
    u, v = image_coordinates(80, 60, px, py)
    expected = np.array([_raw_ray(kind, cam, a, b) for a, b in zip(u, v)])
    np.testing.assert_allclose(pinhole_rays(cam, d), expected, rtol=1e-9, atol=1e-12)
