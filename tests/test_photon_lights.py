"""Photons from parallel, cylinder and area lights and through projected_through objects, and
photons in media whose density varies or behind a dispersive interior (tracer/photons/emission.py,
shooting.py, media_deposit.py, leg_paths.py), against POV-Ray 3.7's PhotonShootingTask.

The images are scenes/145-149 (tests/test_suite.py at 80x60) and the tests below at 160x120.
POV-Ray measured against itself: every scene here has one light shooting at one target, which
POV-Ray shoots on one thread from a fresh random table: +WT1 and +WT2 give the same image to the
pixel for each of 145-149 and the cylinder light (160x120).  The photons themselves are compared
with the maps POV-Ray saves: the same count, places and colours.
"""
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import load_scene
from tracer.kd_tree import kd_tree
from tracer.photons import prepare
from tracer.photons.band_filters import BandFilters
from tracer.photons.emission import area_photons, emitted, projected_start
from tracer.photons.leg_paths import child_path, path_order, reflected_branch, refracted_branch
from tracer.photons.photon_file import read_photons
from tracer.photons.photon_map import rgbe_colors
from tracer.photons.random import ShootingRandom
from tracer.photons.settings import PhotonFlags
from tracer.photons.targets import Target
from tracer.prepared_scene import PreparedScene
from tracer.scene import AreaLight, PointLight
from tracer.shapes import Box

SCENES = Path(__file__).resolve().parent.parent / "scenes"
TARGET = Target(0, np.array([0.0, 1.0, 0.0]), 1.5, 1.0, PhotonFlags(target=1.0))


def test_parallel_photons_leave_the_lights_plane_along_its_direction():
    """Every photon goes along the light's direction from the plane through the light across it,
    within the sphere's radius (plus the jitter) of the point facing its centre; theta is a
    radius stepped by the spacing itself, so about pi r^2 / spacing^2 photons are shot."""
    light = PointLight((2.0, 9.0, -3.0), parallel=True, point_at=(0.0, 0.0, 0.0))
    shot = emitted(light, TARGET, 0.05, 0.4, ShootingRandom())
    axis = light.direction
    assert np.allclose(shot.d, axis)
    assert np.allclose((shot.origin - light.location) @ axis, 0.0, atol=1e-9)
    facing = TARGET.center - axis * (axis @ (TARGET.center - light.location))
    reach = np.linalg.norm(shot.origin - facing, axis=1)
    assert reach.max() <= TARGET.radius + 0.05
    assert np.allclose(np.diff(shot.thetas), 0.05) and shot.spread == 0.05
    assert abs(len(shot.d) / (np.pi * TARGET.radius ** 2 / 0.05 ** 2) - 1) < 0.05
    assert np.all(shot.share == 1.0)


def test_area_photons_come_from_every_grid_point_with_a_share_each():
    """photons { area_light }: each direction drawn is shot from each of the size1 x size2 grid
    points, aimed at the target from there, with 1 / (size1 x size2) of the light; the spread is
    widened by sqrt(size1 x size2), so the number of directions falls by as much."""
    area = AreaLight((1.6, 0.0, 0.0), (0.0, 0.0, 1.2), 4, 3)
    plain = PointLight((3.0, 7.0, -2.0))
    light = PointLight((3.0, 7.0, -2.0), area=area, photons=PhotonFlags(area_light=True))
    assert area_photons(light) and not area_photons(PointLight((3.0, 7.0, -2.0), area=area))
    one = emitted(plain, TARGET, 0.02, 0.4, ShootingRandom())
    grid = emitted(light, TARGET, 0.02, 0.4, ShootingRandom())
    assert np.isclose(grid.spread, one.spread * np.sqrt(12))
    assert len(grid.d) % 12 == 0 and np.allclose(grid.share, 1 / 12)
    corners = light.location + np.array([[-0.8, 0, -0.6], [-0.8, 0, 0.6], [0.8, 0, -0.6], [0.8, 0, 0.6]])
    starts = np.unique(grid.origin.round(9), axis=0)
    assert len(starts) == 12 and all((np.abs(starts - c).sum(axis=1) < 1e-9).any() for c in corners)
    # each photon leaves within the sphere's angular radius (and a jitter step) of its own point's aim
    to = TARGET.center - grid.origin
    cos = np.einsum("ij,ij->i", grid.d, to / np.linalg.norm(to, axis=1)[:, None])
    assert np.all(np.arccos(np.minimum(cos, 1)) <= np.arcsin(TARGET.radius / np.linalg.norm(to, axis=1)) + 0.1)
    # a parallel area light shoots from one point, with the spread widened all the same
    flat = PointLight((3.0, 7.0, -2.0), parallel=True, point_at=(0.0, 0.0, 0.0), area=area,
                      photons=PhotonFlags(area_light=True))
    assert not area_photons(flat) and np.isclose(emitted(flat, TARGET, 0.02, 0.4, ShootingRandom()).spread,
                                                 0.02 * np.sqrt(12))


