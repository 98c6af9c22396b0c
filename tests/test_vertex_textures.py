"""Interpolated vertex textures (tracer/vertex_textures.py): a mesh triangle's texture_list and a
mesh2 face's three texture indices, blended across the face by the hit's corner weights as
POV-Ray's Determine_Textures does (its neglectable textures, below adc_bailout, left out)."""
import numpy as np
import pytest

from sdl import parse_text
from tracer.csg import Union
from tracer.patterns.surface import Surface
from tracer.prepared_scene import PreparedScene
from tracer.uv_coords import corner_weights
from tracer.vertex_textures import VertexTextures

from compare.metrics import difference_metrics

SCENE = """#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1.2, -4> look_at <0, 0.2, 0> angle 50 }
light_source { <-3, 6, -5> rgb 1 }
background { rgb 0.2 }
#declare R = texture { pigment { rgb <1, 0, 0> } finish { phong 0.6 } }
#declare G = texture { pigment { rgbt <0, 1, 0, 0.5> } }
#declare B = texture { pigment { checker rgb <0, 0, 1> rgb 1 scale 0.1 } }
#declare M = mesh {
  triangle { <-2, -0.5, 0>, <-0.2, -0.5, 0>, <-1.1, 1.2, 0> texture_list { R G B } }
  triangle { <-0.2, -0.5, 0>, <-1.1, 1.2, 0>, <-0.2, 1.2, 0.5> texture_list { G B R } }
  triangle { <-2, -0.5, 0>, <-2, -0.5, 1>, <-0.2, -0.5, 0> texture { G } }
}
object { M rotate y * 10 }
object { M scale 0.5 rotate y * -20 translate <2.2, 0.6, 1> }
mesh2 {
  vertex_vectors { 4, <0, -0.5, 0>, <1.8, -0.5, 0.3>, <1.8, 1.2, 0>, <0.2, 1.2, 0> }
  texture_list { 3, texture { R } texture { G } texture { B } }
  face_indices { 2, <0, 1, 2>, 0, 1, 2, <0, 2, 3>, 1 }
}
plane { y, -0.6 pigment { rgb 0.7 } }
"""


def test_corner_weights_are_barycentric():
    corners = np.array([[[0.0, 0, 0], [2, 0, 0], [0, 1, 0]]])
    p = np.array([[0.5, 0.25, 0.0]])
    np.testing.assert_allclose(corner_weights(p, corners), [[0.5, 0.25, 0.25]])


def test_shares_add_each_corners_weight_to_its_texture():
    blend = VertexTextures(["a", "b"], [[0, 1, 1], [1, 0, 0]])
    corners = np.array([[0, 0.2, 0.3, 0.5], [1, 0.6, 0.3, 0.1]])
    surface = Surface(np.zeros((2, 3)), np.zeros((2, 3)), np.zeros((2, 3)), corners=corners)
    np.testing.assert_allclose(blend.shares(surface), [[0.2, 0.8], [0.4, 0.6]], rtol=1e-6)


def test_the_faces_with_three_textures_are_one_part_of_the_mesh():
    scene = parse_text(SCENE)
    mesh = scene.objects[2]
    assert isinstance(mesh, Union)
    blended = [m for m in mesh.items if isinstance(m.texture, VertexTextures)]
    assert len(blended) == 1 and len(blended[0].texture.textures) == 3
    assert blended[0].texture.corners.tolist() == [[0, 1, 2]]
    assert PreparedScene(scene).mesh_places is not None


def test_vertex_textures_match_povray(render_both, tmp_path):
    """Two placements of a mesh with vertex textures (one half clear: its shadows blend too) and a mesh2."""
    path = tmp_path / "vertex_textures.pov"
    path.write_text(SCENE)
    reference, ours = render_both(path, 160, 120)
    m = difference_metrics(reference, ours)
    assert m["pct_within_2_255"] >= 99.5, m
