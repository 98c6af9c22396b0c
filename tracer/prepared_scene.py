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
import operator

from dataclasses import dataclass

import numpy as np

from . import compiled
from . import noise
from . import paths
from .compiled.layout import FINISH
from .csg import Union
from .interior_list import InteriorLists
from .inverted_leaves import facing_away, hit_keys, turned_leaves, unshare_turned
from .flat import FlatPrimitives, split_flat
from .no_radiosity import radiosity_objects
from .node import Node, bounds_of
from .normals import NO_PATTERN, normal_frames
from .blob_textures import bake as bake_blob_textures
from .cutaway_textures import bake as bake_cutaway_textures
from .double_illuminate import give_own_textures, lit_both_sides
from .unshare import unshare_normal_placements
from .patterns import ripples
from .radiosity import importance
from .radiosity.gather import Radiosity
from .refusals import Unsupported
from .scene import Scene
from .subsurface.table import subsurface_table
from .layers import CompositeTable, tree_needs_surface, tree_uses_uv
from .light_group import light_masks
from .lights import light_specs
from .memory import fewer_collections
from .solids import solid_textures
from .textures import is_composite
from .tolerances import MIN_HIT_DISTANCE, SHADOW_TOLERANCE, scene_scale
from .transform import IDENTITY
from .uv_coords import UVCoordinates
from .uv_mapping import texture_uses_uv
from .scene_census import Census
from .texture_keys import SharedIds
from .visibility import shadow_casters, visible_to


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
        # the finishes' numbers read a finish at a time, then taken apart into columns
        scalars = np.array([_finish_scalars(x) for x in f], dtype=np.float64).reshape(len(f), len(_SCALARS))
        colours = np.array([_finish_colours(x) for x in f], dtype=np.float64).reshape(len(f), len(_COLOURS), 3)
        col = {name: np.ascontiguousarray(scalars[:, k]) for k, name in enumerate(_SCALARS)}
        col.update((name, np.ascontiguousarray(colours[:, k])) for k, name in enumerate(_COLOURS))
        interiors, index, at = [], [], {}       # at: id(interior) -> its index in interiors
        for t in textures:
            if t.interior is None:
                index.append(-1)
                continue
            if id(t.interior) not in at:
                at[id(t.interior)] = len(interiors)
                interiors.append(t.interior)
            index.append(at[id(t.interior)])
        return cls(textures, col["ambient"], col["emission"], col["diffuse"], col["brilliance"],
                   col["phong"], col["phong_size"], col["specular"], col["roughness"],
                   col["metallic"], col["reflection"], finish_rows(f), np.array(index, dtype=np.int64),
                   interiors)


# the finish's numbers in TextureTable's columns: plain numbers, and colours (3 each)
_SCALARS = ("diffuse", "brilliance", "phong", "phong_size", "specular", "roughness", "metallic")
_COLOURS = ("ambient", "emission", "reflection")
_finish_scalars = operator.attrgetter(*_SCALARS)
_finish_colours = operator.attrgetter(*_COLOURS)


def finish_rows(finishes) -> np.ndarray:
    """Each finish's row of ``layout.FINISH`` (T, FINISH.WIDTH), filled a column at a time."""
    columns = dict(REFLECTION_MIN=[f.reflection_low for f in finishes],
                   FALLOFF=[f.reflection_falloff for f in finishes],
                   FRESNEL=[float(f.fresnel) for f in finishes],
                   EXPONENT=[1.0 / f.reflection_exponent for f in finishes],
                   METALLIC_REFLECTION=[f.reflection_metallic for f in finishes],
                   CONSERVE_ENERGY=[float(f.conserve_energy) for f in finishes], CRAND=[f.crand for f in finishes],
                   IRID=[f.irid for f in finishes], IRID_THICKNESS=[f.irid_thickness for f in finishes],
                   IRID_TURBULENCE=[f.irid_turbulence for f in finishes])
    return table_rows(FINISH, len(finishes), **columns)


def table_rows(fields, count: int, **columns) -> np.ndarray:
    """``count`` rows of a ``layout`` table (count, WIDTH), each field given as a column of values
    by name (a vector field as rows of its width): what ``layout.table_row`` makes one at a time."""
    names = fields._fields[:-1]
    if set(columns) != set(names):
        raise ValueError(f"{type(fields).__name__}: fields {sorted(set(names) ^ set(columns))} missing or unknown")
    rows = np.zeros((count, fields.WIDTH))
    if count:
        for k, name in enumerate(names):
            start, end = fields[k], fields[k + 1]
            rows[:, start:end] = np.asarray(columns[name], dtype=np.float64).reshape(count, -1)
    return rows


