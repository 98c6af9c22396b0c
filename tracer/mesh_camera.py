"""POV-Ray 3.7's mesh camera: one ray per pixel from a face of a mesh, along the face's normal.

``mesh_camera { rays_per_pixel distribution_type mesh { } ... }`` numbers the
pixels row by row and gives pixel k the k-th triangle of its mesh (in the
order written): the ray starts at the triangle's centroid, moved along its
normal by the camera's ``location.z``, and goes along the normal (backwards
when ``direction.z`` is negative), the mesh's transform applied (its normal
as a normal).  Pixels beyond the last face make no ray (black, transparent).

The distributions: 0, each of ``rays_per_pixel`` rays from the next mesh,
averaged; 1, the meshes' faces counted as one list (POV-Ray's extra rays
per pixel look beyond the list, so only the first ray is made); 2, the
meshes side by side across the image (a pixel's face index counts the
image's x, not the column within its mesh, as POV-Ray counts it).  Like
POV-Ray, the pixel position is taken after its half-pixel shift and clamped
to the image, then truncated: the first two rows both use the faces of row 0.
Distribution 3 (texture baking) takes the first mesh alone: pixel (x, y)
is the uv point ((x - 1/2) / width, 1 - (y + 1/2) / height) (x, y shifted
and clamped, not truncated); the ray starts where the first face whose uv
triangle holds it maps it to, along its flat normal or, with ``smooth``, its
vertex normals blended there (by the tracer's mesh, as a hit on it would be).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .shapes.mesh import P1, P3, SinglePrecisionMesh, _planes
from .transform import IDENTITY, Transform

EPSILON = 1e-10


@dataclass
class CameraMesh:
    """One mesh of a mesh camera: its triangles as written (degenerate ones dropped, as POV-Ray drops
    them), in the mesh's space, and the mesh's transform."""
    corners: np.ndarray             # (n, 3, 3): the single-precision vertices POV-Ray keeps
    normals: np.ndarray             # (n, 3) unit, single precision (POV-Ray's face normals)
    transform: Transform = IDENTITY
    uv: np.ndarray | None = None    # (n, 3, 2): the corners' uv coordinates (distribution 3)
    surface: object = None          # smooth: the mesh as the tracer keeps it, whose vertex normals blend
    parts: np.ndarray | None = None  # smooth: each face's triangle in ``surface``

    @classmethod
    def from_triangles(cls, vertices, exact, faces, uv=None, transform: Transform = IDENTITY,
                       smooth=None) -> "CameraMesh":
        """From vertices (as kept, single precision), the points the faces' planes are computed from
        (``exact``, as read), face indices (n, 3), the faces' uv coordinates (n, 3, 2), and for
        ``smooth`` (normals (k, 3), normal indices (n, 3)) the vertex normals to blend."""
        vertices = np.asarray(vertices, np.float64).astype(np.float32).astype(np.float64)
        exact = np.asarray(exact, np.float64)
        faces = np.asarray(faces, np.int64).reshape(-1, 3)
        normal, _, _, _ = _planes(*(exact[faces[:, k]] for k in range(3)))
        kept = np.isfinite(normal).all(axis=1)
        uv = None if uv is None else np.asarray(uv, np.float64).reshape(-1, 3, 2)[kept]
        out = cls(vertices[faces[kept]], normal[kept].astype(np.float32).astype(np.float64), transform, uv)
        if smooth is not None:
            out.surface = SinglePrecisionMesh(vertices, faces, smooth[0], smooth[1], exact=exact)
            out.parts = _parts_of(out.surface, faces[kept])
        return out

    @property
    def count(self) -> int:
        return len(self.corners)

    @property
    def centroids(self) -> np.ndarray:
        return (self.corners[:, 0] + self.corners[:, 1] + self.corners[:, 2]) / 3

    def uv_faces(self, u, v):
        """(the first face, in the order written, whose uv triangle holds each (u, v), or -1; its
        barycentric weights (N, 3)), searched as POV-Ray does: among the faces whose uv bounds, in
        tenths, share the point's tenth in u and in v."""
        tenths = np.minimum(np.trunc(self.uv * 10).astype(np.int64), 9)         # (n, 3, 2)
        low, high = tenths.min(axis=1), tenths.max(axis=1)
        cell_u = np.minimum(np.trunc(u * 10), 9).astype(np.int64)
        cell_v = np.minimum(np.trunc(v * 10), 9).astype(np.int64)
        face, weights = np.full(len(u), -1), np.zeros((len(u), 3))
        (a_u, a_v), (b_u, b_v), (c_u, c_v) = (self.uv[:, k].T for k in range(3))
        scale = (b_u - a_u) * (c_v - a_v) - (c_u - a_u) * (b_v - a_v)
        for cu, cv in set(zip(cell_u.tolist(), cell_v.tolist())):
            pixels = np.flatnonzero((cell_u == cu) & (cell_v == cv))
            faces = np.flatnonzero((low[:, 0] <= cu) & (cu <= high[:, 0]) & (low[:, 1] <= cv) & (cv <= high[:, 1]))
            for start in range(0, len(faces), 1024):
                left = pixels[face[pixels] < 0]
                if not left.size:
                    break
                f = faces[start:start + 1024]
                pu, pv = u[left][:, None], v[left][:, None]
                with np.errstate(divide="ignore", invalid="ignore"):
                    w1 = ((b_u[f] - pu) * (c_v[f] - pv) - (c_u[f] - pu) * (b_v[f] - pv)) / scale[f]
                    w2 = ((c_u[f] - pu) * (a_v[f] - pv) - (a_u[f] - pu) * (c_v[f] - pv)) / scale[f]
                    w3 = ((a_u[f] - pu) * (b_v[f] - pv) - (b_u[f] - pu) * (a_v[f] - pv)) / scale[f]
                inside = ~((w1 < 0) | (w2 < 0) | (w3 < 0))
                hit = inside.any(axis=1)
                first = inside.argmax(axis=1)[hit]
                rows = left[hit]
                face[rows] = f[first]
                weights[rows] = np.stack([w1[hit, first], w2[hit, first], w3[hit, first]], axis=1)
        return face, weights


