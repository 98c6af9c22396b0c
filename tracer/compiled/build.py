"""Compile the kernels ahead of time: ``python -m tracer.compiled.build``.

Run once at install time (``make venv``).  It needs numba and a C compiler;
the result is an ordinary extension module beside this file, loaded in well
under a millisecond, with no numba import at run time.  ``--jit`` instead fills
the just-in-time kernels' per-user cache (for a numba without ``pycc``).
"""
from __future__ import annotations

import importlib
import sys

from . import HERE, layout, module_name

F = "f8[:,::1]"
I, V = "i8[::1]", "f8[::1]"
GEOMETRY = list(layout.GEOMETRY.values())                  # the flat table and its hierarchy
CLOSEST = ", ".join([F, F, V, V, "i8"]                      # o, d, tmin, tmax, mode
                    + GEOMETRY + [V, I, F])                 # out_t, out_prim, out_normal
TRACE_PATHS = ", ".join([F, F] + GEOMETRY + list(layout.SCENE_TABLES.values()) + list(layout.PATH_OUTPUTS.values()))

# every kernel the tracer calls, with its arguments' types
EXPORTS = {
    "closest": CLOSEST,
    "trace_paths": TRACE_PATHS,
    "illuminate": ", ".join([F] * 6 + [V] * 7 + ["f8[:,:,::1]", "f8[:,:,::1]", "i8[:,::1]", I, V, "i8", V, I, F]),
    "reflectivities": f"{F}, {F}, {I}, {V}, {V}, {F}, {F}",
    "iso_advance": "f8[:,:,::1], i8[::1], i8[::1], f8[::1], f8[::1], f8, f8, i8, f8[:,::1], i8[::1], f8[::1], "
                   "i8[::1], i8[::1], f8[::1], f8[::1]",
    # the julia fractal's iteration and search over arrays (tracer/shapes/julia.py)
    "julia_escape_steps": f"{F}, {F}, {I}",
    "julia_search_iterations": f"{F}, {F}, {F}, {I}",
    # the height field's walk and normal over arrays (tracer/shapes/height_field.py)
    "hf_crossings": f"{F}, {F}, {V}, {V}, {V}, {V}, {I}, {I}, {V}, {F}",
    "hf_normals": f"{F}, {V}, i8, {V}, {V}, {V}, {F}",
    "camera_rays": f"{V}, i8, i8, i8, i8, i8, i8, {F}, {F}, i8[::1]",
    "camera_rays_at": f"{V}, i8, i8, {V}, {V}, {F}, {F}, i8[::1]",
    "camera_normal_points": f"{V}, i8, i8, {V}, {V}, {F}",
    "evaluate": "i8[:,::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[::1], i8[::1], f8[::1]",
    "noise_points": f"{F}, i8, {V}, {I}, {V}",
    "ridged_multifractal": f"{F}, f8, f8, f8, f8, f8, i8, {V}, {I}, {V}",
    "hetero_multifractal": f"{F}, f8, f8, f8, f8, f8, i8, {V}, {I}, {V}",
    "dnoise": f"{F}, {V}, {I}, {F}",
    "turbulence": f"{F}, i8, f8, f8, i8, {V}, {I}, {V}",
    "turbulence_warp": f"{F}, {V}, i8, f8, f8, {V}, {I}, {F}",
    "color_map": f"{V}, {V}, {F}, {F}",
    "map_entries": f"{V}, {V}, {I}, {I}, {V}",
    "build_hierarchy": f"{F}, {F}, {I}, i8, i8, {F}, {F}, {I}, {I}, {I}, {I}, {I}, {I}, {I}",
    "primitive_crossings": f"i8, {F}, {F}, {F}, {F}, i8[:,::1], {I}",
    "primitive_normals": f"i8, {F}, {F}, {I}, {F}",
    "round_sphere_hits": f"{F}, {V}, {F}, {F}, {V}, {V}, {V}, {I}",
    "lights_reaching": f"{F}, {F}, {F}, f8[:,:,::1], {F}, {F}",
    "layer_opacities": f"{F}, i8, {V}",
    # the parametric surface's search over arrays of rays (tracer/shapes/parametric.py)
    "parametric_hits": f"{F}, i8[:,::1], {V}, {V}, {I}, {F}, {F}, {V}, {I}",
    "parametric_normals": f"{F}, i8[:,::1], {V}, {V}, {I}, {I}, {F}",
    "parametric_precompute": f"{F}, i8[:,::1], {V}, {V}, {I}",
    # POV-Ray's photon gather through its kd-tree (tracer/photons/kd_search.py)
    "photon_gather": f"{F}, {I}, {F}, {V}, i8, {F}, i8, i8[:,::1], {F}, {I}, {V}",
    # area lights' rounds, for the numpy stages (tracer/integrator.py)
    "area_tasks": f"{I}, {I}, i8, {F}, {F}, {F}, {I}, {I}, {I}, i8[:,::1], {F}",
    "area_requests": f"i8[:,::1], i8, {I}, {I}, {I}, {I}, {F}, {I}, {F}, {F}, {F}, f8, {F}, {F}, {V}, {I}, {I}, {I}",
    "area_regions": f"i8[:,::1], i8, {I}, {I}, {I}, {F}, {F}, i8, {I}, {I}, {F}, {F}, {F}, i8[:,::1], {I}",
}


def _releasing_the_gil():
    """Make pycc's exported wrappers release the GIL while a kernel runs (as ``nogil=True`` does
    for jitted functions), so threads can run kernels side by side.  pycc has no option for it;
    its compiler takes a fresh ``Flags`` per module, which this subclass sets."""
    from numba.pycc import compiler

    class Flags(compiler.Flags):
        def __init__(self, *args, **kwargs):
            super().__init__(*args, **kwargs)
            self.release_gil = True

    compiler.Flags = Flags


def fill_just_in_time_cache() -> int:
    """``--jit``: compile every export just in time, for its declared types, into the per-user
    cache (``tracer.compiled.just_in_time``), instead of building the extension: the install
    step for a numba without ``pycc``."""
    from . import just_in_time

    exported = just_in_time()
    for export, signature in EXPORTS.items():
        getattr(exported, export).compile(f"void({signature})")
    print(f"compiled {len(EXPORTS)} kernels just in time into the cache")
    return 0


def _already_built(name: str) -> bool:
    """Whether the module for these sources is beside this file and loads (a reinstall need not
    spend a quarter of an hour building the same kernels again)."""
    if not any(HERE.glob(f"{name}.*")):
        return False
    try:
        importlib.import_module(f"{__package__}.{name}")
    except ImportError:
        return False
    return True


def main() -> int:
    import warnings

    if "--jit" in sys.argv[1:]:
        return fill_just_in_time_cache()

    from numba.pycc import CC

    from . import jit, kernels

    name = module_name()
    if "--force" not in sys.argv[1:] and _already_built(name):
        print(f"{name} is built and matches the kernel sources (--force builds it again)")
        return 0
    for old in HERE.glob("_kernels_*"):
        if not old.name.startswith(name):
            old.unlink()
    jit.compile_marked()
    _releasing_the_gil()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # pycc announces its own deprecation
        cc = CC(name)
        cc.output_dir = str(HERE)
        cc.verbose = False
        for export, signature in EXPORTS.items():
            cc.export(export, f"void({signature})")(kernels.EXPORTS[export])
        cc.compile()
    print(f"built {name} in {HERE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
