"""Kernel modules written from a registry (the primitives' and the light types' dispatch), loaded.

numba caches only functions that have a file, so a generated module's source goes to a file in the
per-user cache, named after the hash of that source, and is imported from there.
"""
import hashlib
import importlib.util
import os
import sys

from ..cache import cache_dir


def load_generated(name: str, source: str):
    """The module ``tracer.compiled.kernels.<name>`` made from ``source``."""
    digest = hashlib.sha1(source.encode()).hexdigest()[:12]
    path = cache_dir() / "dispatch" / f"{name.lstrip('_')}_{digest}.py"
    if not path.exists() or path.read_text() != source:
        path.parent.mkdir(mode=0o700, exist_ok=True)
        temporary = path.with_suffix(f".{os.getpid()}.tmp")
        temporary.write_text(source)
        os.replace(temporary, path)
    qualified = f"{__package__}.{name}"
    spec = importlib.util.spec_from_file_location(qualified, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[qualified] = module
    spec.loader.exec_module(module)
    return module
