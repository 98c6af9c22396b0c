"""Compile ``kernels.py`` ahead of time: ``python -m tracer.compiled.build``.

Run once at install time (``make venv``).  It needs numba and a C compiler;
the result is an ordinary extension module beside this file, loaded in well
under a millisecond, with no numba import at run time.
"""
from __future__ import annotations

import sys

from . import HERE, module_name

F = "f8[:,::1]"
I, V = "i8[::1]", "f8[::1]"
GEOMETRY = [
    I, "f8[:,:,::1]", F, I, I,                              # kind, inv, par, casts, unbounded
    F, F, I, I, I, I, I, I,                                 # the hierarchy
    I, I, I, I, V,                                          # CSG programs
    F, "i8[:,::1]", V, V, I, V,                             # isosurfaces, functions, noise, slopes
]
CLOSEST = ", ".join([F, F, V, V, "i8"]                      # o, d, tmin, tmax, mode
                    + GEOMETRY + [V, I, F])                 # out_t, out_prim, out_normal
TRACE_PATHS = ", ".join(
    [F, F] + GEOMETRY
    + [I, "f8[:,:,::1]", I]                                 # row texture, frame, framed
    + [I, F, "f8[:,:,::1]", "f8[:,:,:,::1]", I, F]          # the pigments
    + [V] * 7 + [F, I, F]                                   # the finishes, the interiors
    + [F, F, I, F, V, V]                                    # lights, settings, background
    + [F, I, I, I, F, F, I])                                # colour, found, the records, counts


def main() -> int:
    import warnings

    from numba.pycc import CC

    from . import kernels

    name = module_name()
    for old in HERE.glob("_kernels_*"):
        if not old.name.startswith(name):
            old.unlink()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")          # pycc announces its own deprecation
        cc = CC(name)
        cc.output_dir = str(HERE)
        cc.verbose = False
        cc.export("closest", f"void({CLOSEST})")(kernels.closest)
        cc.export("trace_paths", f"void({TRACE_PATHS})")(kernels.trace_paths)
        cc.export("illuminate", "void(f8[:,::1], f8[:,::1], f8[:,::1], f8[:,::1], " + ", ".join(["f8[::1]"] * 7)
                  + ", f8[:,:,::1], f8[:,:,::1], i8[:,::1], i8[::1], f8[:,::1])")(kernels.illuminate)
        cc.export("iso_advance", "void(f8[:,:,::1], i8[::1], i8[::1], f8[::1], f8[::1], f8, f8, "
                  "f8[:,::1], i8[::1], f8[::1], i8[::1], f8[::1], f8[::1])")(kernels.iso_advance)
        cc.export("julia_search", "void(f8[:,::1], f8[:,::1], f8[::1], f8[::1], f8[::1], f8[::1], f8, i8, "
                  "f8, f8, i8, f8, i8[::1], i8[::1], f8[:,:,::1])")(kernels.julia_search)
        cc.export("hf_walk", "void(f8[:,::1], f8[:,::1], f8[::1], f8[::1], f8[:,::1], f8[::1], f8[::1], "
                  "i8[::1], i8[::1], i8, f8[:,::1])")(kernels.hf_walk)
        cc.export("camera_rays", f"void({V}, i8, i8, i8, i8, i8, i8, {F}, {F})")(kernels.camera_rays)
        cc.export("evaluate", "void(i8[:,::1], f8[::1], f8[::1], f8[::1], f8[::1], f8[::1], i8[::1], f8[::1])")(
            kernels.evaluate)
        cc.export("lattice_sum", "void(f8[::1], f8[::1], f8[::1], i8, f8[::1], i8[::1], f8[::1])")(
            kernels.lattice_sum)
        cc.compile()
    print(f"built {name} in {HERE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
