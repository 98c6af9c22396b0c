"""mesh_camera: which face a pixel's ray comes from (distributions 0-2, POV-Ray's half-pixel shift),
the rays' origins and directions, the SDL's rules and refusals, and scenes of one face a pixel
against POV-Ray at 320x240 (their meshes generated here: 76800 triangles each)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from compare.metrics import difference_metrics
from sdl import SceneError, parse_text
from tracer.mesh_camera import CameraMesh, MeshCamera
from tracer.transform import Transform

SCENES = Path(__file__).parent / "data" / "cameras"
TRIANGLE = "triangle { <0, 0, 0>, <0, 1, 0>, <1, 0, 0> }"      # facing +z, its centroid (1/3, 1/3, 0)


def grid_mesh(cols: int, rows: int, x0, x1, y0, y1, z) -> str:
    """A mesh2 of one triangle per cell of a cols x rows grid, row by row from the top, facing +z
    (heights ``z(x, y)``)."""
    xs, ys = np.linspace(x0, x1, cols + 1), np.linspace(y1, y0, rows + 1)
    x, y = np.meshgrid(xs, ys)
    v = np.stack([x, y, z(x, y)], -1).reshape(-1, 3)
    j, i = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    k = (j * (cols + 1) + i).ravel()
    faces = np.stack([k, k + cols + 1, k + 1], -1)
    vertices = ",".join(f"<{a:.6f},{b:.6f},{c:.6f}>" for a, b, c in v)
    indices = ",".join(f"<{a},{b},{c}>" for a, b, c in faces)
    return f"mesh2 {{ vertex_vectors {{ {len(v)}, {vertices} }} face_indices {{ {len(faces)}, {indices} }} }}\n"


def uv_mesh(cols: int, rows: int, uv_low: float, uv_high: float, normals: bool = False) -> str:
    """A mesh2 dish of two triangles a cell of a cols x rows grid, its uv coordinates the grid's
    spread over [uv_low, uv_high] (outside it a baking camera finds no face); with ``normals``, a
    normal a vertex, tilted outwards more than the dish is."""
    x, y = np.meshgrid(np.linspace(-2, 2, cols + 1), np.linspace(1.5, -1.5, rows + 1))
    v = np.stack([x, y, _dish(x, y)], -1).reshape(-1, 3)
    u, w = np.meshgrid(np.linspace(uv_low, uv_high, cols + 1), np.linspace(uv_high, uv_low, rows + 1))
    uv = np.stack([u, w], -1).reshape(-1, 2)
    j, i = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    k = (j * (cols + 1) + i).ravel()
    faces = np.concatenate([np.stack([k, k + cols + 1, k + 1], -1), np.stack([k + 1, k + cols + 1, k + cols + 2], -1)])
    vertices = ",".join(f"<{a:.6f},{b:.6f},{c:.6f}>" for a, b, c in v)
    uvs = ",".join(f"<{a:.6f},{b:.6f}>" for a, b in uv)
    indices = ",".join(f"<{a},{b},{c}>" for a, b, c in faces)
    normal_text = ""
    if normals:
        n = np.stack([0.4 * v[:, 0], 0.4 * v[:, 1], -np.ones(len(v))], -1)
        normal_text = f"normal_vectors {{ {len(n)}, " + ",".join(f"<{a:.6f},{b:.6f},{c:.6f}>" for a, b, c in n) + " } "
    return (f"mesh2 {{ vertex_vectors {{ {len(v)}, {vertices} }} {normal_text}uv_vectors {{ {len(uv)}, {uvs} }} "
            f"face_indices {{ {len(faces)}, {indices} }} }}\n")


def _flat(x, y):
    return 0 * x


def _dish(x, y):
    return 0.15 * (x * x + y * y)


# ------------------------------------------------------------------ faces and rays
def _grid_camera(distribution, counts, rays=1, **kw):
    meshes = [CameraMesh(np.arange(n * 3, dtype=float).reshape(n, 3), np.tile((0.0, 0.0, 1.0), (n, 1)))
              for n in counts]
    return MeshCamera(rays, distribution, meshes, **kw)


def test_faces_are_numbered_row_by_row_after_the_half_pixel_shift():
    """POV-Ray shifts the pixel half a pixel up before truncating: rows 0 and 1 both take row 0."""
    cam = _grid_camera(0, [40])
    mesh, face, made = cam._faces(10, 4, np.array([0.0, 9.0, 3.0, 3.0, 3.0]), np.array([0.0, 0.0, 1.0, 2.0, 3.0]), 0)
    assert face.tolist() == [0, 9, 3, 13, 23] and made.all()
    _, face, made = _grid_camera(0, [12])._faces(10, 4, np.array([1.0, 2.0]), np.array([2.0, 2.0]), 0)
    assert made.tolist() == [True, False]          # face 12 is beyond the mesh: no ray


def test_distribution_1_counts_the_meshes_as_one_list():
    cam = _grid_camera(1, [15, 20], rays=1)
    mesh, face, made = cam._faces(10, 5, np.array([4.0, 4.0, 4.0, 6.0]), np.array([0.0, 3.0, 4.0, 4.0]), 0)
    assert mesh[made].tolist() == [0, 1, 1] and face[made].tolist() == [4, 24 - 15, 34 - 15]
    assert made.tolist() == [True, True, True, False]      # face 36 of 35
    # a second ray per pixel looks beyond the list, as POV-Ray's does
    assert not cam._faces(10, 5, np.array([0.0]), np.array([0.0]), 1)[2].any()


def test_distribution_2_places_the_meshes_side_by_side():
    cam = _grid_camera(2, [50, 45])
    mesh, face, made = cam._faces(10, 10, np.array([2.0, 7.0, 7.0]), np.array([0.0, 0.0, 9.0]), 0)
    assert mesh.tolist() == [0, 1, 1]
    assert face.tolist() == [2, 7, 8 * 5 + 7] and made.tolist() == [True, True, False]


def test_rays_start_at_centroids_along_the_normals_transformed():
    mesh = parse_text(f"#declare M = mesh {{ {TRIANGLE} }}\n"
                      "camera { mesh_camera { 1 0 mesh { M scale 2 translate y } } location <0, 0, 0.5> }").camera.mesh
    o, d, made = mesh.rays(10, 10, np.array([0.0]), np.array([0.0]), 0)
    np.testing.assert_allclose(o[0], (2 / 3, 1 + 2 / 3, 1.0))      # the centroid moved 0.5 along +z, then scaled
    np.testing.assert_allclose(d[0], (0, 0, 1))
    backwards = parse_text(f"camera {{ mesh_camera {{ 1 0 mesh {{ {TRIANGLE} }} }} direction -z }}").camera.mesh
    np.testing.assert_allclose(backwards.rays(10, 10, np.array([0.0]), np.array([0.0]), 0)[1][0], (0, 0, -1))


def test_face_normals_are_as_written_and_degenerate_faces_dropped():
    points = [[0, 0, 0], [0, 1, 0], [1, 0, 0], [2, 0, 0]]
    m = CameraMesh.from_triangles(points, points, [[0, 2, 3], [0, 2, 1]], transform=Transform.translate((0, 0, 1)))
    assert m.count == 1 and np.allclose(m.normals[0], (0, 0, -1))


def test_baking_finds_the_first_face_holding_the_uv_point():
    """Faces are searched in the order written; a point outside every uv triangle finds none."""
    corners = np.zeros((3, 3, 3))
    uv = np.array([[[0, 0], [0, 1], [1, 0]], [[0, 0], [0, 0.5], [0.5, 0]], [[0.5, 0.5], [0.5, 1], [1, 0.5]]], float)
    mesh = CameraMesh(corners, np.tile((0.0, 0.0, 1.0), (3, 1)), uv=uv)
    face, weights = mesh.uv_faces(np.array([0.1, 0.6, 0.95, 0.2]), np.array([0.1, 0.6, 0.95, 0.2]))
    assert face.tolist() == [0, 2, -1, 0]
    np.testing.assert_allclose(weights[0], (0.8, 0.1, 0.1))


def test_baked_rays_start_on_the_face():
    text = ("camera { mesh_camera { 1 3 mesh { triangle { <0, 0, 0>, <0, 2, 0>, <2, 0, 0> uv_vectors <0, 0>, "
            "<0, 1>, <1, 0> } } } }")
    mesh = parse_text(text).camera.mesh
    o, d, made = mesh.rays(10, 10, np.array([1.0, 9.0]), np.array([8.0, 0.0]), 0)
    # pixel (1, 8): x 1.5, y 7.5 -> uv (0.1, 0.2) -> the point 2 * (0.1 u-corner + 0.2 v-corner)
    assert made.tolist() == [True, False]
    np.testing.assert_allclose(o[0], (0.2, 0.4, 0.0), atol=1e-12)
    np.testing.assert_allclose(d[0], (0, 0, 1))


@pytest.mark.parametrize("text, message", [
    ("mesh_camera { 0 0 mesh { T } }", "Rays per pixel may not be 0"),
    ("mesh_camera { 1 4 mesh { T } }", "Unrecognized distribution method"),
    ("mesh_camera { 2 2 mesh { T } mesh { T } }", "Rays per pixel must be 1 for distribution method #2 or #3"),
    ("mesh_camera { 2 0 mesh { T } }", "Rays per pixel must be <= number of meshes for distribution method #0"),
    ("mesh_camera { 1 0 mesh { T } smooth }", "Smooth can only be used with distribution method #3"),
    ("mesh_camera { 1 3 mesh { T } smooth }", "smooth in a mesh_camera needs vertex normals on every face"),
    ("mesh_camera { 1 0 mesh { T } } aperture 1 blur_samples 7",
     "focal blur on a mesh_camera of distribution 0 takes a mesh for each of its 7 blur samples"),
])
def test_mesh_camera_refusals(text, message):
    with pytest.raises(SceneError, match=message):
        parse_text("camera { " + text.replace("mesh { T }", f"mesh {{ {TRIANGLE} }}") + " }", "t.pov")


# ------------------------------------------------------------------ against POV-Ray
SETUPS = {
    # two meshes, two rays a pixel averaged: a dish (the rays fan out) and a tilted flat grid
    "distribution_0": lambda w, h: ('#declare A = ' + grid_mesh(w, h, -2, 2, -1.5, 1.5, _dish) + '#declare B = '
                                    + grid_mesh(w, h, -2, 2, -1, 2, _flat) + "camera { mesh_camera { 2 0 mesh { A "
                                    "translate -6*z } mesh { B rotate 5*x translate -5*z } } location <0, 0, 0.3> }"),
    # the faces of two meshes as one list: the top half of the image from one, the bottom from the other
    "distribution_1": lambda w, h: ('#declare A = ' + grid_mesh(w, h // 2, -2, 2, 0, 1.5, _dish) + '#declare B = '
                                    + grid_mesh(w, h // 2, -2, 2, -1.5, 0, _flat)
                                    + "camera { mesh_camera { 1 1 mesh { A translate -6*z } mesh { B rotate -10*y "
                                    "translate -6*z } } }"),
    # side by side (POV-Ray counts the image's x in each mesh's face index: the right one shows its own faces
    # shifted, and makes no rays below its last face)
    "distribution_2": lambda w, h: ('#declare A = ' + grid_mesh(w // 2, h, -2, 0, -1.5, 1.5, _dish) + '#declare B = '
                                    + grid_mesh(w // 2, h, 0, 2, -1.5, 1.5, _flat)
                                    + "camera { mesh_camera { 1 2 mesh { A translate -6*z } mesh { B translate -6*z } "
                                    "} }"),
    # texture baking: the faces found by their uv coordinates (a 40 x 30 grid of them over most of the image)
    "distribution_3": lambda w, h: ('#declare A = ' + uv_mesh(40, 30, 0.05, 0.9) + "camera { mesh_camera { 1 3 "
                                    "mesh { A rotate 10*y translate -6*z } } location <0, 0, 0.2> }"),
    # ... with smooth: each ray along the face's vertex normals blended at its point
    "distribution_3_smooth": lambda w, h: ('#declare A = ' + uv_mesh(40, 30, 0.05, 0.9, normals=True)
                                           + "camera { mesh_camera { 1 3 mesh { A translate -6*z } smooth } "
                                           "location <0, 0, 0.2> }"),
}


@pytest.mark.parametrize("name", sorted(SETUPS))
def test_mesh_camera_matches_povray_at_320x240(render_both, tmp_path, name):
    scene = tmp_path / f"mesh_camera_{name}.pov"
    scene.write_text('#include "_scene.inc"\n' + SETUPS[name](320, 240) + "\n")
    reference, ours = render_both(scene, 320, 240, library_paths=(SCENES,))
    m = difference_metrics(reference, ours)
    print(f"mesh camera {name} at 320x240:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


# a maximum ray distance: camera rays see no surface beyond it (the sky instead), and the fog thickens over
# that distance on the rays that escape, as POV-Ray's; the rays they spawn look as far as any
# (the rays all start outside the solid objects: POV-Ray reuses the interiors the first ray of each thread
# starts in for every ray of a mesh camera, so the fog of rays starting inside one depends on its threads)
REACHED = {
    "max_distance": lambda w, h: ('#declare A = ' + grid_mesh(w, h, -2, 2, -1.5, 1.5, _dish) + "camera { "
                                  "mesh_camera { 1 0 9.5 mesh { A translate <0, 0.6, -8> } } location <0, 0, 0.3> }"),
    "max_distance_fog": lambda w, h: ('#declare A = ' + grid_mesh(w, h, -2, 2, -1.5, 1.5, _dish) + "camera { "
                                      "mesh_camera { 1 0 9.5 mesh { A translate <0, 0.6, -8> } } "
                                      "location <0, 0, 0.3> } fog { distance 6 color rgb <0.8, 0.8, 0.9> }"),
}


@pytest.mark.parametrize("name", sorted(REACHED))
def test_mesh_camera_max_distance_matches_povray_at_160x120(render_both, tmp_path, name):
    scene = tmp_path / f"mesh_camera_{name}.pov"
    scene.write_text('#include "_scene.inc"\n' + REACHED[name](160, 120) + "\n")
    reference, ours = render_both(scene, 160, 120, library_paths=(SCENES,))
    m = difference_metrics(reference, ours)
    print(f"mesh camera {name} at 160x120:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10


# focal blur on a mesh camera moves no ray (POV-Ray's mesh camera has no aperture jitter): each pixel takes
# the blur's rounds of samples at its sub-pixel points, sample k being the mesh camera's ray k
BLURRED = {
    # sample k from mesh k: two meshes, two samples
    "distribution_0": lambda w, h: ('#declare A = ' + grid_mesh(w, h, -2, 2, -1.5, 1.5, _dish) + '#declare B = '
                                    + grid_mesh(w, h, -2, 2, -1, 2, _flat) + "camera { mesh_camera { 1 0 mesh { A "
                                    "translate -6*z } mesh { B rotate 5*x translate -5*z } } location <0, 0, 0.3> "
                                    "aperture 1 blur_samples 2 }"),
    # samples after the first look past the faces: they make no ray, and the pixel is divided by all
    "distribution_1": lambda w, h: ('#declare A = ' + grid_mesh(w, h, -2, 2, -1.5, 1.5, _dish) + "camera { "
                                    "mesh_camera { 1 1 mesh { A translate -6*z } } aperture 0.5 blur_samples 4 }"),
    # baking: the samples' sub-pixel points find points across the pixel's faces (antialiasing)
    "distribution_3": lambda w, h: ('#declare A = ' + uv_mesh(40, 30, 0.05, 0.9) + "camera { mesh_camera { 1 3 "
                                    "mesh { A rotate 10*y translate -6*z } } location <0, 0, 0.2> aperture 0.3 "
                                    "blur_samples 7, 19 confidence 0.5 variance 0.001 }"),
}


@pytest.mark.parametrize("name", sorted(BLURRED))
def test_focal_blur_on_a_mesh_camera_matches_povray_at_160x120(render_both, tmp_path, name):
    scene = tmp_path / f"mesh_camera_blurred_{name}.pov"
    scene.write_text('#include "_scene.inc"\n' + BLURRED[name](160, 120) + "\n")
    reference, ours = render_both(scene, 160, 120, library_paths=(SCENES,))
    m = difference_metrics(reference, ours)
    print(f"mesh camera {name} with focal blur at 160x120:", m)
    assert m["pct_within_2_255"] >= 99.5, m
    assert reference.std() > 10
