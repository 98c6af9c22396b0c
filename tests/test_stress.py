"""Numerical stability: the stress scenes of ``scenes/stress/``, judged by povc alone.

Twins of a scene (moved 1e5 / 1e6 units away, scaled by 1e-4 / 1e4, or its
non-coincident Reference) are made by prepending declarations to its text
(``compare.stress.write_twin``), the same files ``python -m compare.stress``
gives POV-Ray.  Renders are 80x60 (81x61 where a scene needs a centre pixel).
"""
from __future__ import annotations

import numpy as np
import pytest

import sdl
from compare import stress as S
from tracer.image import read_image, write_image
from tracer.shapes import Box, Plane, Sphere, Torus

W, H = 80, 60
SCENES = sorted(p.stem for p in S.STRESS_DIR.glob("*.pov") if p.stem != "singular_matrix")


def size(name):
    return S.size_for(name, W, H)


def render(path, name):
    w, h = size(name)
    return S.render_povc_float(path, w, h)


@pytest.fixture(scope="module")
def origin_images():
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = S.to_uint8(render(S.scene_path(name), name))
        return cache[name]
    return get


# ---------------------------------------------------------------- every pixel finite

@pytest.mark.parametrize("name", SCENES)
def test_no_pixel_is_nan_or_infinite(name, tmp_path):
    """Rendered to a float EXR and read back, every value of every stress scene is finite."""
    image = render(S.scene_path(name), name)
    exr = tmp_path / f"{name}.exr"
    write_image(exr, image)
    back = read_image(exr)
    assert back.dtype == np.float32 and back.shape == image.shape
    assert S.nonfinite(back) == 0
    assert S.nonfinite(image) == 0


# ---------------------------------------------------------------- invariance twins

@pytest.mark.parametrize("label", list(S.INVARIANCE_TWINS))
@pytest.mark.parametrize("name", ["invariance", "acne_sphere"])
def test_far_and_scaled_twins_render_the_same_image(name, label, origin_images, tmp_path):
    twin = S.write_twin(S.scene_path(name), label, S.transform_declare(S.INVARIANCE_TWINS[label]), tmp_path)
    image = render(twin, name)
    assert S.nonfinite(image) == 0
    pct = S.match_pct(S.to_uint8(image), origin_images(name))
    assert pct >= S.INVARIANCE_PCT, (
        f"{name} {label}: only {pct:.2f}% of pixels within 2/255 of the origin twin "
        f"(need {S.INVARIANCE_PCT}%)")


CUT_TWINS = {**S.INVARIANCE_TWINS, **S.INVARIANCE_SCENES["invariance_cut"]}


@pytest.mark.parametrize("label", list(CUT_TWINS))
def test_unseen_scene_inside_a_large_sphere_renders_the_same_at_every_scale(label, origin_images, tmp_path):
    """A thin torus, a box with a hole and a sphere on a plane, inside a sphere 1000 times their size:
    the tolerances follow the detail, not the extent (with the extent, 1e-4 gave 93.5%)."""
    name = "invariance_cut"
    twin = S.write_twin(S.scene_path(name), label, S.transform_declare(CUT_TWINS[label]), tmp_path)
    image = render(twin, name)
    assert S.nonfinite(image) == 0
    pct = S.match_pct(S.to_uint8(image), origin_images(name))
    assert pct >= S.INVARIANCE_PCT, f"{name} {label}: only {pct:.2f}% of pixels equal the origin twin's"


@pytest.mark.parametrize("label", list(S.LITERAL_TWINS))
def test_shapes_written_1000_times_smaller_or_larger_render_the_same_image(label, origin_images, tmp_path):
    """A polygon, prisms, a sor, lathes, triangles, a mesh, a disc, a box, a blob and a plane whose
    numbers are all 1000 times smaller (or larger), camera and light with them: their tolerances
    follow their size (before, 1e-3 lost the polygon, the blob and the sor's cap: 93.7%; POV-Ray 93.1%)."""
    name = S.LITERAL_SCENE
    twin = S.write_twin(S.scene_path(name), label, S.LITERAL_TWINS[label], tmp_path)
    image = render(twin, name)
    assert S.nonfinite(image) == 0
    pct = S.match_pct(S.to_uint8(image), origin_images(name))
    assert pct >= S.INVARIANCE_PCT, f"{name} {label}: only {pct:.2f}% of pixels equal the unit twin's"


