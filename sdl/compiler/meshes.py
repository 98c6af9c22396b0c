"""triangle, smooth_triangle, mesh { } and mesh2 { }: the compiler's rules.

Each becomes a ``tracer.shapes.mesh.Mesh``, set up from the points as POV-Ray
reads them (parse.cpp): a lone triangle keeps double precision, a mesh single
precision; degenerate triangles (three points on a line) are dropped; a
smooth triangle in a mesh whose three normals agree is flat; a lone smooth
triangle whose normals do not all lie on one side of its plane is degenerate
(POV-Ray draws nothing of it).

Triangles of a mesh may each name a texture: the mesh becomes a union of
meshes, one per texture (the triangles without one take the mesh's), which
renders the same image.  The triangles with a texture at each corner (a
triangle's ``texture_list { T1 T2 T3 }``, a mesh2 face's three texture
indices) make one part whose texture blends them across each face
(``tracer/vertex_textures.py``).  uv coordinates are kept with the
triangles as written (``declared_triangles``, with the vertices and normals)
for a mesh camera (``tracer/mesh_camera.py``) and uv_mapping (``tracer/uv_coords.py``).
"""
from __future__ import annotations

import numpy as np
from lark import Token

from tracer.csg import Union
from tracer.vertex_textures import VertexTextures
from tracer.shapes.mesh import EPSILON, Mesh, SinglePrecisionMesh

from .. import values
from ..materials import TextureEdit
from ..values import to_vector
from .objects import _warn


class _MeshTriangle:
    """One triangle of a mesh { }: its points, its normals (None: flat), its texture and its uv
    coordinates (3, 2) (POV-Ray's default: all zero)."""
    __slots__ = ("points", "normals", "texture", "uv")

    def __init__(self, points, normals=None, texture=None, uv=None):
        self.points, self.normals, self.texture = points, normals, texture
        self.uv = np.zeros((3, 2)) if uv is None else uv


class _TriangleUV:
    """uv_vectors on a mesh triangle."""
    __slots__ = ("uv",)

    def __init__(self, uv):
        self.uv = uv


class _MeshRef:
    """``mesh { Id ... }``: a declared mesh, copied."""
    def __init__(self, token):
        self.token = token


class _Inside:
    """inside_vector v."""

    def __init__(self, vector):
        self.vector = vector


class _Section:
    """One list of a mesh2 { }: its name, its count, and its entries (an array, or the values as written)."""

    def __init__(self, name, count, entries):
        self.name, self.count, self.entries = name, count, entries


def _section_rule(name):
    """The rule of a mesh2 list: its name, its count and its entries (``mesh2_list``)."""
    return lambda self, c: _Section(name, *c[0])


class _TriangleTextures:
    """texture_list { T1 T2 T3 } on a mesh triangle: a texture per vertex, interpolated."""

    def __init__(self, edits):
        self.edits = edits


VERTEX_TEXTURES = "vertex textures"     # the key of a mesh's part of faces with a texture at each corner


def _degenerate(p1, p2, p3) -> bool:
    """POV-Ray's test: the cross product of two edges is exactly zero."""
    return float(np.linalg.norm(np.cross(p1 - p2, p3 - p2))) == 0.0


def _nonzero(n, warned):
    """A mesh normal of (near) zero length becomes <1, 0, 0>, as POV-Ray makes it (warning once)."""
    if (np.abs(n) < EPSILON).all():
        warned.append(True)
        return np.array([1.0, 0.0, 0.0])
    return n


def _differ(a, b, c) -> bool:
    """Whether three unit normals differ (POV-Ray's test for a smooth triangle in a mesh)."""
    return float(np.dot(a - b, a - b)) > EPSILON or float(np.dot(a - c, a - c)) > EPSILON


