"""The compiled kernels: the tracer's hot loops, one ray at a time, by concept.

* ``vector``: small helpers on scalar components; a ray carried into a row's space.
* ``primitives``: the dispatch on a row's kind to its primitive's own kernels (``tracer/shapes``);
  ``lights``: the dispatch on a light's kind to its type's own kernels (``tracer/lights``), both
  written from their registries and loaded by ``generated``; ``batch``: the same kernels over arrays of rays, for the numpy path.
* ``noise``, ``function_vm``: POV-Ray's noise and the stack machine that runs functions.
* ``maps``: the colour (pigment, normal, texture) map lookup.
* ``isosurface``, ``height_field``: the shapes searched with tables of their own; ``julia``: the
  fractal's iteration and search over arrays, for the explain tools and CSG point tests.
* ``rows``: the rows that need those tables; ``csg``: programs on interval lists.
* ``closest``: the hierarchy walk (closest hit, shadows); ``hierarchy``: its build.
* ``cameras``: every camera type's primary ray.
* ``shading``, ``fog``, ``paths``: local illumination, fog, and whole ray trees; ``finish``: what
  a finish adds (variable reflection, iridescence, crand); ``shadows``: shadow
  rays through transparent blockers; ``area_lights``: the rounds that sample area lights' grids.
* ``photon_gather``: POV-Ray's walk of its photon kd-tree around each shaded point.

The tracer never calls these Python functions: ``tracer.compiled.build`` compiles the
ones in :data:`EXPORTS` (and all they call) into an extension, or ``tracer.compiled``
compiles them just in time when that extension is missing.
"""

from .area_lights import area_regions, area_requests, area_tasks
from .cameras import camera_normal_points, camera_rays_at
from .batch import (hf_crossings, hf_normals, layer_opacities, lights_reaching, primitive_crossings, primitive_normals,
                    round_sphere_hits)
from .closest import closest
from .finish import reflectivities
from .function_vm import evaluate
from .hierarchy import build_hierarchy
from .isosurface import iso_advance
from .julia import julia_escape_steps, julia_search_iterations
from .maps import color_map, map_entries
from .parametric import parametric_hits, parametric_normals, parametric_precompute
from .noise import dnoise, hetero_multifractal, noise_points, ridged_multifractal, turbulence, turbulence_warp
from .paths import camera_rays, trace_paths
from .photon_gather import photon_gather
from .shading import illuminate


# every kernel the tracer calls (their argument types are in tracer/compiled/build.py)
EXPORTS = {f.__name__: f for f in (closest, trace_paths, illuminate, iso_advance, julia_escape_steps,
                                   julia_search_iterations, hf_crossings, hf_normals,
                                   camera_rays, camera_rays_at, camera_normal_points, evaluate, noise_points,
                                   ridged_multifractal, hetero_multifractal, dnoise, turbulence, turbulence_warp,
                                   color_map, map_entries, build_hierarchy, primitive_crossings, primitive_normals,
                                   round_sphere_hits, lights_reaching, area_tasks, area_requests, area_regions,
                                   reflectivities, layer_opacities, parametric_hits, parametric_normals,
                                   parametric_precompute, photon_gather)}
