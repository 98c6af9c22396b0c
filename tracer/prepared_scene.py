"""A scene made ready to trace, once per render.

Texture ids assigned and their parameters gathered into arrays
(``TextureTable``), the plain primitives flattened for the compiled kernels
(``tracer/flat.py``) and the rest kept as numpy nodes, the tolerances scaled
to the scene, the lights as arrays, which objects keep fog out, the frames
of the normal patterns, and the kernel's tables when it traces the scene's
ray trees whole (``tracer/paths.py``).
"""
from __future__ import annotations

import functools

from dataclasses import dataclass

import numpy as np

from . import compiled
from . import noise
from . import paths
from .compiled.layout import FINISH, table_row
from .csg import Union
from .interior_list import InteriorLists
from .flat import FlatPrimitives, split_flat
from .no_radiosity import radiosity_objects
from .node import Node
from .normals import NO_PATTERN, normal_frames
from .blob_textures import bake as bake_blob_textures
from .double_illuminate import give_own_textures, lit_both_sides
from .unshare import unshare_normal_placements
from .patterns import ripples
from .radiosity import importance
from .radiosity.gather import Radiosity
from .scene import Scene
from .layers import CompositeTable, tree_needs_surface, tree_uses_uv
from .light_group import has_light_groups, light_masks
from .lighting import light_specs
from .solids import solid_textures
from .textures import is_composite
from .tolerances import MIN_HIT_DISTANCE, SHADOW_TOLERANCE, scene_scale
from .transform import IDENTITY
from .uv_coords import UVCoordinates
from .uv_mapping import texture_uses_uv
from .visibility import any_hidden, shadow_casters, visible_to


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
    reflection: np.ndarray     # facing away: POV-Ray's reflection max
    finish: np.ndarray         # the rest of each finish, a row of ``layout.FINISH`` per texture
    interior: np.ndarray       # index into ``interiors``, -1 for none
    interiors: list

    @functools.cached_property
    def diffuse_back(self) -> np.ndarray:
        """Each finish's backside diffuse (POV-Ray's second diffuse value), 0 for most."""
        return np.array([t.finish.diffuse_back for t in self.textures], dtype=np.float64)

    @functools.cached_property
    def iors(self) -> np.ndarray:
        """Each interior's index of refraction, and the air's (1) last: indexed by interior, -1 the air."""
        return np.array([i.ior for i in self.interiors] + [1.0])

    @functools.cached_property
    def any_media(self) -> bool:
        """Whether some interior holds media that rays see (``tracer/media.py``)."""
        return any(i.has_media for i in self.interiors)

    @functools.cached_property
    def media_bits(self) -> np.ndarray:
        """Per interior (and -1, none, last): the bit standing for its media in a ray's set of
        media (0 for interiors without), so that crossing a surface toggles it."""
        bits = np.zeros(len(self.interiors) + 1, dtype=np.int64)
        with_media = [k for k, i in enumerate(self.interiors) if i.has_media]
        if len(with_media) > 62:
            raise ValueError("more than 62 interiors with media are not supported yet")
        for j, k in enumerate(with_media):
            bits[k] = 1 << j
        return bits

    def media_within(self, held) -> list:
        """The media of the interiors whose bits ``held`` has, in interior order."""
        bits = self.media_bits
        return [m for k, i in enumerate(self.interiors) if bits[k] & int(held) for m in i.media]

    @classmethod
    def build(cls, textures):
        f = [t.finish for t in textures]
        col = lambda name: np.array([getattr(x, name) for x in f], dtype=np.float64)
        interiors, index = [], []
        for t in textures:
            if t.interior is None:
                index.append(-1)
                continue
            if not any(t.interior is i for i in interiors):
                interiors.append(t.interior)
            index.append(next(k for k, i in enumerate(interiors) if i is t.interior))
        return cls(textures, col("ambient"), col("emission"), col("diffuse"), col("brilliance"),
                   col("phong"), col("phong_size"), col("specular"), col("roughness"),
                   col("metallic"), col("reflection"), finish_rows(f), np.array(index, dtype=np.int64),
                   interiors)