class PreparedScene:
    """A scene made ready to trace: texture ids assigned, the object tree bounded."""

    def __init__(self, scene: Scene):
        with fewer_collections():          # (the collector would sweep the whole scene again and again)
            self._prepare_all(scene)

    def _prepare_all(self, scene: Scene):
        self.scene = scene
        census = Census.of(scene.objects)       # which of the walks below have anything to do
        if census.cutaway_textures:
            bake_cutaway_textures(scene.objects, scene.default_texture)     # before any texture is resolved
        if census.interior_textures:
            unshare_turned(scene.objects)       # a shape placed subtracted and plain: two shapes
        if census.normal_patterns:
            unshare_normal_placements(scene.objects)     # a normal pattern's frame is per placement
        if census.textured_blobs:
            bake_blob_textures(scene.objects, scene.default_texture, scene.settings.adc_bailout)
        if census.double_illuminate:
            give_own_textures(scene.objects, scene.default_texture)       # double_illuminate's shapes
        if scene.settings.radiosity:
            importance.give_own_textures(scene.objects, scene.default_texture)     # radiosity importance's shapes
        # textures equal in value share an id (``tracer/texture_keys.py``), except where a per-id table
        # also says which object wears the id: light groups' lights, photons' flags, the solid
        # objects fog and media stay out of, radiosity's importance of each id's object, and the
        # interior lists of transparent scenes (tried shared first, and registered again unshared
        # when the scene turns out to have them)
        share = not (census.light_groups or scene.settings.photons is not None or scene.settings.radiosity
                     or scene.settings.subsurface is not None        # (which object a subsurface ray finds)
                     or getattr(scene, "fogs", None)
                     or getattr(scene, "atmosphere", None) or getattr(scene, "rainbows", None))
        textures, nodes, inside, merged = self._register_textures(scene, share)
        self.table = TextureTable.build(textures)
        # (textures given one id are opaque: the answer is the same for the textures unshared)
        self.any_transparency = any(t.pigment.may_be_transparent for t in textures)
        if merged and (self.table.any_media or self.any_transparency):
            textures, nodes, inside, _ = self._register_textures(scene, False)
            self.table = TextureTable.build(textures)
        # a layer of a layered texture or map is in its object's interior (the stand-in's): what its
        # Fresnel reflection and subsurface light read, as POV-Ray reads the object's
        for layer, owner in self.composites.owners.items():
            if self.table.interior[layer] < 0:
                self.table.interior[layer] = self.table.interior[owner]
        self._prepare(scene, census, textures, nodes, inside)

    def _register_textures(self, scene, share: bool):
        """Give every node's texture an id, depth first in the scene's order; with ``share``, textures
        of equal value one id (``texture_keys.SharedIds``).  Returns (the textures by id, the nodes,
        texture id -> the id of its surface's inside, whether some textures were given one id)."""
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

        shared = SharedIds(register)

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
                # (an interior_texture's and double_illuminate's ids are their object's alone)
                alone = (not share or inherited_inside >= 0 or node.interior_texture is not None
                         or getattr(node, "lit_both_sides", False))
                node.texture_id = register(node.texture) if alone else shared.id_of(node.texture)
            if node.interior_texture is not None:
                # the inside shares the object's interior (POV-Ray's belongs to the object)
                inner = node.interior_texture.copy()
                inner.interior = getattr(node.texture, "interior", None)
                inherited_inside = register(inner)
            if node.texture_id >= 0 and inherited_inside >= 0:
                inside[node.texture_id] = inherited_inside
            stack.extend((child, inherited_inside) for child in reversed(list(node.children())))
        return textures, nodes, inside, shared.merged

    def _prepare(self, scene, census, textures, nodes, inside):
        """The rest of the preparation, once the textures have their ids."""
        self.nodes = nodes
        # interior_texture: per texture id, the texture seen where its surface faces away from the ray
        self.inside_texture = np.arange(len(textures))
        for outer, inner in inside.items():
            self.inside_texture[outer] = inner
        self.any_interior_texture = bool(inside)
        # the shapes whose normal POV-Ray turns over (inverted), which decides their insides
        self.turned_leaves = np.zeros(0, np.int64)
        if inside:
            self.turned_leaves, both = turned_leaves(scene.objects, len(textures))
            if any(key % (len(textures) + 1) in inside for key in both):
                raise Unsupported("interior_texture on a declared shape with a texture of its own, placed both "
                                  "subtracted (or inverse) and not, is not supported yet")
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
        uses_uv = [texture_uses_uv(t) for t in textures]
        if kernels is not None:
            # (uv mapping and vertex textures find the shape hit by its leaf: instances' hits keep it)
            leaves = any(uses_uv) or any(
                tree[0] == "vertex" or tree_uses_uv(tree) for tree in self.composites.trees.values())
            # (a CSG seen into through its textures shows a plain union's inner crossings: tracer/flat.py)
            see_through = frozenset(i for i, t in enumerate(textures) if t.pigment.may_be_transparent)
            rows, rest = split_flat(scene.objects, instancing=True, keep_leaves=leaves, see_through=see_through)
            if rows:
                self.flat, general = FlatPrimitives(rows, kernels), rest
        self.general_root = Union(general)
        # no_image and no_reflection (tracer/visibility.py): what image and reflected rays see
        self.hidden = census.hidden
        if self.hidden:
            self.general_seen = {False: Union(visible_to(general, False)), True: Union(visible_to(general, True))}
        self.shadow_root = Union(shadow_casters(general))
        # no_radiosity (tracer/no_radiosity.py): what radiosity's sample rays see; None: everything
        self.radiosity_seen = radiosity_objects(scene.objects, kernels, self.hidden) if scene.settings.radiosity else None
        self.scale = scene_scale(bounds_of(scene.objects))
        self.min_hit = MIN_HIT_DISTANCE * self.scale
        self.shadow_tolerance = SHADOW_TOLERANCE * self.scale
        self.lights = scene.lights
        # light_group (tracer/light_group.py): the groups' lights after the global ones, and which
        # lights shine on each texture id (None: every light on every texture)
        self.light_mask = None
        if census.light_groups:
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
        low = self.table.finish[:, FINISH.REFLECTION_MIN:FINISH.REFLECTION_MIN + 3]      # (``Finish.reflects``)
        self.any_reflection = bool(np.any(self.table.reflection > 0) or np.any(low > 0))
        # slope or aoi somewhere: shadow rays need their blockers' normals (``shadow_rays.blocker_normals``)
        # faked caustics (POV-Ray's interior { caustics }), by texture id: the shadows numpy filters
        self.caustics = np.array([0.0 if t.interior is None else t.interior.caustics for t in self.table.textures])
        self.any_caustics = bool(np.any(self.caustics != 0))
        self.surface_patterns = any(t.pigment.needs_surface for t in textures) or any(
            tree_needs_surface(tree) for tree in self.composites.trees.values())
        # uv_mapping: the texture ids whose pigment or normal asks for the hit's uv (composites by their
        # owner too), and where each shape is, to find it (``tracer/uv_coords.py``); None without
        uv_ids = {tid for tid, uses in enumerate(uses_uv) if uses}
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
                    self.normal_frames[tid] = self.composites.outer[tid] if tid in self.composites.world else (
                        self.composites.outer[tid].then(self.normal_frames[owner]))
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
        # subsurface light transport (``tracer/subsurface``); None without
        self.subsurface = subsurface_table(self, scene.settings)
        # scenes the kernel can trace whole (``tracer/paths.py``)
        self.path_tables = paths.PathTables(self) if paths.supports(self) else None

    def facing_textures(self, tex, normal, d, leaf) -> np.ndarray:
        """The texture ids hits show: a surface facing away from the ray (its raw ``normal`` along
        ``d``, turned over where the shape ``leaf`` is inverted) shows its object's interior_texture,
        where it has one (POV-Ray's rule)."""
        if not self.any_interior_texture:
            return tex
        keys = hit_keys(leaf, tex, len(self.inside_texture))
        return np.where(facing_away(normal, d, keys, self.turned_leaves), self.inside_texture[tex], tex)

    def report_slopes(self):
        """Hand the steepest slopes the kernel's isosurface searches met to the isosurfaces."""
        if self.flat is not None:
            self.flat.report_slopes()
