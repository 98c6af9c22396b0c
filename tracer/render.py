"""The wavefront renderer: every stage runs on a whole batch of rays.

    primary rays -> closest hit -> shading (ambient, lights with shadow rays)
                 -> reflected rays (recursively, on the rays that still matter)

Misses are inf; each stage works on the compacted subset of rays it concerns.
"""
from __future__ import annotations

import os
import time
from dataclasses import dataclass

import numpy as np

from . import lighting as L
from .csg import Union
from .node import Node
from .scene import Scene

# Hits closer than this to a ray's origin are the surface the ray left.
MIN_HIT_DISTANCE = 1e-4
# Shadow rays ignore occluders this close to either end.
SHADOW_TOLERANCE = 1e-3
# POV-Ray does not see beyond this distance.
MAX_DISTANCE = 1e7


@dataclass
class TextureTable:
    """Texture parameters as arrays indexed by texture id, for gathering per hit."""
    textures: list
    ambient: np.ndarray
    emission: np.ndarray
    diffuse: np.ndarray
    brilliance: np.ndarray
    phong: np.ndarray
    phong_size: np.ndarray
    specular: np.ndarray
    roughness: np.ndarray
    metallic: np.ndarray
    reflection: np.ndarray

    @classmethod
    def build(cls, textures):
        f = [t.finish for t in textures]
        col = lambda name: np.array([getattr(x, name) for x in f], dtype=np.float64)
        return cls(textures, col("ambient"), col("emission"), col("diffuse"), col("brilliance"),
                   col("phong"), col("phong_size"), col("specular"), col("roughness"),
                   col("metallic"), col("reflection"))


class PreparedScene:
    """A scene made ready to trace: texture ids assigned, the object tree bounded."""

    def __init__(self, scene: Scene):
        self.scene = scene
        textures = [scene.default_texture]
        seen = set()

        def visit(node: Node):
            if id(node) in seen:
                return
            seen.add(id(node))
            if node.texture is not None:
                node.texture_id = len(textures)
                textures.append(node.texture)
            for child in node.children():
                visit(child)

        for obj in scene.objects:
            visit(obj)
        self.table = TextureTable.build(textures)
        self.root = Union(scene.objects)
        self.shadow_root = Union([o for o in scene.objects if not o.no_shadow])
        self.lights = scene.lights
        self.settings = scene.settings
        self.background = np.asarray(scene.background, dtype=np.float64)[:3]
        self.any_reflection = bool(np.any(self.table.reflection > 0))
        self.rays = 0


def trace(ps: PreparedScene, o, d, level: int, weight) -> np.ndarray:
    """Colours (N, 3) seen along rays with unit directions ``d``."""
    n = len(o)
    ps.rays += n
    color = np.broadcast_to(ps.background, (n, 3)).copy()
    hit = ps.root.hit(o, d, MIN_HIT_DISTANCE, MAX_DISTANCE)
    rows = np.nonzero(hit.found)[0]
    if len(rows) == 0:
        return color
    o, d = o[rows], d[rows]
    t = hit.t[rows]
    p = o + t[:, None] * d
    normal = L.face_forward(L.normalize(hit.normal[rows]), d)
    tex = np.where(hit.texture[rows] < 0, 0, hit.texture[rows])
    ppoint = np.where((hit.texture[rows] < 0)[:, None], p, hit.ppoint[rows])
    pigment = pigment_colors(ps, tex, ppoint)
    color[rows] = shade(ps, p, normal, d, tex, pigment)
    if ps.any_reflection and level < ps.settings.max_trace_level:
        refl = ps.table.reflection[tex]
        w = weight[rows] * refl.max(axis=1)
        go = w > ps.settings.adc_bailout
        if go.any():
            g = np.nonzero(go)[0]
            dd = d[g]
            r = dd - 2.0 * L.dot(dd, normal[g])[:, None] * normal[g]
            seen = trace(ps, p[g], L.normalize(r), level + 1, w[g])
            color[rows[g]] += refl[g] * seen
    return color


def pigment_colors(ps: PreparedScene, tex, ppoint) -> np.ndarray:
    """Pigment colour (N, 3) of each hit, evaluated per texture in texture space."""
    out = np.empty((len(tex), 3))
    for tid in np.unique(tex):
        sel = tex == tid
        texture = ps.table.textures[tid]
        q = ppoint[sel]
        if texture.pigment.is_constant:
            out[sel] = texture.pigment.color[:3]
            continue
        q = texture.transform.inverse_point(q)
        out[sel] = texture.pigment.colors(q)[:, :3]
    return out


def shade(ps: PreparedScene, p, n, d, tex, pigment) -> np.ndarray:
    tb = ps.table
    color = pigment * tb.ambient[tex] * ps.settings.ambient_light + tb.emission[tex]
    view = -d
    reflected = d - 2.0 * L.dot(d, n)[:, None] * n
    diffuse, brilliance = tb.diffuse[tex], tb.brilliance[tex]
    phong, phong_size = tb.phong[tex], tb.phong_size[tex]
    specular, roughness = tb.specular[tex], tb.roughness[tex]
    tint = L.highlight_tint(pigment, tb.metallic[tex])
    for light in ps.lights:
        to_light = light.location - p
        dist = np.sqrt(L.dot(to_light, to_light))
        l = to_light / np.where(dist > 0, dist, 1.0)[:, None]
        lit = L.dot(n, l) > 0
        if not light.shadowless and lit.any():
            rows = np.nonzero(lit)[0]
            ps.rays += len(rows)
            block = ps.shadow_root.hit(p[rows], l[rows], SHADOW_TOLERANCE, dist[rows] - SHADOW_TOLERANCE)
            lit[rows[block.found]] = False
        if not lit.any():
            continue
        r = np.nonzero(lit)[0]
        nl, ll = n[r], l[r]
        k_diffuse = L.diffuse_term(nl, ll, diffuse[r], brilliance[r])
        k_high = (L.phong_term(reflected[r], ll, phong[r], phong_size[r])
                  + L.specular_term(nl, ll, view[r], specular[r], roughness[r]))
        color[r] += light.color * (pigment[r] * k_diffuse[:, None] + tint[r] * k_high[:, None])
    return color


def render_image(scene: Scene, width: int, height: int, *, progress=None, rows_per_batch=None):
    """Render ``scene``; returns (linear image (H, W, 3), stats)."""
    start = time.perf_counter()
    ps = PreparedScene(scene)
    image = np.zeros((height, width, 3))
    if rows_per_batch is None:
        rows_per_batch = max(1, 32768 // max(width, 1))
    for y0 in range(0, height, rows_per_batch):
        rows = np.arange(y0, min(height, y0 + rows_per_batch))
        o, d = scene.camera.primary_rays(width, height, rows)
        d = L.normalize(d)
        c = trace(ps, o, d, 1, np.ones(len(o)))
        image[rows[0]:rows[-1] + 1] = c.reshape(len(rows), width, 3)
        if progress is not None:
            progress((rows[-1] + 1) / height)
    stats = {"rays": ps.rays, "seconds": time.perf_counter() - start, "width": width, "height": height}
    return image, stats