def test_a_projected_photon_starts_where_it_leaves_the_object():
    """POV-Ray moves the photon past the object's last crossing (and counts that distance as
    travelled); a photon that misses it is not shot."""
    box = Box((-1.0, -1.0, -1.0), (1.0, 1.0, 1.0))
    o = np.array([[0.0, 5.0, 0.0], [0.0, 5.0, 0.0]])
    d = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])
    meets, start = projected_start(box, o, d, 1e-4)
    assert meets.tolist() == [True, False] and np.isclose(start[0], 6.0)


def test_a_split_photons_bands_are_traced_one_after_another():
    """POV-Ray traces band 0 of a split photon, and everything after it, before band 1, and the
    reflection after all the bands."""
    root = np.zeros(1, np.int64)
    band0, band1 = (child_path(root, refracted_branch(np.array([b]))) for b in (0, 1))
    after_band0 = child_path(band0, reflected_branch(0))
    reflected = child_path(root, reflected_branch(0))
    keys = np.concatenate([path_order(p, np.array([level])) for p, level in
                           ((reflected, 2), (band1, 2), (after_band0, 3), (band0, 2))])
    assert np.argsort(keys).tolist() == [3, 2, 1, 0]


def _povray_photons(povray, scene: Path, tmp_path):
    """POV-Ray's photons for ``scene`` (its photon map saved and read back: surface, media)."""
    text = scene.read_text()
    saving = tmp_path / scene.name
    saving.write_text(re.sub(r"photons \{ spacing", 'photons { save_file "povray.ph" spacing', text, count=1))
    subprocess.run([povray.exe, "-D", "+W8", "+H6", "-GA", f"+O{tmp_path / 'povray.png'}", saving.name],
                   cwd=tmp_path, capture_output=True, timeout=300, check=True)
    return read_photons(tmp_path / "povray.ph")


@pytest.mark.povray
@pytest.mark.parametrize("name", ["145_photons_parallel", "146_photons_area_light", "147_photons_projected_through",
                                  "148_media_photons_density", "149_media_photons_dispersion"])
