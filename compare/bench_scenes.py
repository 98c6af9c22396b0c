"""Scenes ``povc bench`` writes itself: size sweeps and settings demonstrations.

* ``spheres_scene(n)``: ``n`` random spheres filling the view (how time and
  memory grow with the number of objects);
* ``instances_scene(k)``: one declared union of 250 spheres, used ``k``
  times (POV-Ray copies each ``object { Cluster }``, so this grows the
  object count 250 at a time through the language's own reuse);
* ``mirrors_scene()`` and ``isosurface_scene()``: scenes that opt in to the
  ``--declare`` settings dimension with ``#ifndef (Name) #declare Name =
  default; #end``, for ``Max_Trace_Level`` and ``Accuracy``.
* the parsing set (:func:`parsing_set`), scenes whose cost is the language:
  ``sphereflake_scene(depth)`` (a recursive macro), ``while_scene(n)`` (a
  ``#while`` declaring an object at each pass) and ``include_scene(file)``
  (textures.inc, woods.inc, stones.inc, skies.inc, a few of their
  declarations used so the picture checks the parse).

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


# ---- the parsing set: scenes whose cost is the language, not the trace ----------

# What each include scene uses from its file (so the picture checks the parse).
INCLUDE_USES = {
    "textures.inc": "sphere { <0, 1, 0>, 1 pigment { Jade } finish { phong 0.5 } }\n"
                    "box { <-3, 0, 0.5>, <-1.5, 1.5, 2> texture { Gold_Metal } }\n"
                    "box { <1.5, 0, 0.5>, <3, 1.5, 2> pigment { Cherry_Wood } }",
    "woods.inc": "sphere { <0, 1, 0>, 1 texture { T_Wood10 scale 0.5 } }\n"
                 "box { <-3, 0, 0.5>, <-1.5, 1.5, 2> texture { T_Wood3 } }\n"
                 "box { <1.5, 0, 0.5>, <3, 1.5, 2> texture { T_Wood25 } }",
    # (not T_Stone8 or T_Stone22: their finish's crand is fresh noise in every render)
    "stones.inc": "sphere { <0, 1, 0>, 1 texture { T_Stone10 } }\n"
                  "box { <-3, 0, 0.5>, <-1.5, 1.5, 2> texture { T_Grnt15 } }\n"
                  "box { <1.5, 0, 0.5>, <3, 1.5, 2> texture { T_Stone1 } }",
    "skies.inc": "sky_sphere { S_Cloud1 }\n"
                 "sphere { <0, 1, 0>, 1 pigment { color rgb <0.8, 0.5, 0.3> } "
                 "finish { phong 0.5 } }",
}

# These files use colors.inc's names without including it (their users include it first).
NEEDS_COLORS = ("stones.inc", "skies.inc")

_PARSE_HEADER = """#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -6> look_at <0, 0.8, 0> angle 50 }
light_source { <-20, 30, -40> color rgb 1 }
"""


def include_scene(include: str) -> str:
    """A small scene that includes ``include`` (one of :data:`INCLUDE_USES`) and uses a few
    of its declarations: the time is reading the file."""
    floor = "" if include == "skies.inc" else \
        "plane { y, 0 pigment { checker color rgb 0.3 color rgb 0.7 } }\n"
    return (_PARSE_HEADER + ("" if include == "skies.inc" else
                             "background { color rgb <0.15, 0.2, 0.3> }\n")
            + '#include "colors.inc"\n' * (include in NEEDS_COLORS)
            + f'#include "{include}"\n' + floor + INCLUDE_USES[include] + "\n")


def sphereflake_scene(depth: int) -> str:
    """A sphereflake built by a recursive macro, 9 children per sphere, ``depth`` levels
    below the first sphere ((9^(depth+1) - 1) / 8 spheres: 7381 at 4, 66430 at 5)."""
    return f"""#version 3.7;
// povc bench: a macro-recursive sphereflake of depth {depth}
global_settings {{ assumed_gamma 1.0 }}
camera {{ location <0, 2.2, -4.2> look_at <0, 0.1, 0> angle 45 }}
light_source {{ <-4, 6, -5> color rgb 1 }}
background {{ color rgb <0.1, 0.12, 0.2> }}
#macro Flake(C, R, Dir, Depth)
  sphere {{ C, R }}
  #if (Depth > 0)
    #local Side = vnormalize(vcross(Dir, (abs(Dir.x) < 0.9 ? x : z)));
    #local Up = vcross(Side, Dir);
    #local K = 0;
    #while (K < 9)
      #local Turn = (K < 6 ? K * 60 : K * 120 + 30);
      #local Lift = (K < 6 ? 0 : 55);
      #local D = vnormalize((Side * cos(radians(Turn)) + Up * sin(radians(Turn)))
                            * cos(radians(Lift)) + Dir * sin(radians(Lift)));
      Flake(C + D * (R * 4 / 3), R / 3, D, Depth - 1)
      #local K = K + 1;
    #end
  #end
#end
union {{
  Flake(<0, 0, 0>, 1, y, {depth})
  pigment {{ color rgb <0.85, 0.75, 0.6> }}
  finish {{ phong 0.6 phong_size 60 }}
}}
plane {{ y, -1 pigment {{ checker color rgb 0.35 color rgb 0.6 scale 0.5 }} }}
"""


def while_scene(iterations: int) -> str:
    """A ``#while`` of ``iterations`` passes, each declaring a sphere at a ``rand`` place and
    adding it to one union (the loop and the declarations are the work)."""
    radius = min(0.5, 2.5 * (1.0 / max(iterations, 1)) ** (1.0 / 3.0))
    return (_HEADER.format(textures=_textures()) + f"""// povc bench: a #while of {iterations} iterations declaring objects
#declare Seed = seed(7);
#declare Balls = union {{
  #declare I = 0;
  #while (I < {iterations})
    #declare Place = <rand(Seed), rand(Seed), rand(Seed)> * 8 - 4;
    #declare Ball = sphere {{ Place, {radius:.4f} }}
    object {{ Ball }}
    #declare I = I + 1;
  #end
  texture {{ T2 }}
}}
object {{ Balls }}
""")


def parsing_set(folder: Path, flake_depths, while_iterations, includes) -> list:
    """The parsing set written into ``folder``: [(name, size, path)] (size: the depth or the
    iteration count; None for an include scene)."""
    out = []
    for depth in flake_depths:
        name = f"parse_sphereflake_{depth}"
        out.append((name, depth, write(folder, name, sphereflake_scene(depth))))
    for n in while_iterations:
        name = f"parse_while_{n}"
        out.append((name, n, write(folder, name, while_scene(n))))
    for include in includes:
        name = "parse_" + include.replace(".", "_")
        out.append((name, None, write(folder, name, include_scene(include))))
    return out