@dataclass
class MeshCamera:
    """``mesh_camera { rays_per_pixel distribution [max_distance] meshes }`` and the camera's two
    numbers it reads: ``offset`` (location.z, along the normal) and ``reverse`` (direction.z < 0).
    Its camera rays see no surface farther than ``max_distance`` (the sky instead), as POV-Ray's;
    the rays they spawn look as far as any."""
    rays_per_pixel: int
    distribution: int
    meshes: list
    offset: float = 0.0
    reverse: bool = False
    max_distance: float = 0.0       # the farthest a camera ray looks for a surface (0: no limit)

    @property
    def reach(self) -> float | None:
        """How far camera rays look for a surface: ``max_distance``, where POV-Ray takes it (from its
        EPSILON up), else None (as far as any ray)."""
        return self.max_distance if self.max_distance >= EPSILON else None

    def _faces(self, width: int, height: int, px, py, number: int):
        """(mesh number, face number, whether the pixel has a face) of ray ``number`` of pixel points."""
        x = np.trunc(np.clip(np.asarray(px, float) + 0.5, 0.0, width - 1.0)).astype(np.int64)
        y = np.trunc(np.clip(np.asarray(py, float) - 0.5, 0.0, height - 1.0)).astype(np.int64)
        counts = np.array([m.count for m in self.meshes])
        if self.distribution == 0:
            mesh = np.full(len(x), number)
            face = y * width + x
            return mesh, face, face < counts[number]
        if self.distribution == 1:
            face = y * width + x + number * counts.sum()
            ends = np.cumsum(counts)
            mesh = np.minimum(np.searchsorted(ends, face, side="right"), len(counts) - 1)
            starts = ends - counts
            return mesh, face - starts[mesh], face < ends[-1]
        mesh = np.trunc(x / (width / len(self.meshes))).astype(np.int64)
        face = y * (width // len(self.meshes)) + x
        return mesh, face, face < counts[mesh]

    def _baked(self, width: int, height: int, px, py):
        """(mesh 0s, faces, whether found, the points on them (N, 3)) of distribution 3."""
        x = np.clip(np.asarray(px, float) + 0.5, 0.0, width - 1.0)
        y = np.clip(np.asarray(py, float) - 0.5, 0.0, height - 1.0)
        mesh = self.meshes[0]
        face, weights = mesh.uv_faces((x - 0.5) / width, 1.0 - (y + 0.5) / height)
        found = face >= 0
        points = np.einsum("nk,nkj->nj", weights, mesh.corners[np.maximum(face, 0)])
        return np.zeros(len(face), np.int64), np.maximum(face, 0), found, points

    def rays(self, width: int, height: int, px, py, number: int):
        """Origins, unit directions (N, 3) and whether each is made (N,) of ray ``number`` of pixel points
        (px, py) (pixel units)."""
        if self.distribution == 3:
            mesh, face, made, points = self._baked(width, height, px, py)
        else:
            mesh, face, made = self._faces(width, height, px, py, number)
            points = None
        o, d = np.zeros((len(mesh), 3)), np.tile((0.0, 0.0, 1.0), (len(mesh), 1))
        for k, m in enumerate(self.meshes):
            rows = np.flatnonzero(made & (mesh == k))
            if not rows.size:
                continue
            normal = m.normals[face[rows]]
            if m.surface is not None and points is not None:      # smooth: the vertex normals blended there
                normal = m.surface.local_normal(points[rows], m.parts[face[rows]])
            origin = (m.centroids[face[rows]] if points is None else points[rows]) + self.offset * normal
            if self.reverse:
                normal = -normal
            o[rows] = m.transform.point(origin)
            d[rows] = m.transform.normal(normal)
        return o, d / np.linalg.norm(d, axis=1)[:, None], made


def _parts_of(surface, faces) -> np.ndarray:
    """Which triangle of ``surface`` (the tracer reorders them, and may swap two corners) each face is."""
    rows = {tuple(sorted(r)): k for k, r in enumerate(surface._table[:, P1:P3 + 1].astype(np.int64).tolist())}
    return np.array([rows[tuple(sorted(f))] for f in faces.tolist()], np.int64)
