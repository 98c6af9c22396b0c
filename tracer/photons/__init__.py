"""Photon mapping for caustics, as POV-Ray 3.7 does it: photons shot from the lights (point, spot,
parallel, cylinder and area lights, through projected_through objects: ``emission.py``) at the
target objects (``shooting.py``), stored in a kd-tree (``photon_map.py``; POV-Ray's own tree for
its radius estimate, ``kd_order.py``, ``kd_search.py``) and gathered where surfaces are shaded
(``gathering.py``); photons dimmed by media on their way (``through_media.py``) or deposited
in them (``media_deposit.py``, gathered at the media's samples: ``media_gathering.py``); objects and
lights say what reflects, refracts and collects them (``targets.py``, ``settings.py``).  Traced by
the numpy path alone (``tracer/paths.py``)."""
from __future__ import annotations

import numpy as np

from .kd_order import kd_order
from .media_gathering import MediaPhotons
from .photon_file import read_photons, write_photons
from .photon_map import PhotonMap, angle_bytes, rgbe_bytes
from .random import CRandom
from .settings import NO_FLAGS, PhotonSettings
from .shooting import Stored, shoot
from .targets import find_targets


def prepare(ps) -> None:
    """Shoot the scene's photons (when global_settings has photons): sets ``ps.photon_map`` (None
    without stored photons), the textures that collect them and, per light, the textures whose
    shadows the photons replace."""
    count = len(ps.table.textures)
    ps.photon_map = ps.media_photon_map = None
    ps.photon_collect = np.ones(count, bool)
    ps.photon_shadows = None
    settings: PhotonSettings | None = ps.settings.photons
    if settings is None:
        return
    targets, flags = find_targets(ps)
    ps.photon_collect = flags.collect
    rand = CRandom(1)           # the C library's rand(): the surface map's radius estimate, then the media's
    if settings.load_file is not None:
        # POV-Ray's load_file: the photons read (surface, then media), none shot
        surface, media = read_photons(settings.load_file)
        if len(surface[0]):
            ps.photon_map = PhotonMap(Stored(surface[0], None, None), settings, packed=surface[1:], rand=rand)
        if len(media[0]):
            ps.media_photon_map = MediaPhotons(PhotonMap(Stored(media[0], None, None), settings, packed=media[1:],
                                                         media=True, rand=rand))
        if ps.photon_map is None:
            return
    else:
        max_level = settings.max_trace_level if settings.max_trace_level > 0 else ps.settings.max_trace_level
        bailout = settings.adc_bailout if settings.adc_bailout >= 0 else ps.settings.adc_bailout
        spacing = settings.spacing
        if settings.count > 0:
            spacing = estimated_spacing(ps, targets, settings)
        stored, in_media = shoot(ps, settings, targets, flags, max_level, bailout, spacing)
        saving = settings.save_file is not None and len(stored.point) + len(in_media.point) > 0
        info = media_info = None
        if len(stored.point):
            # POV-Ray's kd-tree order: its gathers walk that tree, its radius estimate picks photons by
            # their place there
            stored, info = _kd_ordered(stored)
            ps.photon_map = PhotonMap(stored, settings, rand=rand, info=info)
        if len(in_media.point):
            if settings.media_radius <= 0 or saving:
                # (the media's radius estimate picks photons by their place in the tree)
                in_media, media_info = _kd_ordered(in_media)
            ps.media_photon_map = MediaPhotons(PhotonMap(in_media, settings, media=True, rand=rand, info=media_info))
        if saving:
            # POV-Ray saves both maps, each in its kd-tree's order
            write_photons(settings.save_file, _packed(stored, info), _packed(in_media, media_info))
        if ps.photon_map is None:
            return
    # POV-Ray: a shadow ray meeting a target that refracts the light's photons is stopped (the
    # photons bring that light instead)
    shadows = []
    for light in ps.lights:
        lf = getattr(light, "photons", None) or NO_FLAGS
        on = (flags.refraction == 1) | (lf.refraction is True)
        shadows.append(flags.is_target & (flags.refraction != 0) & (lf.refraction is not False) & on)
    ps.photon_shadows = np.array(shadows).reshape(len(ps.lights), count)


def _packed(stored: Stored, info):
    """The photons as a photon map file holds them (``photon_file.write_photons``)."""
    return stored.point, rgbe_bytes(stored.color), angle_bytes(stored.toward), 0 if info is None else info


def _kd_ordered(stored: Stored):
    """(the photons in POV-Ray's kd-tree order, each place's split axis)."""
    order, info = kd_order(stored.point)
    return Stored(stored.point[order], stored.color[order], stored.toward[order]), info


def estimated_spacing(ps, targets, settings) -> float:
    """The spacing for about ``count`` photons (POV-Ray's PhotonEstimationTask)."""
    estimate = 0.0
    for light in ps.lights[:len(ps.scene.lights)]:         # as shooting: the global lights at their targets
        lf = getattr(light, "photons", None) or NO_FLAGS
        for t in targets:
            refracts, reflects = t.flags.refracts(lf), t.flags.reflects(lf)
            if not (refracts or reflects) or not t.global_lights:
                continue
            x = (t.radius / (t.density * settings.spacing)) ** 2 * np.pi
            if refracts and reflects:
                x *= 1.5
            if t.flags.collect and refracts:
                x *= 3 if reflects else 2
            estimate += x * 0.5
    if estimate <= 0:
        return settings.spacing
    return settings.spacing * float(np.sqrt(estimate / settings.count))