class MeshRules:
    """The rules of triangle, smooth_triangle, mesh and mesh2."""

    def _vectors(self, c, first, count):
        return [self.vec3(c, k) for k in range(first, first + count)]

    # -- lone triangles -----------------------------------------------------------
    def triangle(self, c):
        p1, p2, p3 = self._vectors(c, 1, 3)
        if _degenerate(p1, p2, p3):
            _warn(c[0], "Degenerate triangle. Please remove.")
            return self.apply_mods(Union([], origin=self.origin(c[0])), c[4:], 4)
        node = Mesh([p1, p2, p3], [[0, 1, 2]], origin=self.origin(c[0]))
        return self.apply_mods(node, c[4:], 4)

    def smooth_triangle(self, c):
        p1, n1, p2, n2, p3, n3 = self._vectors(c, 1, 6)
        lengths = [float(np.linalg.norm(n)) for n in (n1, n2, n3)]
        degenerate = min(lengths) == 0.0 or _degenerate(p1, p2, p3)
        if not degenerate:
            n1, n2, n3 = (n / length for n, length in zip((n1, n2, n3), lengths))
            plane = np.cross(p1 - p2, p3 - p2)
            sides = [float(np.dot(plane, n)) for n in (n1, n2, n3)]
            degenerate = not (all(s < 0 for s in sides) or all(s > 0 for s in sides))
        if degenerate:
            _warn(c[0], "Degenerate triangle. Please remove.")
            return self.apply_mods(Union([], origin=self.origin(c[0])), c[7:], 7)
        node = Mesh([p1, p2, p3], [[0, 1, 2]], [n1, n2, n3], [[0, 1, 2]], origin=self.origin(c[0]))
        return self.apply_mods(node, c[7:], 7)

    # -- mesh { } -------------------------------------------------------------------
    def mesh_triangle(self, c):
        return self._mesh_triangle(c, self._vectors(c, 1, 3), None, 4)

    def mesh_smooth_triangle(self, c):
        p1, n1, p2, n2, p3, n3 = self._vectors(c, 1, 6)
        return self._mesh_triangle(c, [p1, p2, p3], [n1, n2, n3], 7)

    def _mesh_triangle(self, c, points, normals, first_mod):
        texture, uv = None, None
        for k in range(first_mod, len(c)):
            if isinstance(c[k], _TriangleUV):
                uv = c[k].uv
            if isinstance(c[k], _TriangleTextures):
                texture = c[k]
            if isinstance(c[k], TextureEdit):
                texture = c[k]
        return _MeshTriangle(points, normals, texture, uv)

    def triangle_uv(self, c):
        return _TriangleUV(np.array([self.convert(k, c[k], to_vector, 2, "a uv vector") for k in range(3)], float))

    def triangle_textures(self, c):
        return _TriangleTextures([TextureEdit(token.data, []) for token in c])

    def mesh_hierarchy(self, c):
        """hierarchy on|off: POV-Ray's switch for the mesh's bounding tree, which only saves time
        (povc's mesh always has its hierarchy)."""
        return None

    def inside_vector(self, c):
        return _Inside(self.vec3(c, 0, "the inside vector"))

    def mesh_ref(self, c):
        return _MeshRef(c[0])

    def mesh(self, c):
        """mesh { triangle { } smooth_triangle { } ... [inside_vector v] modifiers }, or mesh { Id modifiers }."""
        if len(c) > 1 and isinstance(c[1], _MeshRef):
            return self.apply_mods(self._instance(c[1].token.data, c[1].token), c[2:], 2)
        triangles, mods, inside, warned = [], [], None, []
        for k, item in enumerate(c[1:], 1):
            if isinstance(item, _MeshTriangle):
                if mods:
                    self.fail(k, "the triangles of a mesh come before its modifiers")
                p1, p2, p3 = item.points
                if item.normals is not None:
                    item.normals = [_nonzero(n, warned) for n in item.normals]
                if _degenerate(p1, p2, p3):
                    continue
                triangles.append(item)
            elif isinstance(item, _Inside):
                inside = item.vector
            elif item is not None:
                mods.append((k, item))
        if warned:
            _warn(c[0], "Normal vector in mesh cannot be zero - changing it to <1,0,0>.")
        if not triangles:
            self.fail(0, "no triangles in triangle mesh")
        points = np.array([t.points for t in triangles], float).reshape(-1, 3)
        faces = np.arange(len(points)).reshape(-1, 3)
        normals, normal_faces = [], []
        for j, t in enumerate(triangles):
            if t.normals is not None:
                units = [n / np.linalg.norm(n) for n in t.normals]
                if _differ(*units):
                    normal_faces.append([len(normals), len(normals) + 1, len(normals) + 2])
                    normals.extend(units)
                    continue
            normal_faces.append([-1, -1, -1])
        keys, textures = [], {}
        for t in triangles:
            edits = t.texture.edits if isinstance(t.texture, _TriangleTextures) else [t.texture]
            key = tuple(self._texture_key(edit) for edit in edits)
            textures.update(zip(key, edits))
            keys.append(key if len(key) == 3 else key[0])
        uv = np.array([t.uv for t in triangles], float).reshape(-1, 3, 2)
        return self._mesh_node(c, points, faces, np.array(normals).reshape(-1, 3), np.array(normal_faces),
                               keys, textures, inside, mods, exact=points, uv=uv)

    @staticmethod
    def _texture_key(edit):
        """Triangles naming the same declared texture share a part of the mesh."""
        if edit is None:
            return None
        return id(edit.base) if edit.base is not None and not edit.items and type(edit) is TextureEdit else id(edit)

    def _mesh_node(self, c, vertices, faces, normals, normal_faces, keys, textures, inside, mods, exact=None,
                   uv=None):
        """The mesh (a union of one mesh per texture when its triangles have their own), modified.
        ``keys`` holds each face's texture key (into ``textures``), None (the mesh's own) or the
        keys of its three corners' textures."""
        origin = self.origin(c[0])
        groups = {}
        for j, key in enumerate(keys):
            groups.setdefault(VERTEX_TEXTURES if isinstance(key, tuple) else key, []).append(j)

        def part(rows):
            rows = np.asarray(rows)
            mesh = SinglePrecisionMesh(vertices, faces[rows], normals if len(normals) else None,
                                       normal_faces[rows], exact=exact, inside=inside, origin=origin)
            # each triangle's corner uv as written, by its vertices (tracer/uv_coords.py: uv_mapping)
            mesh.face_vertices = faces[rows]
            mesh.face_uv = np.zeros((len(rows), 3, 2)) if uv is None else np.asarray(uv)[rows]
            return mesh

        if list(groups) == [None]:
            node = part(np.arange(len(faces)))
        else:
            members = []
            for key, rows in groups.items():
                member = part(rows)
                if key == VERTEX_TEXTURES:
                    member.texture = self._vertex_textures([keys[j] for j in rows], textures)
                elif key is not None:
                    member = self.apply_mods(member, [textures[key]], 0)
                members.append(member)
            node = Union(members, origin=origin)
        # the triangles as written, for a mesh camera (tracer/mesh_camera.py): the node keeps them reordered
        node.declared_triangles = (vertices, vertices.astype(np.float32).astype(float) if exact is None else exact,
                                   faces, uv, normals if len(normals) else None, normal_faces)
        return self.apply_mods_at(node, mods)

    def _vertex_textures(self, corner_keys, textures):
        """The texture of a mesh's faces with a texture at each corner (their keys, in order)."""
        distinct = list(dict.fromkeys(key for three in corner_keys for key in three))
        index = {key: k for k, key in enumerate(distinct)}
        built = [self.convert(0, textures[key], lambda edit: edit.build(self.default_texture)) for key in distinct]
        return VertexTextures(built, [[index[key] for key in three] for three in corner_keys])

    # -- mesh2 { } ------------------------------------------------------------------
    def mesh2_list(self, c):
        """A list's count and entries: a MESH_LIST token's (count, array), else the values as written."""
        if isinstance(c[0], Token) and c[0].type == "MESH_LIST":
            return c[0].data
        items = [v for v in c if v is not None]
        if not isinstance(items[0], float):
            self.fail(0, "a mesh2 list needs the number of its entries first")
        return items[0], items[1:]

    # vertex_vectors { ... }, face_indices { ... } ...: a list's count and entries, named
    vertex_vectors, normal_vectors, uv_vectors, face_indices, normal_indices, uv_indices = (
        _section_rule(name) for name in ("vertex_vectors", "normal_vectors", "uv_vectors", "face_indices",
                                         "normal_indices", "uv_indices"))

    def texture_list(self, c):
        items = [v for v in c if v is not None]
        return _Section("texture_list", items[0], items[1:])

    def _vectors_of(self, k, section, size=3):
        """A list's entries as an array (n, size), checked against its count."""
        entries = section.entries
        if not isinstance(entries, np.ndarray):
            entries = np.array([self.convert(k, v, to_vector, size, f"a vector in {section.name}") for v in entries],
                               float).reshape(-1, size)
        if entries.shape[1] != size:
            self.fail(k, f"{section.name} takes vectors of {size} numbers")
        if len(entries) != section.count:
            self.fail(k, f"{section.name} has {int(section.count)} entries but {len(entries)} are given")
        return entries

    def mesh2(self, c):
        """mesh2 { vertex_vectors normal_vectors uv_vectors texture_list face_indices normal_indices
        uv_indices [inside_vector] modifiers }, read as POV-Ray reads it."""
        sections, mods, inside = {}, [], None
        for k, item in enumerate(c[1:], 1):
            if isinstance(item, _Section):
                if item.name in sections:
                    self.fail(k, f"{item.name} given twice in a mesh2")
                sections[item.name] = (k, item)
            elif isinstance(item, _Inside):
                inside = item.vector
            elif item is not None:
                mods.append((k, item))
        for needed in ("vertex_vectors", "face_indices"):
            if needed not in sections:
                self.fail(0, f"a mesh2 needs its {needed}")
        vertices = self._vectors_of(*sections["vertex_vectors"])
        normals = np.zeros((0, 3))
        if "normal_vectors" in sections:
            normals = self._vectors_of(*sections["normal_vectors"])
            zero = (np.abs(normals) < EPSILON).all(axis=1)
            if zero.any():
                normals[zero] = (1.0, 0.0, 0.0)
                _warn(c[0], "Normal vector in mesh2 cannot be zero - changing it to <1,0,0>.")
            normals = normals / np.linalg.norm(normals, axis=1)[:, None]
        textures = []
        if "texture_list" in sections:
            k, section = sections["texture_list"]
            textures = section.entries
            if len(textures) != section.count:
                self.fail(k, f"texture_list has {int(section.count)} textures but {len(textures)} are given")
        faces, keys = self._faces(*sections["face_indices"], len(vertices), len(textures))
        normal_faces = np.full(faces.shape, -1, np.int64)
        given = None
        if "normal_indices" in sections:
            k, section = sections["normal_indices"]
            given = self._indices(k, self._vectors_of(k, section), len(normals), "normal")
            if len(given) > len(faces):
                self.fail(k, "more normal indices than faces in mesh2")
        elif len(normals) == len(vertices):
            given = faces           # as many normals as vertices: the faces' indices serve for both
        elif len(normals):
            self.fail(sections["normal_vectors"][0], "missing normal_indices section in mesh2")
        if given is not None:
            stored = normals.astype(np.float32).astype(float)
            a, b, d = stored[given[:, 0]], stored[given[:, 1]], stored[given[:, 2]]
            differ = (((a - b) ** 2).sum(axis=1) > EPSILON) | (((a - d) ** 2).sum(axis=1) > EPSILON)
            normal_faces[:len(given)][differ] = given[differ]
        return self._mesh_node(c, vertices, faces, normals, normal_faces, keys, dict(enumerate(textures)), inside,
                               mods, uv=self._mesh2_uv(c, sections, vertices, faces))

    def _mesh2_uv(self, c, sections, vertices, faces):
        """Each face's uv coordinates (n, 3, 2), as POV-Ray assigns them: by uv_indices, else by the face
        indices when there are as many uv vectors as vertices, else all (0, 0)."""
        uv = self._vectors_of(*sections["uv_vectors"], size=2) if "uv_vectors" in sections else np.zeros((1, 2))
        if "uv_indices" in sections:
            k, section = sections["uv_indices"]
            given = self._indices(k, self._vectors_of(k, section), len(uv), "uv")
            if len(given) != len(faces):
                self.fail(k, "Number of uv indices must equal number of faces.")
            return uv[given]
        if len(uv) == len(vertices):
            return uv[faces]
        if len(uv) == 1:
            return np.zeros((len(faces), 3, 2))
        self.fail(sections["uv_vectors"][0], "Missing uv_indicies section in mesh2.")

    def _indices(self, k, rows, limit, what):
        """Index triples (n, 3) as integers (POV-Ray truncates), each below ``limit``."""
        rows = np.trunc(np.asarray(rows, float)).astype(np.int64).reshape(-1, 3)
        if len(rows) and (rows.min() < 0 or rows.max() >= limit):
            self.fail(k, f"mesh2 {what} index out of range")
        return rows

    def _faces(self, k, section, vertices, textures):
        """face_indices: the vertex triples, and each face's texture (None: the mesh's own)."""
        if isinstance(section.entries, np.ndarray):
            return self._indices(k, self._vectors_of(k, section), vertices, "face"), [None] * len(section.entries)
        faces, keys, j, items = [], [], 0, section.entries
        while j < len(items):
            if not isinstance(items[j], values.Vector):
                self.fail(k, "expected the vertex indices <a, b, c> of a face")
            faces.append(self.convert(k, items[j], to_vector, 3, "the vertex indices <a, b, c> of a face"))
            j += 1
            given = []
            while j < len(items) and isinstance(items[j], float):
                given.append(int(items[j]))
                j += 1
            if len(given) == 2:
                self.fail(k, "a mesh2 face takes one texture index or three (one per corner), not two")
            if len(given) > 3:
                self.fail(k, "expected the vertex indices <a, b, c> of a face")
            if any(not 0 <= g < textures for g in given):
                self.fail(k, "Texture index out of range in mesh2.")
            keys.append(tuple(given) if len(given) == 3 else (given[0] if given else None))
        if len(faces) != section.count:
            self.fail(k, f"face_indices has {int(section.count)} faces but {len(faces)} are given")
        return self._indices(k, faces, vertices, "face"), keys