def test_povc_shoots_the_photons_povray_shoots(povray, tmp_path, name):
    """The same rings, grid points, projector crossings, bands and media deposits (their draws in
    POV-Ray's order, the varying media's dimming): as many photons on surfaces and in media as
    POV-Ray stores, each where one of POV-Ray's is (to single precision, relative to its distance
    from the origin; a few hundred-thousandths where rounding moved a hit), of the same packed colour."""
    scene = SCENES / f"{name}.pov"
    theirs = _povray_photons(povray, scene, tmp_path)
    ps = PreparedScene(load_scene(scene))
    prepare(ps)
    media = None if ps.media_photon_map is None else ps.media_photon_map.map
    for (point, rgbe, *_), ours in zip(theirs, (ps.photon_map, media)):
        if ours is None:
            assert len(point) == 0
            continue
        assert len(ours) == len(point) > 1000
        distance, twin = kd_tree(ours.point).query(point)
        distance = distance / np.maximum(1.0, np.abs(point).max(axis=1))     # (single precision far away)
        assert np.percentile(distance, 99.9) < 1e-5 and distance.max() < 1e-3, np.percentile(distance, [50, 99.9, 100])
        # the colours: a photon whose leg crossed a media interval too short for a sample goes on
        # black in POV-Ray (its 0 / 0) and in povc; which intervals are that short differs for about
        # 1% of the photons (at the spotlight's edge in the media, the box's corners), else each
        # photon has its twin's colour
        colour = rgbe_colors(rgbe)
        black, black_ours = colour.sum(axis=1) == 0, ours.color[twin].sum(axis=1) == 0
        assert np.mean(black != black_ours) < 0.015, np.mean(black != black_ours)
        lit = ~black & ~black_ours
        same = np.abs(colour - ours.color[twin]).max(axis=1) <= 1e-3 * colour.max(axis=1)
        assert same[lit].mean() > 0.995, same[lit].mean()


CYLINDER = """#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.015 } }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 40 }
light_source { <1, 8, -1> color rgb 1.2 cylinder point_at <0, 0, 0> radius 0.5 falloff 1.1 tightness 1 }
light_source { <-3, 5, -6> color rgb 0.3 photons { refraction off reflection off } }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
sphere { <0, 1, 0>, 0.9
  pigment { color rgbf <1, 0.95, 0.8, 0.95> }
  finish { ambient 0 diffuse 0 phong 0.8 }
  interior { ior 1.5 }
  photons { target refraction on reflection off } }
"""


@pytest.mark.povray
def test_a_cylinder_lights_caustic_matches_povray(render_both, tmp_path):
    """A cylinder light is a parallel light whose photons carry its falloff by their distance
    from its axis (where they start on its plane): 100.0% of pixels within 2/255 at 160x120
    (POV-Ray +WT1 and +WT2 agree to the pixel)."""
    path = tmp_path / "cylinder.pov"
    path.write_text(CYLINDER)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
    # the caustic is there: brighter than the lit floor beside it
    assert reference[85:100, 70:90].max() > reference[85:100, 10:30].max()