def finish_rows(finishes) -> np.ndarray:
    """Each finish's row of ``layout.FINISH`` (T, FINISH.WIDTH)."""
    rows = [table_row(FINISH, REFLECTION_MIN=f.reflection_low, FALLOFF=f.reflection_falloff, FRESNEL=float(f.fresnel),
                      EXPONENT=1.0 / f.reflection_exponent, METALLIC_REFLECTION=f.reflection_metallic,
                      CONSERVE_ENERGY=float(f.conserve_energy), CRAND=f.crand, IRID=f.irid,
                      IRID_THICKNESS=f.irid_thickness, IRID_TURBULENCE=f.irid_turbulence) for f in finishes]
    return np.array(rows, dtype=np.float64).reshape(-1, FINISH.WIDTH)


class PreparedScene:
    """A scene made ready to trace: texture ids assigned, the object tree bounded."""

    def __init__(self, scene: Scene):
        self.scene = scene
        unshare_normal_placements(scene.objects)     # a normal pattern's frame is per placement
        bake_blob_textures(scene.objects, scene.default_texture, scene.settings.adc_bailout)
        give_own_textures(scene.objects, scene.default_texture)       # double_illuminate's shapes
        if scene.settings.radiosity:
            importance.give_own_textures(scene.objects, scene.default_texture)     # radiosity importance's shapes
        textures = [scene.default_texture]
        self.composites = CompositeTable()
        seen = set()
        nodes = []

        inside = {}                 # texture id -> the id of the texture of its surface's inside

        def register(texture) -> int:
            if is_composite(texture):
                # layered textures and maps: a stand-in, and each plain layer its own id
                return self.composites.register(texture, textures)
            textures.append(texture)
            return len(textures) - 1

        # depth first, parents before children, in the scene's order: the ids depend on it (an
        # explicit stack: objects may nest as deep as Max_Nesting allows)
        stack = [(obj, -1) for obj in reversed(scene.objects)]
        while stack:
            node, inherited_inside = stack.pop()
            if id(node) in seen:
                continue
            seen.add(id(node))
            nodes.append(node)
            if node.texture is not None:
                node.texture_id = register(node.texture)
            if node.interior_texture is not None:
                # the inside shares the object's interior (POV-Ray's belongs to the object)
                inner = node.interior_texture.copy()
                inner.interior = getattr(node.texture, "interior", None)
                inherited_inside = register(inner)
            if node.texture_id >= 0 and inherited_inside >= 0:
                inside[node.texture_id] = inherited_inside
            stack.extend((child, inherited_inside) for child in reversed(list(node.children())))
        self.nodes = nodes
        self.table = TextureTable.build(textures)
        # interior_texture: per texture id, the texture seen where its surface faces away from the ray
        self.inside_texture = np.arange(len(textures))
        for outer, inner in inside.items():
            self.inside_texture[outer] = inner
        self.any_interior_texture = bool(inside)
        # radiosity importance per texture id (tracer/radiosity/importance.py); None: all of importance 1
        self.radiosity_importance = importance.importance_table(scene.objects, len(textures), self.composites, inside) if (
            scene.settings.radiosity) else None
        self.both_sides = lit_both_sides(nodes, len(textures), self.composites, self.inside_texture)
        self.root = Union(scene.objects)
        # plain primitives go to the compiled kernel (when built); the rest stay numpy nodes
        noise.settings.generator = int(scene.settings.noise_generator)
        ripples.settings.count = int(scene.settings.number_of_waves)
        self.flat, general = None, scene.objects
        kernels = compiled.load()
        if kernels is not None:
            # (uv mapping and vertex textures find the shape hit by its leaf: instances' hits keep it)
            leaves = any(texture_uses_uv(t) for t in textures) or any(
                tree[0] == "vertex" or tree_uses_uv(tree) for tree in self.composites.trees.values())
            rows, rest = split_flat(scene.objects, instancing=True, keep_leaves=leaves)
            if rows:
                self.flat, general = FlatPrimitives(rows, kernels), rest
        self.general_root = Union(general)
        # no_image and no_reflection (tracer/visibility.py): what image and reflected rays see
        self.hidden = any_hidden(scene.objects)
        if self.hidden:
            self.general_seen = {False: Union(visible_to(general, False)), True: Union(visible_to(general, True))}
        self.shadow_root = Union(shadow_casters(general))
        # no_radiosity (tracer/no_radiosity.py): what radiosity's sample rays see; None: everything
        self.radiosity_seen = radiosity_objects(scene.objects, kernels, self.hidden) if scene.settings.radiosity else None
        self.scale = scene_scale([o.bounds() for o in scene.objects])
        self.min_hit = MIN_HIT_DISTANCE * self.scale
        self.shadow_tolerance = SHADOW_TOLERANCE * self.scale
        self.lights = scene.lights
        # light_group (tracer/light_group.py): the groups' lights after the global ones, and which
        # lights shine on each texture id (None: every light on every texture)
        self.light_mask = None
        if has_light_groups(scene.objects):
            group_lights, self.light_mask = light_masks(scene.objects, len(scene.lights), len(textures))
            for layer, owner in self.composites.owners.items():     # a layered texture's layers: its lights
                self.light_mask[layer] = self.light_mask[owner]
            for outer, inner in inside.items():                     # an interior_texture: its object's
                self.light_mask[inner] = self.light_mask[outer]
            self.lights = list(scene.lights) + group_lights
        # plain point lights over opaque pigments: shaded all at once (``light_reaching._plain_lights_reaching``);
        # highlights from every light but the shadowless
        self.light_positions = np.array([li.location for li in self.lights], dtype=np.float64).reshape(-1, 3)
        self.light_colors = np.array([li.color for li in self.lights], dtype=np.float64).reshape(-1, 3)
        self.light_casts_shadows = np.array([not li.shadowless for li in self.lights], dtype=bool)
        self.light_highlights = self.light_casts_shadows.astype(np.int64)
        self.light_spec = light_specs(self.lights)      # each light as the kernels read it
        self.settings = scene.settings
        # radiosity's caches and the state of its tracing (``tracer/radiosity``); None without radiosity
        self.radiosity = Radiosity(scene.settings.radiosity, scene.camera.location) if scene.settings.radiosity else None
        self.fogs = [f for f in getattr(scene, "fogs", []) if abs(f.distance) > 1e-10]
        self.rainbows = [r for r in getattr(scene, "rainbows", []) if r.active]
        self.atmosphere = list(getattr(scene, "atmosphere", []))
        # media anywhere: interiors' or the atmosphere's
        self.any_media = self.table.any_media or bool(self.atmosphere)
        if self.fogs or self.any_media or self.rainbows:
            # fog, rainbows and media act only on rays outside every solid (not hollow) object
            self.solid, self.solid_objects, self.object_textures = solid_textures(scene.objects, len(textures), self.inside_texture)
        bg = np.asarray(scene.background, dtype=np.float64).ravel()
        # without an alpha channel, a background's transmit only darkens it
        self.background_transmit = bg[4] if bg.size >= 5 else 0.0
        self.background = bg[:3] * (1.0 - self.background_transmit)
        self.any_reflection = any(t.finish.reflects for t in textures)
        self.any_transparency = any(t.pigment.may_be_transparent for t in textures)
        # slope or aoi somewhere: shadow rays need their blockers' normals (``shadow_rays.blocker_normals``)
        # faked caustics (POV-Ray's interior { caustics }), by texture id: the shadows numpy filters
        self.caustics = np.array([0.0 if t.interior is None else t.interior.caustics for t in self.table.textures])
        self.any_caustics = bool(np.any(self.caustics != 0))
        self.surface_patterns = any(t.pigment.needs_surface for t in textures) or any(
            tree_needs_surface(tree) for tree in self.composites.trees.values())
        # uv_mapping: the texture ids whose pigment or normal asks for the hit's uv (composites by their
        # owner too), and where each shape is, to find it (``tracer/uv_coords.py``); None without
        uv_ids = {tid for tid, t in enumerate(textures) if texture_uses_uv(t)}
        uv_ids |= {owner for tid, owner in self.composites.owners.items() if tid in uv_ids}
        uv_ids |= {tid for tid, tree in self.composites.trees.items() if tree_uses_uv(tree)}
        self.uv_textures = np.zeros(len(textures), bool)
        self.uv_textures[sorted(uv_ids)] = True
        self.uv = UVCoordinates(scene.objects) if uv_ids else None
        # interpolated vertex textures: where each mesh is, to find the face hit (``tracer/vertex_textures.py``)
        vertex = any(tree[0] == "vertex" for tree in self.composites.trees.values())
        self.mesh_places = (self.uv or UVCoordinates(scene.objects)) if vertex else None
        self.plain_opaque_lights = not self.any_transparency and all(li.plain for li in self.lights) and not (
            (self.atmosphere or self.fogs) and any(li.media_attenuation for li in self.lights))
        # normal patterns: texture id -> transform from the frame of its points to world space
        self.normal_frames = {}
        if any(t.normal is not None for t in textures):
            frames = normal_frames(scene.objects)
            for node in nodes:
                if node.texture_id >= 0 and node.texture is not None and node.texture.normal is not None:
                    self.normal_frames[node.texture_id] = frames[id(node)]
                inner = self.inside_texture[max(node.texture_id, 0)]
                inside = node.interior_texture          # (a composite's stand-in has no normal of its own)
                if (node.texture_id >= 0 and inner != node.texture_id and inside is not None
                        and inside.normal is not None):
                    self.normal_frames[inner] = frames[id(node)]
            for tid, owner in self.composites.owners.items():
                # a layer of a composite: its point lives in the map's space, inside the owner's frame
                if textures[tid].normal is not None and owner in self.normal_frames:
                    self.normal_frames[tid] = self.composites.outer[tid].then(self.normal_frames[owner])
            for owner in self.composites.trees:
                self.normal_frames.pop(owner, None)     # the stand-in itself is never shaded
            if scene.default_texture.normal is not None and scene.default_texture.normal.kind != NO_PATTERN:
                self.normal_frames[0] = IDENTITY        # (a pattern-less default only gives later normals settings)
        self.rays = 0
        self.samples = 0            # antialiasing's extra samples (the render statistics)
        self.isosurfaces = [n for n in self.nodes if type(n).__name__ == "Isosurface"]
        for iso in self.isosurfaces:
            iso.gradient_found = 0.0
        # the photon map (``tracer/photons``, shot by ``photons.prepare`` before the render)
        self.photon_map = self.photon_shadows = None
        self.media_photon_map = None        # photons deposited in media (``photons.media_gathering``)
        # POV-Ray's lists of the interiors rays are in (``tracer/interior_list.py``): where light passes through
        self.interior_lists = InteriorLists(scene, self.table, self.inside_texture, self.composites.owners) \
            if self.any_transparency else None
        # scenes the kernel can trace whole (``tracer/paths.py``)
        self.path_tables = paths.PathTables(self) if paths.supports(self) else None

    def facing_textures(self, tex, normal, d) -> np.ndarray:
        """The texture ids hits show: a surface facing away from the ray (its raw ``normal`` along
        ``d``) shows its object's interior_texture, where it has one (POV-Ray's rule)."""
        if not self.any_interior_texture:
            return tex
        return np.where(np.einsum("ij,ij->i", normal, d) > 0, self.inside_texture[tex], tex)

    def report_slopes(self):
        """Hand the steepest slopes the kernel's isosurface searches met to the isosurfaces."""
        if self.flat is not None:
            self.flat.report_slopes()