def test_the_scene_scale_is_the_detail_not_one_huge_object():
    """tracer.tolerances.scene_scale: the lower median of the objects' sizes, at most their extent, capped at 1."""
    from tracer.tolerances import scene_scale

    def box(size, at=0.0):
        return np.full(3, at), np.full(3, at + size / np.sqrt(3))
    assert scene_scale([box(2e-3), box(1e-3), box(3e-3), box(2000.0)]) == pytest.approx(2e-3)
    assert scene_scale([box(5.0), box(8.0)]) == 1.0
    assert scene_scale([box(1e-3), box(1e-3, at=0.1)]) == pytest.approx(1e-3)
    assert scene_scale([None, (np.zeros(3), np.zeros(3))]) == 1.0          # nothing with a size
    # small objects far apart: their size, not the extent (which the old rule took, capped at 1)
    assert scene_scale([box(0.5, at=0.0), box(0.5, at=10.0)]) == pytest.approx(0.5)


@pytest.mark.parametrize("label", ["origin", *S.INVARIANCE_TWINS])
def test_no_self_shadowing_acne_at_any_scale(label, tmp_path):
    path = S.scene_path("acne_sphere")
    if label != "origin":
        path = S.write_twin(path, label, S.transform_declare(S.INVARIANCE_TWINS[label]), tmp_path)
    lit, expected = S.acne_expectation(W, H)
    assert lit.sum() > 500          # the measure has something to look at
    image = S.to_uint8(render(path, "acne_sphere"))
    assert S.acne(image, lit, expected) == 0


# ---------------------------------------------------------------- coincident faces

@pytest.mark.parametrize("name", S.REFERENCE_SCENES)
def test_ambiguous_geometry_equals_its_reference_twin(name, origin_images, tmp_path):
    ref = S.write_twin(S.scene_path(name), "reference", S.REFERENCE_DECLARE, tmp_path)
    reference = S.to_uint8(render(ref, name))
    image = origin_images(name)
    assert S.match_pct(image, reference) == 100.0
    assert S.speckles(image, S.differs(image, reference)) == 0


@pytest.mark.parametrize("name", ["coincident_difference", "coincident_boxes", "identical_union",
                                  "touching_merge", "box_edges"])
def test_ambiguous_geometry_renders_deterministically(name):
    first = render(S.scene_path(name), name)
    second = render(S.scene_path(name), name)
    assert np.array_equal(first, second)


def test_identical_spheres_show_one_colour_each(origin_images):
    image = origin_images("identical_union")
    assert S.mixed_pixels(image) == 0
    # and both unions are there
    assert (image[..., 0] > 150).sum() > 100 and (image[..., 1] > 150).sum() > 100


# ---------------------------------------------------------------- thin, tangent, grazing

def test_thin_far_torus_is_a_clean_band(origin_images):
    image = origin_images("thin_torus")
    assert S.band_defects(image, image[0, 0]) == 0


@pytest.mark.parametrize("name", ["box_edges", "torus_edge_axis", "grazing_plane"])
def test_rays_with_zero_components_behave_like_their_neighbours(name, origin_images):
    assert size(name)[0] % 2 == 1
    assert S.centre_line_defects(origin_images(name)) == 0


