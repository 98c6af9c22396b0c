"""Scenes ``povc bench`` writes itself: size sweeps and settings demonstrations.

* ``spheres_scene(n)``: ``n`` random spheres filling the view (how time and
  memory grow with the number of objects);
* ``instances_scene(k)``: one declared union of 250 spheres, used ``k``
  times (POV-Ray copies each ``object { Cluster }``, so this grows the
  object count 250 at a time through the language's own reuse);
* ``mirrors_scene()`` and ``isosurface_scene()``: scenes that opt in to the
  ``--declare`` settings dimension with ``#ifndef (Name) #declare Name =
  default; #end``, for ``Max_Trace_Level`` and ``Accuracy``.

Every scene is deterministic (a fixed seed), so the two renderers and all
repetitions see the same text.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

CLUSTER_SPHERES = 250

_HEADER = """#version 3.7;
global_settings {{ assumed_gamma 1.0 }}
camera {{ location <0, 0, -12> look_at <0, 0, 0> angle 50 }}
light_source {{ <-20, 30, -40> color rgb 1 }}
background {{ color rgb <0.15, 0.2, 0.3> }}
{textures}
"""

_PALETTE = [(0.9, 0.3, 0.2), (0.2, 0.7, 0.3), (0.2, 0.4, 0.9), (0.9, 0.8, 0.2),
            (0.8, 0.3, 0.8), (0.3, 0.8, 0.8), (0.9, 0.9, 0.9), (0.5, 0.5, 0.5)]


def _textures() -> str:
    return "\n".join(f"#declare T{i} = texture {{ pigment {{ color rgb <{r}, {g}, {b}> }} "
                     f"finish {{ phong 0.4 }} }}"
                     for i, (r, g, b) in enumerate(_PALETTE))


def _field(rng, n: int, half: float, radius: float) -> list[str]:
    """``n`` sphere statements spread over a cube of side ``2 half``."""
    centres = rng.uniform(-half, half, size=(n, 3))
    textures = rng.integers(0, len(_PALETTE), size=n)
    return [f"sphere {{ <{x:.4f}, {y:.4f}, {z:.4f}>, {radius:.4f} texture {{ T{t} }} }}"
            for (x, y, z), t in zip(centres, textures)]


def spheres_scene(n: int, seed: int = 1) -> str:
    """``n`` random spheres in a cube in front of the camera, sized so the
    view stays about equally full whatever ``n`` is."""
    rng = np.random.default_rng(seed)
    half = 4.0
    radius = min(1.0, 0.9 * half * (1.0 / max(n, 1)) ** (1.0 / 3.0))
    body = _field(rng, n, half, radius)
    return _HEADER.format(textures=_textures()) + "\n".join(body) + "\n"


def instances_scene(k: int, seed: int = 2) -> str:
    """One ``#declare``\\ d union of 250 spheres, placed ``k`` times at random."""
    rng = np.random.default_rng(seed)
    cluster = _field(rng, CLUSTER_SPHERES, 1.0, 0.12)
    half = 4.0
    scale = min(1.0, 0.9 * half * (1.0 / max(k, 1)) ** (1.0 / 3.0))
    places = rng.uniform(-half, half, size=(k, 3))
    turns = rng.uniform(0, 360, size=(k, 3))
    uses = [f"object {{ Cluster scale {scale:.4f} rotate <{a:.1f}, {b:.1f}, {c:.1f}> "
            f"translate <{x:.4f}, {y:.4f}, {z:.4f}> }}"
            for (x, y, z), (a, b, c) in zip(places, turns)]
    return (_HEADER.format(textures=_textures()) + "#declare Cluster = union {\n  "
            + "\n  ".join(cluster) + "\n}\n" + "\n".join(uses) + "\n")


def mirrors_scene() -> str:
    """Facing mirrors and glossy spheres: the picture depends on ``Max_Trace_Level``."""
    return """#version 3.7;
// povc bench: opts in to --declare Max_Trace_Level=...
#ifndef (Max_Trace_Level) #declare Max_Trace_Level = 5; #end
global_settings { assumed_gamma 1.0 max_trace_level Max_Trace_Level adc_bailout 0.001 }
camera { location <0.4, 1.2, -3.2> look_at <0, 0.8, 0> angle 60 }
light_source { <2, 4, -3> color rgb 1 }
background { color rgb <0.1, 0.1, 0.15> }
plane { y, 0 pigment { checker color rgb 0.85 color rgb 0.15 } finish { reflection 0.2 } }
plane { x, -2 pigment { color rgb 0.1 } finish { reflection 0.9 } }
plane { -x, -2 pigment { color rgb 0.1 } finish { reflection 0.9 } }
sphere { <0, 0.8, 0.5>, 0.8 pigment { color rgb <0.9, 0.3, 0.2> } finish { phong 0.8 reflection 0.4 } }
sphere { <-1.1, 0.4, -0.6>, 0.4 pigment { color rgb <0.2, 0.7, 0.3> } finish { phong 0.6 reflection 0.5 } }
sphere { <1.1, 0.4, -0.8>, 0.4 pigment { color rgb <0.2, 0.4, 0.9> } finish { phong 0.6 reflection 0.5 } }
"""


def isosurface_scene() -> str:
    """A bumpy isosurface whose silhouette and shading depend on ``Accuracy``."""
    return """#version 3.7;
// povc bench: opts in to --declare Accuracy=...
#ifndef (Accuracy) #declare Accuracy = 0.001; #end
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0, 0> angle 45 }
light_source { <-4, 6, -5> color rgb 1 }
background { color rgb <0.2, 0.3, 0.5> }
plane { y, -1.2 pigment { checker color rgb 0.9 color rgb 0.3 } }
isosurface {
  function { sqrt(x*x + y*y + z*z) - 1 + 0.12 * sin(8*x) * sin(8*y) * sin(8*z) }
  contained_by { box { <-1.3, -1.3, -1.3>, <1.3, 1.3, 1.3> } }
  accuracy Accuracy
  max_gradient 3
  pigment { color rgb <0.9, 0.6, 0.2> }
  finish { phong 0.5 }
}
"""


def write(folder: Path, name: str, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / f"{name}.pov"
    path.write_text(text)
    return path
