"""Photons deposited in media along their paths (``global_settings { photons { media STEPS,
FACTOR } }``), as POV-Ray 3.7's PhotonMediaFunction deposits them.

Where a photon that has left its target (trace level above 1, not straight through a
pass-through object) reaches a surface after crossing hollow media, its path is cut into the
media's sampling intervals and each interval gets ``ds / (spread * depth * FACTOR)`` photons
(``depth`` the distance the photon had travelled before this stretch), at most STEPS, the
spacing widened to fit where there would be more.  The j-th of n lies at ``(j + 0.5 + jitter *
(r - 0.5)) / n`` of its interval (``r`` from the media's own random sequence, drawn photon by
photon in shooting order), with the photon's colour on arrival times spacing * spread * its
distance from the light, and, as every stored photon, times spread^2 and that distance squared
(and a light's fading).  Only media that scatter, and that do not all say ``collect off``, get
photons; the photon itself goes on dimmed by the media's extinction (no emission is added on
this way, as in POV-Ray).  The media must be of constant density, so that the dimming does not
depend on where the random draws put the samples (and the draws can be laid out after the
photons are traced, breadth first): povc refuses others.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import lighting as L
from .. import media as M
from ..shadow_rays import sees_volume
from .leg_paths import path_order
from .random import ShootingRandom
from .through_media import through_media

EPSILON = 1e-10


@dataclass
class _Intervals:
    """Depositing intervals recorded while photons are traced (in batch order)."""
    photon: list = field(default_factory=list)     # the photon each belongs to (shooting order)
    order: list = field(default_factory=list)      # its leg's place in the photon's tree (``path_order``)
    count: list = field(default_factory=list)      # how many photons it gets
    start: list = field(default_factory=list)      # (3,) where its ray began
    d: list = field(default_factory=list)          # (3,) the ray's direction
    s0: list = field(default_factory=list)         # its start along the ray
    ds: list = field(default_factory=list)         # its length
    spacing: list = field(default_factory=list)    # the spacing factor its photons are weighted by
    before: list = field(default_factory=list)     # the distance travelled before the ray
    color: list = field(default_factory=list)      # (3,) the photon's colour reaching the surface
    ring: list = field(default_factory=list)       # the ring the photon left on (for autostop)
    kept: list = field(default_factory=list)       # whether its photons are stored (they draw anyway)


class MediaDeposit:
    """The media photons of one light shot at one target: ``through`` is what the photon legs
    meet in media (deposits recorded), ``stored`` lays the deposits out once all are traced."""

    def __init__(self, ps, settings, light, spread):
        self.ps, self.settings, self.light, self.spread = ps, settings, light, spread
        self.on = settings.media_steps > 0 and ps.table.any_media and sees_volume(ps)
        self.lights = [ps.lights[i] for i in M.interacting(ps.lights)]
        self.recorded = _Intervals()

    def through(self, legs, t) -> np.ndarray:
        """The colours (N, 3) of photon ``legs`` reaching surfaces at ``t`` (N,) after the media
        on the way: dimmed and depositing where POV-Ray deposits, else as ``through_media``."""
        ps = self.ps
        color = legs.color.copy()
        depositing = np.zeros(len(t), bool)
        if self.on:
            depositing = (legs.level > 1) & ~legs.passed & (legs.media_in != 0) & (legs.solid == 0)
        rest = np.nonzero(~depositing)[0]
        color[rest] = through_media(ps, color[rest], legs.o[rest], legs.d[rest], t[rest], legs.media_in[rest],
                                    legs.solid[rest])
        for held in np.unique(legs.media_in[depositing]):
            sel = np.nonzero(depositing & (legs.media_in == held))[0]
            color[sel] = self._deposit(ps.table.media_within(held), legs, sel, t[sel], color[sel])
        return color

    def _deposit(self, media, legs, sel, t, color):
        """Record the deposits of legs ``sel`` in ``media``; their colours after them."""
        if not any(np.any(m.absorption != 0) or m.scatters for m in media):
            # POV-Ray deposits nothing, and dims nothing, where media neither absorb nor scatter
            # (its use_extinction: whatever scattering's extinction factor says)
            return color
        o, d = legs.o[sel], legs.d[sel]
        tasks = M.sampling_intervals(media, self.lights, o, d, t)
        before = legs.depth[sel][tasks.ray]
        steps, factor = self.settings.media_steps, self.settings.media_spacing
        with np.errstate(divide="ignore", invalid="ignore"):
            count = np.floor(tasks.ds / (self.spread * before * factor))
        count = np.where(np.isfinite(count), count, steps).astype(np.int64)
        wide = count > steps
        count = np.where(wide, steps, count)
        spacing = np.where(wide, tasks.ds / (self.spread * before * np.maximum(count, 1)), factor)
        extinction = sum(m.extinction_color for m in media)       # constant media only
        depth = np.zeros((len(sel), 3))
        for a in range(3):
            depth[:, a] = np.bincount(tasks.ray, weights=tasks.ds * extinction[a], minlength=len(sel))
        # the draws are taken whether or not the media keep photons (scattering, collect)
        keep = count > 0
        if keep.any():
            ray = tasks.ray[keep]
            rec = self.recorded
            rec.kept.append(np.full(len(ray), any(m.scatters for m in media) and M.collect_photons(media)))
            rec.photon.append(legs.photon[sel][ray])
            rec.order.append(path_order(legs.path[sel][ray], legs.level[sel][ray]))
            rec.count.append(count[keep])
            rec.start.append(o[ray])
            rec.d.append(d[ray])
            rec.s0.append(tasks.s0[keep])
            rec.ds.append(tasks.ds[keep])
            rec.spacing.append(spacing[keep])
            rec.before.append(before[keep])
            rec.color.append(color[ray])
            rec.ring.append(legs.ring[sel][ray])
        return color * np.exp(-depth)

    def stored(self, last_ring=None):
        """(where (M, 3), colour (M, 3), the unit direction back along the photon's path (M, 3)) of
        the photons deposited, those of rings after ``last_ring`` (autostop's) dropped."""
        rec = self.recorded
        if not rec.photon:
            return np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3))
        cat = {name: np.concatenate(getattr(rec, name)) for name in rec.__dataclass_fields__}
        # POV-Ray traces photon by photon, each depth first: its draws come in that order
        order = np.lexsort((cat["order"], cat["photon"]))
        cat = {name: value[order] for name, value in cat.items()}
        count = cat["count"]
        total = int(count.sum())
        draws = ShootingRandom().take(total)
        owner = np.repeat(np.arange(len(count)), count)
        j = np.arange(total) - np.repeat(np.cumsum(count) - count, count)
        jitter = self.settings.jitter
        frac = (j + 0.5 + draws * jitter - 0.5 * jitter) / count[owner]
        along = frac * cat["ds"][owner] + cat["s0"][owner]
        travelled = cat["before"][owner] + along
        colour = cat["color"][owner] * (cat["spacing"][owner] * self.spread * travelled)[:, None]
        scale = self.spread * self.spread * travelled * travelled
        light = self.light
        if light.fade_power > 0 and abs(light.fade_distance) > EPSILON:
            scale = scale * 2.0 / (1.0 + np.power(travelled / light.fade_distance, light.fade_power))
        point = cat["start"][owner] + along[:, None] * cat["d"][owner]
        keep = cat["kept"][owner]
        if last_ring is not None:
            keep &= cat["ring"][owner] <= last_ring
        toward = L.normalize(-cat["d"][owner])
        return point[keep], (colour * scale[:, None])[keep], toward[keep]