def test_axial_ray_sees_through_the_torus_hole(origin_images):
    image = origin_images("torus_edge_axis")
    h, w = image.shape[:2]
    assert np.array_equal(image[h // 2, w // 2], image[0, w // 2])     # background


def hit(shape, o, d):
    o = np.asarray([o], float)
    d = np.asarray([d], float)
    h = shape.hit(o, d, 1e-9, np.inf)
    assert np.all(np.isfinite(h.normal))
    return h


def test_torus_axis_and_tangent_rays():
    torus = Torus(1.0, 0.25)
    assert not hit(torus, (0, 5, 0), (0, -1, 0)).found[0]          # down the axis
    assert not hit(torus, (0, 0, 0), (0, 1, 0)).found[0]           # from the centre, along it
    h = hit(torus, (-5, 0, 0), (1, 0, 0))                           # edge-on, through the middle
    assert h.t[0] == pytest.approx(3.75, abs=1e-9)
    for y in (0.25, 0.25 - 1e-9, 0.25 + 1e-9):                      # tangent to the tube's top
        t, _, _ = torus.crossings(np.array([[-5.0, y, 0]]), np.array([[1.0, 0, 0]]))
        assert np.isfinite(t).sum() % 2 == 0 and not np.isnan(t).any()


def test_thin_torus_from_1000_units_is_accurate():
    torus = Torus(10.0, 0.001)
    t, _, _ = torus.crossings(np.array([[10.0, 1000.0, 0.0]]), np.array([[0.0, -1.0, 0.0]]))
    found = np.sort(t[0][np.isfinite(t[0])])
    assert found == pytest.approx([999.999, 1000.001], abs=1e-9)
    # a ray 0.0009 off the tube's centre line still hits; 0.0011 off misses
    for dx, hits in ((0.0009, True), (0.0011, False)):
        t, _, _ = torus.crossings(np.array([[10.0 + dx, 1000.0, 0.0]]), np.array([[0.0, -1.0, 0.0]]))
        assert bool(np.isfinite(t).any()) == hits


def test_rays_along_box_edges_faces_and_through_corners():
    box = Box((-1, -1, -1), (1, 1, 1))
    h = hit(box, (1, 1, -5), (0, 0, 1))                 # exactly along an edge
    assert h.found[0] and h.t[0] == 4.0
    h = hit(box, (-2, -2, -2), (1, 1, 1))               # exactly through a corner
    assert h.found[0] and h.t[0] == 1.0
    h = hit(box, (1, 0.5, -5), (0, 0, 1))               # inside a face's plane
    assert h.found[0] and h.t[0] == 4.0
    h = hit(box, (1 + 1e-12, 0.5, -5), (0, 0, 1))       # just outside it
    assert not h.found[0]
    h = hit(box, (0.5, 0.5, 0.5), (0, 0, -1))           # from inside, two zero components
    assert h.t[0] == 1.5 and np.array_equal(np.sign(h.normal[0]), [0, 0, -1])


def test_grazing_rays_on_a_plane_and_a_sphere_silhouette():
    plane = Plane((0, 1, 0), 0.0)
    h = hit(plane, (0, 1, 0), (1, -1e-9, 0))
    assert h.t[0] == pytest.approx(1e9, rel=1e-12)
    assert not hit(plane, (0, 1, 0), (1, 0, 0)).found[0]            # parallel
    sphere = Sphere((0, 0, 0), 1.0)
    for y in (1.0, 1.0 - 1e-12, 1.0 + 1e-12):                       # at the silhouette
        h = hit(sphere, (0, y, -5), (0, 0, 1))
        assert not np.isnan(h.t[0])
        if h.found[0]:
            assert h.t[0] == pytest.approx(5.0, abs=1e-5)


# ---------------------------------------------------------------- a singular matrix

def test_singular_matrix_is_refused_with_its_location():
    path = S.scene_path("singular_matrix")
    with pytest.raises(sdl.SceneError) as info:
        sdl.load_scene(path, width=W, height=H)
    e = info.value
    line = next(i for i, text in enumerate(path.read_text().splitlines(), 1) if "matrix <" in text)
    assert (e.filename, e.line) == (str(path), line)
    assert e.column > 0
    assert str(e).startswith(f"{path}:{line}:{e.column}: ")
    assert "singular" in e.message


def test_near_singular_matrix_renders_like_the_shear_it_equals(tmp_path):
    """matrix (rows 1e-6 apart) then scale 1e6 across is a plain shear: same image."""
    base = ("#version 3.7;\ncamera { location <0, 1, -5> look_at 0 }\n"
            "light_source { <3, 5, -4> color rgb 1 }\n")
    near = base + ("box { -0.7, 0.7 matrix <1, 0, 0,  1, 0.000001, 0,  0, 0, 1,  0, 0, 0> "
                   "scale <1, 1e6, 1> pigment { color rgb 1 } }\n")
    shear = base + "box { -0.7, 0.7 matrix <1, 0, 0,  1, 1, 0,  0, 0, 1,  0, 0, 0> pigment { color rgb 1 } }\n"
    images = []
    for i, text in enumerate((near, shear)):
        p = tmp_path / f"m{i}.pov"
        p.write_text(text)
        images.append(S.to_uint8(S.render_povc_float(p, W, H)))
    assert S.match_pct(*images) >= 99.9


def test_stress_table_runs_without_povray(tmp_path):
    rows = S.measure_all(W, H, povray=False, folder=tmp_path)
    text = S.markdown(rows, W, H)
    assert text.count("\n| `") == len(rows) > 20
    assert all(r.povray == "not run" for r in rows if r.scene != "singular_matrix"
               and "other renderer" not in r.check and r.scene != "all")
    assert (tmp_path / "twins" / "invariance--translate_1e6.pov").is_file()
