"""Whole ray trees in the compiled kernel, for scenes that need nothing else.

``integrator.trace`` takes each stage of a ray tree as numpy operations on
a batch: clear, and general, but each operation walks the batch again.
When a scene is only flat primitives (``tracer/flat.py``, isosurfaces
included), and light passes only through pigments the kernel colours
itself, ``trace_paths`` does all of it instead: nearest hits, every light's
shadow rays (filtered by transparent blockers), normal patterns, the
lighting, fog, and the mirrored and refracted rays level by level.

The kernel colours solid and checker pigments itself; the other patterns
stay numpy's: lighting is linear in the pigment, so for them the kernel
leaves a record of the texture point and the factor the pigment's colour is
multiplied by; rays escaping to a sky sphere leave their direction.  Both
are evaluated here in one batch and added to their pixels.
"""
from __future__ import annotations

import numpy as np

from . import alpha
from . import compiled
from . import dispersion
from . import quality
from .compiled.layout import (BUMPS, CHECKER, DENTS, FOG, FOG_FIELDS, SETTINGS, SOLID, WRINKLES, PathOutputs,
                              SceneTables, table_row)
from .patterns import Checker
from .pigments import pigment_colors, sky
from .solids import camera_solids
from .tolerances import MAX_DISTANCE
from .transform import IDENTITY

# Room for records at first, per ray (a tile needing more is traced again with room for all).
RECORDS_PER_RAY = 4


def supports(ps) -> bool:
    """Whether ``trace_paths`` renders the prepared scene ``ps`` exactly as ``integrator.trace`` does."""
    # light passes only through the pigments the kernel colours itself (it knows their filter and transmit)
    clear = all(_kernel_pigment(t.pigment) for t in ps.table.textures if t.pigment.may_be_transparent)
    perlin = int(ps.settings.noise_generator) & 3 == 3       # generator 3 (Perlin) noise is numpy's alone
    fogs = all(f.turbulence is None or not perlin for f in ps.fogs)
    # the kernel perturbs with plain bumps, dents and wrinkles (not dents of Perlin noise); the
    # other normal patterns are numpy's (tracer/normals.py)
    normals = all(ps.table.textures[tid].normal.compiled for tid in ps.normal_frames)
    normals = normals and all(_normal_generator(ps, ps.table.textures[tid].normal) != 3 for tid in ps.normal_frames
                              if ps.table.textures[tid].normal.kind == "dents")
    # a reflection exponent is not linear in what the mirrored ray sees; a metallic reflection
    # is tinted by the pigment, which the kernel knows only for its own pigments
    finishes = all(t.finish.reflection_exponent == 1.0 and (t.finish.reflection_metallic == 0 or _kernel_pigment(t.pigment))
                   for t in ps.table.textures)
    # backside illumination (a second diffuse value) lights the back of the surface: numpy's (tracer/backside.py)
    finishes = finishes and not ps.table.diffuse_back.any()
    # the kernel's records keep the point only: slope and aoi, which need the hit, are numpy's
    surfaceless = not any(t.pigment.needs_surface for t in ps.table.textures)
    # faked caustics need the blockers' normals, which the kernel's shadow rays do not find
    surfaceless = surfaceless and not ps.any_caustics
    # uv_mapping needs the shape hit and where on it (tracer/uv_coords.py), which the kernel does not keep
    surfaceless = surfaceless and ps.uv is None
    # layered textures and texture maps are composited by numpy (``integrator.shade_entries``), media
    # integrated there (``tracer/media.py``) and lights dimmed by the fog (media_attenuation)
    fog_on_lights = bool(ps.fogs) and any(light.media_attenuation for light in ps.lights)
    # interior_texture: which texture a hit shows depends on the side it is seen from (numpy's);
    # photons are shot and gathered by numpy (``tracer/photons``)
    # below +Q8 the kernel would still trace the mirrored and refracted rays, and its shading knows
    # no +Q0/+Q1 flat colours: numpy's shade_entries leaves them out (tracer/quality.py)
    lowered = quality.full_ambient(ps.settings) or (ps.any_reflection and not quality.reflects(ps.settings)) or (
        ps.any_transparency and not quality.refracts(ps.settings))
    # +UA: the kernel's rays carry no transmittance through surfaces (tracer/alpha.py)
    return (compiled.whole_paths() and not lowered and alpha.compiled_exact(ps) and not ps.composites and not ps.any_interior_texture and ps.flat is not None
            and not ps.general_root.items and clear and fogs and normals and finishes and surfaceless
            and not ps.any_media and not fog_on_lights and ps.settings.photons is None
            and not ps.rainbows                # rainbows are numpy's (tracer/rainbow.py)
            and not any(light.area_illumination for light in ps.lights)     # numpy's (tracer/area_illumination.py)
            # a parallel or cylinder area light's grid rays (lighting.parallel_grid_rays) are numpy's
            and not any(light.area is not None and light.parallel for light in ps.lights)
            and ps.radiosity is None           # radiosity is numpy's (tracer/radiosity)
            and ps.subsurface is None          # and so is subsurface light transport (tracer/subsurface)
            # dispersion splits refracted rays into bands of the spectrum: numpy's (tracer/dispersion.py)
            and dispersion.interior_dispersions(ps.table.interiors) is None
            # a finish's old refraction amount dims the refracted light: numpy's (interior_optics.passing_share)
            and all(interior.refraction == 1.0 for interior in ps.table.interiors)
            # a mesh camera's maximum ray distance limits the camera rays' search in numpy (integrator.trace)
            and (ps.scene.camera.mesh is None or ps.scene.camera.mesh.reach is None)
            and ps.light_mask is None          # light_group's lights per texture: numpy's (tracer/light_group.py)
            and ps.both_sides is None          # double_illuminate's lights from behind: numpy's
            # projected_through's test of each light ray against its object: numpy's (lighting.through_projector)
            and all(light.projected_through is None for light in ps.lights)
            # the kernel keeps one interior per ray: scenes where a ray may be in several, or the camera
            # in one, follow POV-Ray's list of interiors in numpy (tracer/interior_list.py)
            and (ps.interior_lists is None
                 or ps.interior_lists.single_medium_exact(ps.scene, ps.table, ps.scene.camera.location)))