@pytest.mark.povray
@pytest.mark.parametrize("name", ["145_photons_parallel", "146_photons_area_light", "147_photons_projected_through"])
def test_the_light_scenes_match_povray_at_160x120(render_both, name):
    """Measured at 160x120: 99.98%, 100%, 99.92% of pixels within 2/255 (POV-Ray +WT1 and +WT2
    agree to the pixel).  The photons are POV-Ray's (above), and so is the gather, walked through
    its tree as its search walks it (kd_search.py); with an exact nearest-photons gather 99.67%,
    99.79%, 99.89%.  (147: 382 floor photons' heights differ in their last bit, which reorders
    POV-Ray's tree; loading POV-Ray's map, 100%.)"""
    reference, ours = render_both(SCENES / f"{name}.pov", 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m


@pytest.mark.povray
def test_a_photon_map_povray_saved_is_gathered_with_povrays_radius(povray, render_both, tmp_path):
    """POV-Ray's map of the parallel light's photons, loaded without a gather radius: povc estimates
    POV-Ray's radius (the estimate walks the map's own tree as POV-Ray does; 99.995% of pixels
    within 2/255 at 160x120, 99.0% with an exact nearest-photon search, whose radius was 3.6% off)."""
    text = (SCENES / "145_photons_parallel.pov").read_text().replace("spacing 0.03 radius 0.2", "spacing 0.05")
    (tmp_path / "save.pov").write_text(text.replace("spacing 0.05", 'spacing 0.05 save_file "p.ph"'))
    subprocess.run([povray.exe, "-D", "+W8", "+H6", "-GA", f"+O{tmp_path / 'save.png'}", "save.pov"],
                   cwd=tmp_path, capture_output=True, timeout=120, check=True)
    loading = tmp_path / "load.pov"
    loading.write_text(text.replace("spacing 0.05", 'spacing 0.05 load_file "p.ph"'))
    reference, ours = render_both(loading, 160, 120)
    assert difference_metrics(reference, ours)["pct_within_2_255"] >= 99.9


INSIDE = """#version 3.7;
global_settings { assumed_gamma 1.0 photons { spacing 0.02 radius 0.2 } }
camera { location <0, 3, -5> look_at <0, 0.5, 0> angle 40 }
light_source { <0.3, 1.2, 0.2> color rgb 1 }
plane { y, 0 pigment { color rgb <0.9, 0.85, 0.8> } finish { diffuse 0.8 ambient 0.1 } }
box { <-1.5, 0.6, -1.5>, <1.5, 0.7, 1.5>
  pigment { color rgbf <1, 1, 1, 0.95> } finish { ambient 0 diffuse 0 }
  interior { ior 1.5 } photons { target refraction on reflection off } }
"""


@pytest.mark.povray
def test_a_light_inside_the_targets_sphere_spreads_its_photons_by_its_distance(povray, tmp_path):
    """POV-Ray divides the spacing by the distance to the target's centre even where the light is
    inside its bounding sphere (povc divided by the sphere's radius: 100648 photons where POV-Ray
    stores 9689); the photons are POV-Ray's, in count and place: aimed at the sphere around the
    target's bounding box in single precision, as POV-Ray keeps it, 9583 of them to the bit (all but
    106 floor photons' heights, 0 or +-1.1e-16), 591 before.  (The image: 97.2% of pixels within
    2/255 at 160x120, 96.4% with the box in double precision, 91% with an exact nearest-photons
    gather; loading POV-Ray's own map gives 100%: what is left is the tree's layout, which the
    heights' last bit changes where the slab's and the floor's photons share a range.  Scene 186,
    the slab collecting none, matches to the pixel.)"""
    folder = tmp_path / "scene"
    folder.mkdir()
    scene = folder / "inside.pov"
    scene.write_text(INSIDE)
    (point, *_), _ = _povray_photons(povray, scene, tmp_path)
    ps = PreparedScene(load_scene(scene))
    prepare(ps)
    assert len(ps.photon_map) == len(point) == 9689
    distance, nearest = kd_tree(ps.photon_map.point).query(point)
    assert distance.max() < 1e-5
    ours = ps.photon_map.point[nearest].astype(np.float32)
    assert np.sum(np.any(ours != point.astype(np.float32), axis=1)) < 200


def test_a_split_photons_later_bands_take_the_filter_povray_holds_by_then():
    """POV-Ray keeps the filter colour of the last surface a photon refracted through in one
    variable: band 0 of a split photon gets the splitting surface's, a later band the one left by
    the bands before it (band_filters.py); here band 0 refracts through a clear surface after."""
    level = 2
    root = np.zeros(1, np.int64)
    bands = [child_path(root, refracted_branch(np.array([b]))) for b in range(3)]
    keys = np.array([[path_order(p, np.array([level]))[0] for p in bands]])
    after_band0 = path_order(child_path(bands[0], refracted_branch(np.array([0]))), np.array([level + 1]))
    glass, clear = np.array([[1.0, 0.9, 0.7]]), np.array([[1.0, 1.0, 1.0]])
    filters = BandFilters()
    filters.refracting(np.array([7]), np.array([keys[0, 0]]), glass)      # the band leaving the glass
    filters.refracting(np.array([7]), after_band0, clear)                  # then through the clear box
    filters.split(np.array([7]), keys, level, glass)
    scale = filters.factors()
    assert (7, int(keys[0, 0])) not in scale
    for b in (1, 2):
        assert np.allclose(scale[(7, int(keys[0, b]))], 1.0 / glass[0])
