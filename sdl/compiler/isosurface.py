"""isosurface { ... } to ``tracer.shapes.Isosurface``: the compiler's rules for it.

POV-Ray's defaults: contained_by box { -1, 1 }, threshold 0, accuracy
0.001, max_gradient 1.1, max_trace 1.  ``all_intersections`` is max_trace
10.  povc's extension words (only reachable under ``#ifdef (povc)`` in a
scene that must still parse in POV-Ray): ``robust`` (interval-arithmetic
root search) and ``normal_method "forward" | "central" | "exact"``.
``load_scene(..., robust_isosurfaces=True)`` makes every isosurface robust.
"""
from __future__ import annotations

from tracer.functions.pigment import calls_pigment
from tracer.shapes.isosurface import Isosurface

from ..checks import ISOSURFACE_MAX_TRACE, warn_at
from ..functions import float_function

ALL_INTERSECTIONS_MAX_TRACE = 10
NORMAL_METHODS = ("forward", "central", "exact")


class IsoItem(dict):
    """Isosurface constructor arguments set by one item (contained_by, threshold, ...)."""


class IsosurfaceRules:
    robust_isosurfaces = False

    def isosurface(self, c):
        keyword, fn_token, parts = c[0], c[1], c[2:]
        fn = self.convert(1, fn_token.data, float_function)
        if len(fn.params) != 3:
            self.fail(1, f"an isosurface needs a function of (x, y, z), but '{fn.name}' takes "
                      f"{len(fn.params)} parameter{'s' if len(fn.params) != 1 else ''}")
        settings, mods = {}, []
        for i, part in enumerate(parts, 2):
            if isinstance(part, IsoItem):
                settings.update(part)
            else:
                mods.append((i, part))
        if self.robust_isosurfaces:
            settings["robust"] = True
        if calls_pigment(fn.body) and (settings.get("robust") or settings.get("normal") == "exact"):
            # interval arithmetic and exact derivatives need the function's formula: a pigment has none
            what = "robust" if settings.get("robust") else 'normal_method "exact"'
            self.fail(1, f"an isosurface whose function evaluates a pigment or pattern cannot be {what} "
                      "(povc cannot bound or differentiate one)")
        node = Isosurface(fn, origin=self.origin(keyword), **settings)
        return self.apply_mods_at(node, mods)

    def iso_container(self, c):
        if str(c[0]) == "box":
            return IsoItem(container="box", corner1=self.vec3(c, 1), corner2=self.vec3(c, 2))
        radius = self.num(c, 2, "a float radius")
        if radius <= 0:
            self.fail(2, "the containing sphere's radius must be positive")
        return IsoItem(container="sphere", center=self.vec3(c, 1), radius=radius)

    def iso_threshold(self, c):
        return IsoItem(threshold=self.num(c, 0))

    def iso_accuracy(self, c):
        return IsoItem(accuracy=self.num(c, 0))

    def iso_max_gradient(self, c):
        return IsoItem(max_gradient=self.num(c, 0))

    def iso_evaluate(self, c):
        return IsoItem(evaluate=tuple(self.num(c, i) for i in range(3)))

    def iso_max_trace(self, c):
        n = self.num(c, 0, "a float max_trace")
        if n < 1:
            self.fail(0, "max_trace must be at least 1")
        if n > ISOSURFACE_MAX_TRACE:
            warn_at(self.token(0), f"Isosurface 'max_trace' exceeds maximum of {ISOSURFACE_MAX_TRACE}. "
                                   "Using maximum.")
            n = ISOSURFACE_MAX_TRACE
        return IsoItem(max_trace=int(n))

    def iso_all_intersections(self, c):
        return IsoItem(max_trace=ALL_INTERSECTIONS_MAX_TRACE)

    def iso_povc(self, c):
        word, arg = str(c[0]), c[1]
        if word == "robust":
            if arg is not None:
                self.fail(1, "'robust' takes no value")
            return IsoItem(robust=True)
        if arg is None or arg not in NORMAL_METHODS:
            self.fail(1 if arg is not None else 0,
                      "normal_method needs one of " + ", ".join(f'"{m}"' for m in NORMAL_METHODS))
        return IsoItem(normal=arg)