def _normal_generator(ps, pattern) -> int:
    """The noise generator a normal pattern uses (its own, else the scene's)."""
    gen = ps.settings.noise_generator if pattern.noise_generator is None else pattern.noise_generator
    return int(gen) & 3


def _kernel_pigment(pigment) -> int:
    """The kind of pigment the kernel colours itself, or 0."""
    if pigment.is_constant:
        return SOLID
    return CHECKER if type(pigment) is Checker and not pigment.is_warped else 0


class PathTables:
    """The textures and lights of a prepared scene as the kernel's arrays."""

    def __init__(self, ps):
        tb, flat = ps.table, ps.flat
        pigments = [t.pigment for t in tb.textures]
        self.constant = np.array([_kernel_pigment(p) for p in pigments], dtype=np.int64)
        self.constant_color = np.array([np.asarray(p.color, np.float64)[:5] if k == SOLID else np.zeros(5)
                                        for p, k in zip(pigments, self.constant)]).reshape(-1, 5)
        self.checker_color = np.array([[p.color1, p.color2] if k == CHECKER else np.zeros((2, 5))
                                       for p, k in zip(pigments, self.constant)], dtype=np.float64).reshape(-1, 2, 5)
        # a checker's point: by the texture's inverse transform, then (when it has one) the pigment's
        self.pigment_frame = np.ascontiguousarray(np.array(
            [[t.transform.inverse[:3, :4], t.pigment.transform.inverse[:3, :4]] for t in tb.textures],
            dtype=np.float64).reshape(-1, 2, 3, 4))
        self.pigment_framed = np.array([int(p.transform is not IDENTITY) for p in pigments], dtype=np.int64)
        c = lambda a, dtype=np.float64: np.ascontiguousarray(a, dtype=dtype)
        self.base = c(np.broadcast_to(tb.ambient * ps.settings.ambient_light + tb.emission, (len(tb.textures), 3)))
        self.diffuse, self.brilliance, self.phong, self.phong_size, self.specular, self.roughness, self.metallic = (
            c(a) for a in (tb.diffuse, tb.brilliance, tb.phong, tb.phong_size, tb.specular, tb.roughness,
                           tb.metallic))
        self.reflection = c(np.broadcast_to(tb.reflection, (len(tb.textures), 3)))
        self.finish = c(tb.finish)
        self.texture_interior = c(tb.interior, np.int64)
        self.interiors = np.array([[i.ior, i.fade_distance, i.fade_power, *np.broadcast_to(i.fade_color, 3)]
                                   for i in tb.interiors], dtype=np.float64).reshape(-1, 6)
        self.row_texture = c(flat.texture, np.int64)
        self.row_frame = c(flat.frame)
        self.row_framed = c(~flat.plain_frame, np.int64)
        self.light_position, self.light_color = c(ps.light_positions), c(ps.light_colors)
        self.light_casts, self.light_spec = c(ps.light_casts_shadows, np.int64), ps.light_spec
        sky = ps.scene.sky_sphere is not None and bool(ps.scene.sky_sphere.pigments)
        self.settings = table_row(SETTINGS, MIN_HIT=ps.min_hit, SHADOW_TOLERANCE=ps.shadow_tolerance,
                                  MAX_DISTANCE=MAX_DISTANCE, ADC_BAILOUT=ps.settings.adc_bailout,
                                  MAX_TRACE_LEVEL=ps.settings.max_trace_level, SKY=float(sky),
                                  ANY_TRANSPARENCY=float(ps.any_transparency),
                                  NOISE_GENERATOR=int(ps.settings.noise_generator) & 3,
                                  IRID_WAVELENGTH=ps.settings.irid_wavelength,
                                  LEGACY_OPACITY=float(ps.settings.language_version < 3.7))
        self.background = c(ps.background)
        self.levels = int(ps.settings.max_trace_level) if ps.any_reflection or ps.any_transparency else 1
        camera = ps.scene.camera
        self.fogs = fog_table(ps.fogs)
        self.solid_texture = c(ps.solid if ps.fogs else np.ones(len(tb.textures)), np.int64)
        (self.normal_kind, self.normal_amount, self.normal_generator, self.normal_point, self.normal_linear,
         self.normal_inverse) = normal_tables(ps)
        self.camera = camera.row()

    def scene_tables(self, solid) -> SceneTables:
        """The tables ``trace_paths`` takes after the geometry (``layout.SCENE_TABLES``), with
        ``solid``, the count of solid objects each ray starts in."""
        return SceneTables(**{name: solid if name == "solid" else getattr(self, name) for name in SceneTables._fields})


