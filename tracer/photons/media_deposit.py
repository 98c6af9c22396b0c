"""Photons deposited in media along their paths (``global_settings { photons { media STEPS,
FACTOR } }``), as POV-Ray 3.7's PhotonMediaFunction deposits them.

Where a photon that has left its target (trace level above 1, not straight through a
pass-through object) reaches a surface after crossing hollow media, its path is cut into the
media's sampling intervals and each interval gets ``ds / (spread * depth * FACTOR)`` photons
(``depth`` the distance the photon had travelled before this stretch, 1 for parallel lights, whose
spread is a distance already), at most STEPS, the
spacing widened to fit where there would be more.  The j-th of n lies at ``(j + 0.5 + jitter *
(r - 0.5)) / n`` of its interval (``r`` from the media's own random sequence, drawn photon by
photon in shooting order), with the photon's colour on arrival times spacing * spread * its
distance from the light, and, as every stored photon, times spread^2 and that distance squared
(and a light's fading; a parallel light's photons without the distances).  Only media that scatter, and that do not all say ``collect off``, get
photons; the photon itself goes on dimmed by the media's extinction (no emission is added on
this way, as in POV-Ray).  The dimming is POV-Ray's optical depth: each interval's length times
the mean extinction over its samples, the deposits' places.  In constant media that is the
interval's length times the extinction, known while the photons are traced (breadth first) and
the draws laid out after them; where a density varies it depends on the draws, which follow
POV-Ray's depth-first order: the photons are traced twice, first to lay the draws out
(``dimming``), then again with each leg dimmed by what its samples found.  An interval too short
for a sample makes POV-Ray divide 0 by 0: that photon goes on with a colour of NaN, which it
stores as black, and so does povc.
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
    held: list = field(default_factory=list)       # the media it lies in (``TextureTable.media_bits``)


class MediaDeposit:
    """The media photons of one light shot at one target: ``through`` is what the photon legs
    meet in media (deposits recorded), ``stored`` lays the deposits out once all are traced."""

    def __init__(self, ps, settings, light, spread, known=None):
        """``known``: each leg's dimming where densities vary (``dimming`` of a first pass), or None."""
        self.ps, self.settings, self.light, self.spread = ps, settings, light, spread
        self.known = known
        self.varying = False        # whether some depositing leg crossed media whose density varies
        self.parallel = bool(light.parallel)      # (POV-Ray's photons from parallel lights: no distances)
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
            color[sel] = self._deposit(ps.table.media_within(held), held, legs, sel, t[sel], color[sel])
        return color

    def _deposit(self, media, held, legs, sel, t, color):
        """Record the deposits of legs ``sel`` in ``media``; their colours after them."""
        if not any(np.any(m.absorption != 0) or m.scatters for m in media):
            # POV-Ray deposits nothing, and dims nothing, where media neither absorb nor scatter
            # (its use_extinction: whatever scattering's extinction factor says)
            return color
        o, d = legs.o[sel], legs.d[sel]
        tasks = M.sampling_intervals(media, self.lights, o, d, t)
        before = legs.depth[sel][tasks.ray]
        reach = np.ones(len(before)) if self.parallel else before
        steps, factor = self.settings.media_steps, self.settings.media_spacing
        with np.errstate(divide="ignore", invalid="ignore"):
            count = np.floor(tasks.ds / (self.spread * reach * factor))
        count = np.where(np.isfinite(count), count, steps).astype(np.int64)
        wide = count > steps
        count = np.where(wide, steps, count)
        spacing = np.where(wide, tasks.ds / (self.spread * reach * np.maximum(count, 1)), factor)
        extinction = sum(m.extinction_color for m in media)       # (the dimming of constant media)
        depth = np.zeros((len(sel), 3))
        for a in range(3):
            depth[:, a] = np.bincount(tasks.ray, weights=tasks.ds * extinction[a], minlength=len(sel))
        # the draws are taken whether or not the media keep photons (scattering, collect); intervals
        # without any are kept for the dimming of varying media
        ray = tasks.ray
        order = path_order(legs.path[sel], legs.level[sel])
        rec = self.recorded
        rec.kept.append(np.full(len(ray), any(m.scatters for m in media) and M.collect_photons(media)))
        rec.photon.append(legs.photon[sel][ray])
        rec.order.append(order[ray])
        rec.count.append(count)
        rec.start.append(o[ray])
        rec.d.append(d[ray])
        rec.s0.append(tasks.s0)
        rec.ds.append(tasks.ds)
        rec.spacing.append(spacing)
        rec.before.append(before)
        rec.color.append(color[ray])
        rec.ring.append(legs.ring[sel][ray])
        rec.held.append(np.full(len(ray), held))
        # POV-Ray averages each interval's samples: one without any gives 0 / 0, and the photon goes
        # on with a colour of NaN, stored (and depositing further on) as black
        blank = np.bincount(ray, weights=(count == 0), minlength=len(sel)) > 0
        left = np.exp(-depth)
        if not all(m.is_constant for m in media):
            self.varying = True
            if self.known is not None:
                photon = legs.photon[sel]
                left = np.array([self.known[(int(p), int(k))] for p, k in zip(photon, order)]).reshape(-1, 3)
            # (else the first pass: these colours are traced again)
        return np.where(blank[:, None], 0.0, color * left)

    def _laid_out(self):
        """The recorded intervals in POV-Ray's order (a dict of arrays, one row each) and their
        samples: (the interval of each (M,), its fraction of the way along it (M,))."""
        rec = self.recorded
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
        return cat, owner, (j + 0.5 + draws * jitter - 0.5 * jitter) / count[owner]

    def dimming(self) -> dict:
        """What the media leave of each depositing leg's colour (3,), by (photon, ``path_order``):
        exp(-optical depth), each interval's length times the mean extinction at its samples."""
        if not self.recorded.photon:
            return {}
        cat, owner, frac = self._laid_out()
        count = cat["count"]
        empty = np.nonzero(count == 0)[0]
        rows = np.concatenate([owner, empty])
        frac = np.concatenate([frac, np.full(len(empty), 0.5)])
        world = cat["start"][rows] + (cat["s0"][rows] + frac * cat["ds"][rows])[:, None] * cat["d"][rows]
        extinction = np.zeros((len(rows), 3))
        held = cat["held"][rows]
        for bits in np.unique(held):
            g = np.nonzero(held == bits)[0]
            for m in self.ps.table.media_within(bits):
                extinction[g] += m.density(world[g]) * m.extinction_color
        weight = cat["ds"][rows] / np.maximum(count[rows], 1)
        keys, leg = np.unique(np.stack([cat["photon"], cat["order"]], axis=1), axis=0, return_inverse=True)
        leg = leg.reshape(-1)
        depth = np.zeros((len(keys), 3))
        for a in range(3):
            depth[:, a] = np.bincount(leg[rows], weights=extinction[:, a] * weight, minlength=len(keys))
        left = np.exp(-depth)
        return {(int(p), int(k)): left[i] for i, (p, k) in enumerate(keys)}

    def stored(self, last_ring=None):
        """(where (M, 3), colour (M, 3), the unit direction back along the photon's path (M, 3)) of
        the photons deposited, those of rings after ``last_ring`` (autostop's) dropped."""
        if not self.recorded.photon:
            return np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 3))
        cat, owner, frac = self._laid_out()
        total = len(owner)
        along = frac * cat["ds"][owner] + cat["s0"][owner]
        travelled = cat["before"][owner] + along
        reach = np.ones(total) if self.parallel else travelled        # (the distances photons are weighted by)
        colour = cat["color"][owner] * (cat["spacing"][owner] * self.spread * reach)[:, None]
        scale = self.spread * self.spread * reach * reach
        light = self.light
        if light.fade_power > 0 and abs(light.fade_distance) > EPSILON:
            scale = scale * 2.0 / (1.0 + np.power(travelled / light.fade_distance, light.fade_power))
        point = cat["start"][owner] + along[:, None] * cat["d"][owner]
        keep = cat["kept"][owner]
        if last_ring is not None:
            keep &= cat["ring"][owner] <= last_ring
        toward = L.normalize(-cat["d"][owner])
        return point[keep], (colour * scale[:, None])[keep], toward[keep]
