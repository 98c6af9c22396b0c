"""cylinder { base, cap, radius [open] }: a cone whose two radii are equal."""
from __future__ import annotations

from .cone import Cone


class Cylinder(Cone):
    keyword = "cylinder"

    def __init__(self, base=(0, 0, 0), cap=(0, 1, 0), radius=1.0, open=False, **kw):
        super().__init__(base, radius, cap, radius, open=open, **kw)
