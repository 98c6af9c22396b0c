"""POV-Ray's list of the interiors a ray is inside, and its rules at each surface a ray passes.

POV-Ray gives every object an interior (a CSG's members share their parent's unless they have
their own), and every ray the list of those it is inside, in the order entered.  Passing a
surface of interior X (trace.cpp's ComputeRefraction):

* the list is empty: X is entered from the air (ratio air / X);
* X is the innermost: it is left, into the one now innermost, or the air (X / that);
* X is in the list but not innermost: the ray leaves the overlap of two objects, which counts as
  the one entered last all along (ratio 1, no bending);
* else X is entered from the innermost (innermost / X).

Light fades through X where X was in the list, fog and atmosphere act only where every interior
in the list is hollow, and a camera ray starts in the interiors of the objects holding the camera.

A list is kept per ray as a small integer code: ``InteriorLists`` registers each list it meets
(lists are few), so batches of rays carry one ``int64`` each and transitions are computed once
per distinct (list, interior) pair.
"""
from __future__ import annotations

import numpy as np

from .solids import contains, solid_textures

AIR = 0                 # the code of the empty list


class InteriorLists:
    """The owners of a prepared scene's interiors (POV-Ray's interior objects) and the lists of
    them rays are inside.

    An owner is an interior of one top-level object: the interior its textures carry (or none,
    POV-Ray's default one).  Instances sharing their textures share owners (their rays are in one
    list entry), which differs from POV-Ray only where two instances of one object overlap.
    """

    def __init__(self, scene, table, inside_texture, composite_owners):
        count = len(table.textures)
        solid, _, object_ids = solid_textures(scene.objects, count, inside_texture)
        keys = {}
        self.texture_owner = np.full(count, -1, np.int64)
        self.top_owner = []                 # per top-level object: the owner of its own interior
        interior_of = lambda t: getattr(t, "interior", None)
        for j, (obj, ids) in enumerate(zip(scene.objects, object_ids)):
            for tid in ids:
                if self.texture_owner[tid] < 0:
                    self.texture_owner[tid] = keys.setdefault((j, id(interior_of(table.textures[tid]))), len(keys))
            self.top_owner.append(keys.setdefault((j, id(interior_of(obj.texture))), len(keys)))
        for layer, owner in composite_owners.items():
            self.texture_owner[layer] = self.texture_owner[owner]
        # textures no object holds (the default's, met by objects without one): one owner of their own
        loose = keys.setdefault((-1, None), len(keys))
        self.texture_owner[self.texture_owner < 0] = loose
        self.owner_top = np.array([j for (j, _), _k in sorted(keys.items(), key=lambda kv: kv[1])], np.int64)
        self.owner_interior = np.full(len(keys), -1, np.int64)
        self.owner_solid = np.ones(len(keys), bool)
        for tid in range(count - 1, -1, -1):
            k = self.texture_owner[tid]
            self.owner_interior[k], self.owner_solid[k] = table.interior[tid], solid[tid]
        for j, obj in enumerate(scene.objects):
            k = self.top_owner[j]
            if not np.isin(k, self.texture_owner):
                self.owner_interior[k] = table.interior[object_ids[j][0]] if len(object_ids[j]) else -1
                self.owner_solid[k] = solid[object_ids[j][0]] if len(object_ids[j]) else True
        self.owner_ior = table.iors[self.owner_interior]            # index -1: the air's 1.0
        self.lists = [()]
        self._codes = {(): AIR}
        self._cross = {}

    # -- lists and their codes ------------------------------------------------------------
    def code(self, owners) -> int:
        """The code of the list ``owners`` (a tuple, outermost first)."""
        owners = tuple(int(k) for k in owners)
        if owners not in self._codes:
            self._codes[owners] = len(self.lists)
            self.lists.append(owners)
        return self._codes[owners]

    def innermost(self, codes) -> np.ndarray:
        """The interior index (``TextureTable.interiors``; -1 none) of each list's innermost owner."""
        table = np.array([self.owner_interior[owners[-1]] if owners else -1 for owners in self.lists], np.int64)
        return table[codes]

    def solid_count(self, codes) -> np.ndarray:
        """How many solid (not hollow) interiors each list holds: fog stays out where any is."""
        table = np.array([int(sum(self.owner_solid[k] for k in owners)) for owners in self.lists], np.int64)
        return table[codes]

    # -- a surface passed ---------------------------------------------------------------------
    def crossing(self, codes, tex):
        """Rays in lists ``codes`` passing surfaces of textures ``tex``: (the lists beyond, the ratio
        of indices of refraction (before / after), whether the surface's interior was in the list:
        light fades through it)."""
        owners = self.texture_owner[tex]
        pairs, back = np.unique(np.stack([np.asarray(codes, np.int64), owners]), axis=1, return_inverse=True)
        m = pairs.shape[1]
        beyond, ratio, held = np.empty(m, np.int64), np.empty(m), np.empty(m, bool)
        for k, (code, owner) in enumerate(pairs.T):
            beyond[k], ratio[k], held[k] = self._passed(int(code), int(owner))
        back = back.ravel()
        return beyond[back], ratio[back], held[back]

    def _passed(self, code: int, owner: int):
        """(the list beyond, ratio, was in the list) for one list and one owner, as POV-Ray's rules say."""
        if (code, owner) not in self._cross:
            owners, ior = self.lists[code], self.owner_ior
            if not owners:
                result = (self.code((owner,)), 1.0 / ior[owner], False)
            elif owners[-1] == owner:
                rest = owners[:-1]
                result = (self.code(rest), ior[owner] / (ior[rest[-1]] if rest else 1.0), True)
            elif owner in owners:
                rest = list(owners)
                rest.remove(owner)
                result = (self.code(rest), 1.0, True)
            else:
                result = (self.code(owners + (owner,)), ior[owners[-1]] / ior[owner], False)
            self._cross[(code, owner)] = result
        return self._cross[(code, owner)]

    def dispersion_crossing(self, codes, tex, dispersions):
        """(the ratio of dispersions before / after, the bands a split takes) of rays in lists
        ``codes`` passing surfaces of textures ``tex``, by ``crossing``'s rules (trace.cpp's
        ComputeRefraction): leaving one interior into another splits into the larger of their
        band counts, leaving the overlap of two does not disperse.  ``dispersions``: per interior
        (index -1 the air) its dispersion ratio and band count (``dispersion.interior_dispersions``)."""
        ratios, samples = dispersions
        owners = self.texture_owner[tex]
        pairs, back = np.unique(np.stack([np.asarray(codes, np.int64), owners]), axis=1, return_inverse=True)
        ratio, bands = np.ones(pairs.shape[1]), np.empty(pairs.shape[1], np.int64)
        for k, (code, owner) in enumerate(pairs.T):
            held, mine = self.lists[int(code)], self.owner_interior[owner]
            bands[k] = samples[mine]
            if not held:
                ratio[k] = ratios[-1] / ratios[mine]
            elif held[-1] == owner:
                beyond = self.owner_interior[held[-2]] if len(held) > 1 else -1
                ratio[k] = ratios[mine] / ratios[beyond]
                if len(held) > 1:
                    bands[k] = max(bands[k], samples[beyond])
            elif owner not in held:
                ratio[k] = ratios[self.owner_interior[held[-1]]] / ratios[mine]
        back = back.ravel()
        return ratio[back], bands[back]

    def shadow_crossing(self, codes, tex):
        """Shadow rays in lists ``codes`` passing blockers of textures ``tex``: (the lists beyond,
        whether the blocker's interior was in the list: the light fades through it).  A shadow ray
        leaves an interior it holds and enters any other (trace.cpp's ComputeShadowMedia)."""
        owners = self.texture_owner[tex]
        pairs, back = np.unique(np.stack([np.asarray(codes, np.int64), owners]), axis=1, return_inverse=True)
        beyond, held = np.empty(pairs.shape[1], np.int64), np.empty(pairs.shape[1], bool)
        for k, (code, owner) in enumerate(pairs.T):
            owners_in = list(self.lists[int(code)])
            held[k] = int(owner) in owners_in
            if held[k]:
                owners_in.remove(int(owner))
            else:
                owners_in.append(int(owner))
            beyond[k] = self.code(owners_in)
        back = back.ravel()
        return beyond[back], held[back]

    def reflection_ratio(self, codes, tex) -> np.ndarray:
        """The ratio of indices POV-Ray's Fresnel reflection uses at surfaces of textures ``tex`` met by
        rays in lists ``codes`` (trace.cpp's ComputeRelativeIOR: the surface's over the innermost,
        or its inverse leaving the only interior; leaving one of several it is the innermost's over
        the surface's, 1 at the innermost itself)."""
        owners = self.texture_owner[tex]
        out = np.empty(len(owners))
        ior = self.owner_ior
        for k, (code, owner) in enumerate(zip(np.asarray(codes), owners)):
            held = self.lists[int(code)]
            if not held:
                out[k] = ior[owner]
            elif owner in held:
                out[k] = 1.0 / ior[owner] if len(held) == 1 else ior[held[-1]] / ior[owner]
            else:
                out[k] = ior[owner] / ior[held[-1]]
        return out

    # -- where camera rays start ----------------------------------------------------------------
    def starting(self, scene, o, d) -> np.ndarray:
        """The list codes of rays from ``o``: the interiors of the top-level objects holding each
        origin, in the scene's order (POV-Ray's containing interiors of the camera)."""
        held = [contains(obj, o, d) for obj in scene.objects]
        if not held:
            return np.zeros(len(o), np.int64)
        inside = np.stack(held, axis=1)
        rows, back = np.unique(inside, axis=0, return_inverse=True)
        codes = np.array([self.code(self.top_owner[j] for j in np.nonzero(row)[0]) for row in rows], np.int64)
        return codes[back.ravel()]

    # -- whether one medium at a time says the same -------------------------------------------
    def single_medium_exact(self, scene, table, location) -> bool:
        """Whether every ray is in one interior at most (so the kernel's one medium per ray is this
        list): no two interiors that may let light in are in one object or in objects whose bounds
        overlap, and the camera at ``location`` is in no object with an interior of its own."""
        clear = np.zeros(len(self.owner_interior), bool)
        for tid, t in enumerate(table.textures):
            if t.pigment.may_be_transparent:
                clear[self.texture_owner[tid]] = True
        boxes = []
        for j, obj in enumerate(scene.objects):
            mine = np.count_nonzero(clear & (self.owner_top == j))
            if mine > 1:
                return False
            if mine:
                boxes.append(obj.bounds())
        if any(b is None for b in boxes) and len(boxes) > 1:
            return False
        for a in range(len(boxes)):
            for b in range(a + 1, len(boxes)):
                if np.all(boxes[a][0] < boxes[b][1]) and np.all(boxes[b][0] < boxes[a][1]):
                    return False
        o = np.asarray(location, np.float64).reshape(1, 3)
        codes = self.starting(scene, o, np.array([[0.0, 0.0, 1.0]]))
        return all(self.owner_interior[k] < 0 and not clear[k] for k in self.lists[int(codes[0])])
