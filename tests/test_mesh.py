"""mesh, mesh2, triangle, smooth_triangle (tracer/shapes/mesh.py, sdl/compiler/meshes.py).

The nearest hit is checked against a brute-force oracle (every triangle by Moeller and
Trumbore's barycentric test, written here), the smooth normal against the blend it
must be at the corners and the centroid, a mesh with an inside vector against the box
it bounds (crossings and inside flags), and instancing by the rows a placed mesh costs.
"""
import numpy as np
import pytest

from sdl import load_scene
from sdl.errors import SceneError
from tracer import compiled
from tracer.csg import Union
from tracer.flat import FlatPrimitives, split_flat
from tracer.instance import Instance
from tracer.shapes import Box
from tracer.shapes.mesh import Mesh, SinglePrecisionMesh
from tracer.transform import Transform

RNG = np.random.default_rng(5)


def _soup(n):
    """n small random triangles in a box of side 4."""
    corner = RNG.uniform(-2, 2, (n, 1, 3))
    points = corner + RNG.normal(0, 0.25, (n, 3, 3))
    return points.reshape(-1, 3), np.arange(3 * n).reshape(-1, 3)


def _oracle_nearest(points, faces, o, d):
    """(t, distance from the nearest edge in barycentric terms) of each ray's nearest triangle."""
    p1, p2, p3 = (points[faces[:, k]] for k in range(3))
    e1, e2 = p2 - p1, p3 - p1
    best = np.full(len(o), np.inf)
    margin = np.full(len(o), np.inf)
    for r in range(len(o)):
        h = np.cross(d[r], e2)
        a = np.einsum("ij,ij->i", e1, h)
        with np.errstate(divide="ignore", invalid="ignore"):
            f = 1.0 / a
            s = o[r] - p1
            u = f * np.einsum("ij,ij->i", s, h)
            q = np.cross(s, e1)
            v = f * (q @ d[r])
            t = f * np.einsum("ij,ij->i", e2, q)
        ok = (np.abs(a) > 1e-12) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-4)
        if ok.any():
            k = np.argmin(np.where(ok, t, np.inf))
            best[r] = t[k]
            margin[r] = min(u[k], v[k], 1 - u[k] - v[k])
    return best, margin


def _flat(*shapes):
    return FlatPrimitives(split_flat(list(shapes))[0], compiled.load())