def fog_table(fogs) -> np.ndarray:
    """Each fog as a row of the kernel's table (``layout.FOG``)."""
    rows = np.zeros((len(fogs), FOG_FIELDS))
    for k, f in enumerate(fogs):
        rows[k, FOG.DISTANCE] = f.distance
        rows[k, FOG.COLOR:FOG.COLOR + 5] = f.color
        rows[k, FOG.TYPE], rows[k, FOG.OFFSET], rows[k, FOG.ALT] = f.type, f.offset, f.alt
        rows[k, FOG.UP:FOG.UP + 3] = f.up
        if f.turbulence is not None:
            rows[k, FOG.TURBULENT] = 1.0
            rows[k, FOG.TURBULENCE:FOG.TURBULENCE + 3] = np.broadcast_to(f.turbulence, 3)
        rows[k, FOG.TURB_DEPTH], rows[k, FOG.OCTAVES] = f.turb_depth, f.octave_count
        rows[k, FOG.OMEGA], rows[k, FOG.LAMBDA] = f.omega, f.lam
    return rows


NORMAL_KINDS = {"bumps": BUMPS, "dents": DENTS, "wrinkles": WRINKLES}


def normal_tables(ps) -> tuple:
    """Per texture: (normal pattern kind (0: none), amount, noise generator, the texture point's
    transform into pattern space (3, 4), the linear part of pattern space -> world and its
    inverse (3, 3)), as ``shading_normals.perturbed_normals`` uses them."""
    count = len(ps.table.textures)
    kind, amount, generator = np.zeros(count, np.int64), np.zeros(count), np.zeros(count, np.int64)
    point, linear, inverse = np.zeros((count, 3, 4)), np.zeros((count, 3, 3)), np.zeros((count, 3, 3))
    for tid, frame in ps.normal_frames.items():
        texture = ps.table.textures[tid]
        pattern = texture.normal
        to_texture = pattern.transform.then(texture.transform)
        chain = to_texture.then(frame)
        kind[tid], amount[tid] = NORMAL_KINDS[pattern.kind], pattern.amount
        generator[tid] = _normal_generator(ps, pattern)
        point[tid] = to_texture.inverse[:3, :4]
        linear[tid], inverse[tid] = chain.matrix[:3, :3], chain.inverse[:3, :3]
    return kind, amount, generator, point, linear, inverse




