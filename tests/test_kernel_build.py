"""How the compiled kernels are found: the extension built for these very sources, or a loud
fallback to numba's just-in-time compiler with a per-user cache, never a silent slow path."""
import importlib

import numpy as np
import pytest

from tracer import compiled, noise
from tracer.compiled import build


def test_the_extension_is_named_after_every_kernel_source():
    names = {p.relative_to(compiled.TRACER).as_posix() for p in compiled.sources()}
    assert {"shapes/sphere.py", "shapes/base.py", "compiled/layout.py", "compiled/kernels/closest.py",
            "roots.py"} <= names
    assert compiled.module_name() == f"_kernels_{compiled.source_hash()}"


def test_a_missing_extension_warns_once_with_the_command_that_fixes_it(monkeypatch, capsys):
    real = importlib.import_module

    def no_extension(name, *args):
        if name.startswith("tracer.compiled._kernels_"):
            raise ImportError(name)
        return real(name, *args)

    monkeypatch.setattr(importlib, "import_module", no_extension)
    monkeypatch.setattr(compiled, "just_in_time", lambda: "jit kernels")
    compiled.get.cache_clear()
    try:
        assert compiled.get() == "jit kernels" and compiled.get() == "jit kernels"
    finally:
        compiled.get.cache_clear()
    err = capsys.readouterr().err
    assert err.count("warning: the compiled kernels are not built") == 1
    assert "python -m tracer.compiled.build" in err


def test_the_cache_directory_is_private(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    path = compiled.cache_dir()
    assert path == tmp_path / "povc" and (path.stat().st_mode & 0o777) == 0o700


def test_the_just_in_time_kernels_are_the_same_functions(tmp_path, monkeypatch):
    """The fallback compiles the very kernel functions the extension is built from: POV-Ray's noise,
    compiled just in time, agrees with the extension's to the bit.  (A small kernel: compiling the
    primitives' crossings cold, every shape reached, took 106 s of the suite.)"""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    jit = compiled.just_in_time()
    rng = np.random.default_rng(3)
    p = np.ascontiguousarray(rng.normal(0, 20, (500, 3)))
    values, h = noise.tables()
    for generator in (1, 2, 3):
        want = noise.noise(p[:, 0], p[:, 1], p[:, 2], generator)
        out = np.empty(len(p))
        jit.noise_points(p, generator, values, h, out)
        assert np.array_equal(out, want)


def test_the_build_keeps_a_module_already_built_for_these_sources(tmp_path, monkeypatch):
    """``python -m tracer.compiled.build`` builds only where no module for these sources loads."""
    if compiled.load() is None or not any(compiled.HERE.glob(f"{compiled.module_name()}.*")):
        pytest.skip("no ahead-of-time module here (make venv builds it)")
    assert build._already_built(compiled.module_name())
    monkeypatch.setattr(build, "HERE", tmp_path)                  # the module is not beside it
    assert not build._already_built(compiled.module_name())
    (tmp_path / "_kernels_000000000000.so").write_bytes(b"")         # a file there, but it does not load
    assert not build._already_built("_kernels_000000000000")