def test_the_nearest_hit_is_the_brute_force_nearest():
    points, faces = _soup(3000)
    mesh = Mesh(points, faces)
    o = RNG.uniform(-3, 3, (400, 3))
    d = RNG.normal(size=(400, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    want, margin = _oracle_nearest(points, faces, o, d)
    got = _flat(mesh).hit(o, d, 1e-4, 1e7)
    clear = margin > 1e-7            # rays through an edge may take either triangle
    assert np.isfinite(want[clear]).sum() > 100
    assert np.array_equal(np.isfinite(got.t[clear]), np.isfinite(want[clear]))
    hit = clear & np.isfinite(want)
    assert np.allclose(got.t[hit], want[hit], rtol=1e-9)


def test_a_placed_mesh_is_the_mesh_with_transformed_points():
    points, faces = _soup(400)
    move = Transform.scale((1.5, 0.7, 1.2)).then(Transform.rotate((20, 40, -10))).then(
        Transform.translate((0.3, -0.2, 0.5)))
    placed = Mesh(points, faces).transformed(move)
    baked = Mesh(np.c_[points, np.ones(len(points))] @ move.matrix.T[:, :3], faces)
    o = RNG.uniform(-4, 4, (2000, 3))
    d = RNG.normal(size=(2000, 3))
    got, want = _flat(placed).hit(o, d, 1e-4, 1e7), _flat(baked).hit(o, d, 1e-4, 1e7)
    assert got.found.sum() > 200
    assert (got.found == want.found).mean() > 0.999       # edge rays aside
    both = got.found & want.found
    assert np.allclose(got.t[both], want.t[both], rtol=1e-7)


def test_the_smooth_normal_blends_the_vertex_normals():
    p = np.array([[0.0, 0, 0], [2, 0, 0], [0, 1.5, 0]])
    n = np.array([[0.0, 0, 1], [1, 0, 1], [0, 1, 1]]) / np.sqrt([1, 2, 2])[:, None]
    mesh = Mesh(p, [[0, 1, 2]], n, [[0, 1, 2]])
    at = np.vstack([p, p.mean(axis=0)])
    got = mesh.local_normal(at, np.zeros(4, np.int64))
    want = np.vstack([n, n.mean(axis=0)])
    got /= np.linalg.norm(got, axis=1)[:, None]
    want /= np.linalg.norm(want, axis=1)[:, None]
    assert np.allclose(got, want, atol=1e-12)
    flat = Mesh(p, [[0, 1, 2]])
    assert np.allclose(np.abs(flat.local_normal(at, np.zeros(4, np.int64))), [0, 0, 1])


def _cube(inside):
    c = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = [f for a, b, cc, dd in quads for f in ((a, b, cc), (a, cc, dd))]
    return Mesh(c, faces, inside=inside)


def test_a_closed_mesh_with_an_inside_vector_is_the_solid_it_bounds():
    o = RNG.uniform(-3, 3, (3000, 3))
    d = RNG.normal(size=(3000, 3))
    t, start, _ = _cube((0.2, 1, 0.1)).crossings(o, d)
    bt, bstart, _ = Box((-1, -1, -1), (1, 1, 1)).crossings(o, d)
    assert not start.any() and not bstart.any()
    n = np.isfinite(t).sum(axis=1)
    bn = np.isfinite(bt).sum(axis=1)
    clean = (n == bn)                   # rays through an edge cross two triangles there
    assert clean.mean() > 0.99 and (bn[clean] == 2).sum() > 300
    assert np.allclose(np.where(np.isfinite(t[clean, :2]), t[clean, :2], 0),
                       np.where(np.isfinite(bt[clean]), bt[clean], 0), atol=1e-9)
    # without one it has no inside: each crossing enters and leaves at once
    t2, _, _ = _cube(None).crossings(o, d)
    hits = np.isfinite(t2).sum(axis=1)
    assert set(np.unique(hits[clean])) <= {0, 4} and (hits[clean] == 2 * bn[clean]).all()


def test_placements_of_one_mesh_share_its_triangles():
    points, faces = _soup(500)
    mesh = SinglePrecisionMesh(points, faces)
    placed = [Instance(mesh).transformed(Transform.translate((3.0 * k, 0, 0))) for k in range(40)]
    flat = _flat(Union(placed))
    one = _flat(mesh)
    assert flat.count == 40
    assert len(flat.par) - 40 == len(one.par) - 1        # one copy of the overflow rows


def test_single_precision_keeps_points_as_povray_keeps_them():
    points = np.array([[0.1, 0.2, 0.3], [1.1, 0.2, 0.3], [0.1, 1.7, 0.3]])
    mesh = SinglePrecisionMesh(points, [[0, 1, 2]])
    assert np.array_equal(mesh.vertices, points.astype(np.float32).astype(float))
    assert not np.array_equal(mesh.vertices, points)


def _load(tmp_path, text, capsys=None):
    path = tmp_path / "scene.pov"
    path.write_text("camera { location <0, 0, -5> look_at 0 }\n" + text)
    return load_scene(str(path), width=32, height=24)


def test_triangles_with_textures_of_their_own_become_one_mesh_per_texture(tmp_path):
    scene = _load(tmp_path, """
        #declare R = texture { pigment { color rgb x } }
        #declare G = texture { pigment { color rgb y } }
        mesh { triangle { 0, x, y texture { R } } triangle { 0, y, z texture { G } }
               triangle { 0, z, x texture { R } } triangle { x, y, z } pigment { color rgb 1 } }""")
    (node,) = scene.objects
    assert isinstance(node, Union)
    counts = sorted(m.count for m in node.items)
    assert counts == [1, 1, 2]


def test_mesh2_reads_its_lists_as_povray_does(tmp_path):
    scene = _load(tmp_path, """
        mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <1,1,0>, <0,1,0>, }
                normal_vectors { 2, <0,0,-1>, <0,1,-1> }
                face_indices { 2, <0,1,2>, <0,2,3> }
                normal_indices { 1, <0,1,1> }
                inside_vector z  pigment { color rgb 1 } }""")
    (mesh,) = scene.objects
    assert mesh.count == 2 and mesh.inside is not None
    smooth = mesh._table[:, 15]
    assert sorted(smooth) == [0.0, 1.0]             # the first face smooth, the second flat


@pytest.mark.parametrize("text, message", [
    ("mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,3> } }",
     "face index out of range"),
    ("mesh2 { vertex_vectors { 4, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> } }",
     "vertex_vectors has 4 entries but 3 are given"),
    ("mesh2 { face_indices { 1, <0,1,2> } }", "needs its vertex_vectors"),
    ("mesh { triangle { 0, x, 2*x } }", "no triangles in triangle mesh"),
    ("#declare T = texture { pigment { color rgb 1 } }\n"
     "mesh2 { vertex_vectors { 3, 0, x, y } texture_list { 1, texture { T } } face_indices { 1, <0, 1, 2>, 0, 1 } }",
     "takes one texture index or three"),
    ("#declare T = texture { pigment { color rgb 1 } }\n"
     "mesh2 { vertex_vectors { 3, 0, x, y } texture_list { 1, texture { T } } face_indices { 1, <0, 1, 2>, 0, 0, 1 } }",
     "Texture index out of range in mesh2."),
])
def test_mesh_errors_name_the_place(tmp_path, text, message):
    with pytest.raises(SceneError) as e:
        _load(tmp_path, text)
    assert message in str(e.value) and "scene.pov:" in str(e.value)


def test_a_degenerate_triangle_is_dropped_with_povrays_warning(tmp_path, capsys):
    scene = _load(tmp_path, "triangle { 0, x, 2*x }  smooth_triangle { 0, z, x, -z, y, z }")
    assert capsys.readouterr().err.count("Degenerate triangle") == 2
    assert all(isinstance(o, Union) and not o.items for o in scene.objects)


def test_long_literal_lists_are_read_at_once_and_mean_what_the_parser_reads(tmp_path):
    from sdl.lexer import lex_text
    vertices = RNG.uniform(-1, 1, (60, 3)).round(4)
    listed = ",\n".join(f"<{x}, {y}, {z}>" for x, y, z in vertices)
    faces = ", ".join(f"<{k}, {k + 1}, {k + 2}>" for k in range(0, 57, 3))
    literal = f"mesh2 {{ vertex_vectors {{ 60, {listed} }} face_indices {{ 19, {faces} }} }}\nsphere {{ 0, 1 }}"
    tokens = lex_text(literal, "s.pov")
    lists = [t for t in tokens if t.type == "MESH_LIST"]
    assert len(lists) == 2 and np.array_equal(lists[0].data[1], vertices)
    sphere = next(t for t in tokens if t.type == "SPHERE")
    assert sphere.line == literal.count("\n") + 1 and sphere.column == 1
    # an expression among the numbers: the list is left to the parser, and means the same
    spelled = literal.replace("<0, 1, 2>", "<0, 0.5 * 2, 2>")
    assert sum(t.type == "MESH_LIST" for t in lex_text(spelled, "s.pov")) == 1
    a, b = (_load(tmp_path, text).objects[0] for text in (literal, spelled))
    assert np.array_equal(a._table, b._table) and np.array_equal(a.vertices, b.vertices)