def trace_paths(ps, o, d):
    """(colours (N, 3), whether each ray hit anything, what each keeps through the fog (grey))
    of rays with unit directions ``d``."""
    tables = ps.path_tables
    flat = ps.flat
    n = len(o)
    o, d = np.ascontiguousarray(o, dtype=np.float64), np.ascontiguousarray(d, dtype=np.float64)
    solid = camera_solids(ps, o, d) if ps.fogs else np.zeros(n, np.int64)
    color, found, transmit = np.empty((n, 3)), np.empty(n, np.int64), np.empty(n)
    counts = np.zeros(2, np.int64)
    capacity = max(1, int(n * min(tables.levels, RECORDS_PER_RAY)))
    while True:
        rec_ray, rec_texture = np.empty(capacity, np.int64), np.empty(capacity, np.int64)
        rec_point, rec_factor = np.empty((capacity, 3)), np.empty((capacity, 3))
        outputs = PathOutputs(color=color, found=found, transmit=transmit, rec_ray=rec_ray, rec_texture=rec_texture,
                              rec_point=rec_point, rec_factor=rec_factor, counts=counts)
        compiled.load().trace_paths(o, d, *flat.geometry, *tables.scene_tables(solid), *outputs)
        if counts[0] <= capacity:
            break
        capacity = int(counts[0])             # rare: more records than guessed; trace again
    ps.rays += int(counts[1])      # the isosurfaces' slopes gather in flat.iso_gradient (reported at the end)
    records = int(counts[0])
    if records:
        ray, tex = rec_ray[:records], rec_texture[:records]
        point, factor = rec_point[:records], rec_factor[:records]
        seen = np.empty((records, 3))
        sky_rows = tex < 0
        if sky_rows.any():
            seen[sky_rows] = sky(ps, point[sky_rows], np.ones(int(sky_rows.sum()), bool))
        surface = ~sky_rows
        if surface.any():
            seen[surface] = pigment_colors(ps, tex[surface], point[surface])[:, :3]
        seen *= factor
        for a in range(3):
            color[:, a] += np.bincount(ray, weights=seen[:, a], minlength=n)
    return color, found.astype(bool), transmit


def trace_rays(ps, o, d) -> np.ndarray:
    """Colour and transmittance (N, 4) seen along rays with unit directions ``d``."""
    out = np.empty((len(o), 4))
    out[:, :3], found, kept = trace_paths(ps, o, d)
    out[:, 3] = np.where(found, 0.0, ps.background_transmit) * kept
    return out


def trace_tile(ps, width: int, height: int, tile) -> np.ndarray:
    """Colour and transmittance (rows, columns, 4) of a tile of pixels, its rays made in the kernel."""
    rows, cols = tile
    n = len(rows) * len(cols)
    o, d, traced = np.empty((n, 3)), np.empty((n, 3)), np.empty(n, np.int64)
    compiled.load().camera_rays(ps.path_tables.camera, width, height, int(cols[0]), int(rows[0]), len(cols),
                                len(rows), o, d, traced)
    return untraced_black(trace_rays(ps, o, d), traced != 0).reshape(len(rows), len(cols), 4)


def untraced_black(colors, traced) -> np.ndarray:
    """``colors`` (N, 4) with the pixels POV-Ray makes no camera ray for black and transparent."""
    colors[~traced] = (0.0, 0.0, 0.0, 1.0)
    return colors
